#include "encoder.hpp"

#include <chrono>

#include "btc.hpp"
#include "error.hpp"

namespace rbcvr {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// 3D prefix sums of non-empty cells over a padded grid, so any box query is O(1).
// Cells outside 0..n-2 count as empty, as section 5 says.
class OccupiedCells {
 public:
  explicit OccupiedCells(const RbcImage& img) : sx_(img.nx + 1), sy_(img.ny + 1), sz_(img.nz + 1) {
    sum_.assign(size_t(sx_) * sy_ * sz_, 0);
    const int cx = img.nx - 1, cy = img.ny - 1, cz = img.nz - 1;  // valid cells per axis
    for (int k = 0; k < cz; ++k)
      for (int j = 0; j < cy; ++j)
        for (int i = 0; i < cx; ++i) {
          const uint32_t e = img.element_at(uint32_t(i & ~1), uint32_t(j), uint32_t(k));
          at(i + 1, j + 1, k + 1) = element::empty(e) ? 0 : 1;
        }
    for (int k = 1; k < sz_; ++k)
      for (int j = 1; j < sy_; ++j)
        for (int i = 1; i < sx_; ++i)
          at(i, j, k) += at(i - 1, j, k) + at(i, j - 1, k) + at(i, j, k - 1) - at(i - 1, j - 1, k) -
                         at(i - 1, j, k - 1) - at(i, j - 1, k - 1) + at(i - 1, j - 1, k - 1);
  }

  // Number of non-empty cells (i, j, k) with x0 <= i <= x1 etc. (inclusive, clipped).
  // at(i+1, ...) holds the sum over cells 0..i, so a box is eight corner lookups.
  int count(int x0, int x1, int y0, int y1, int z0, int z1) const {
    x0 = clip(x0, sx_); x1 = clip(x1 + 1, sx_);
    y0 = clip(y0, sy_); y1 = clip(y1 + 1, sy_);
    z0 = clip(z0, sz_); z1 = clip(z1 + 1, sz_);
    if (x0 >= x1 || y0 >= y1 || z0 >= z1) return 0;
    return get(x1, y1, z1) - get(x0, y1, z1) - get(x1, y0, z1) - get(x1, y1, z0) + get(x0, y0, z1) +
           get(x0, y1, z0) + get(x1, y0, z0) - get(x0, y0, z0);
  }

 private:
  static int clip(int v, int s) { return v < 0 ? 0 : (v > s - 1 ? s - 1 : v); }
  int& at(int i, int j, int k) { return sum_[(size_t(k) * sy_ + j) * sx_ + i]; }
  int get(int i, int j, int k) const { return sum_[(size_t(k) * sy_ + j) * sx_ + i]; }
  int sx_, sy_, sz_;
  std::vector<int> sum_;
};

}  // namespace

void distance_code(RbcImage& img, int rmax) {
  if (rmax < 0 || rmax > kMaxRmax)
    throw Error("rmax " + std::to_string(rmax) + " out of range 0.." + std::to_string(kMaxRmax));
  img.rmax = uint8_t(rmax);
  const OccupiedCells cells(img);
  for (int z = 0; z < img.nz; ++z)
    for (int y = 0; y < img.ny; ++y)
      for (int x = 0; x < img.nx; x += 2) {
        uint32_t& e = img.element_ref(uint32_t(x), uint32_t(y), uint32_t(z));
        if (!element::empty(e)) continue;
        uint8_t skips[kOctants];
        for (int o = 0; o < kOctants; ++o) {
          const bool nx = o & 1, ny = o & 2, nz = o & 4;
          int r = 0;
          while (r < rmax) {
            const int t = r + 1;
            const int x0 = nx ? x - t : x, x1 = nx ? x + 1 : x + 1 + t;
            const int y0 = ny ? y - t : y, y1 = ny ? y : y + t;
            const int z0 = nz ? z - t : z, z1 = nz ? z : z + t;
            // Cells outside 0..n-2 are empty: the prefix grid holds only valid cells.
            if (cells.count(x0, x1, y0, y1, z0, z1) != 0) break;
            r = t;
          }
          skips[o] = uint8_t(r);
        }
        e = element::make_empty(skips);
      }
}

RbcImage encode_rbc(const ShadedScene& scene, int rmax, EncodeStats* stats) {
  const Volume8& v = scene.intensity;
  const Volume8& m = scene.material;
  check_dimensions(v.nx, v.ny, v.nz, "volume");
  if (m.nx != v.nx || m.ny != v.ny || m.nz != v.nz)
    throw Error("material volume " + std::to_string(m.nx) + "x" + std::to_string(m.ny) + "x" +
                std::to_string(m.nz) + " does not match intensity volume grid");
  if (rmax < 0 || rmax > kMaxRmax)
    throw Error("rmax " + std::to_string(rmax) + " out of range 0.." + std::to_string(kMaxRmax));
  auto t0 = std::chrono::steady_clock::now();
  RbcImage img;
  img.nx = uint16_t(v.nx);
  img.ny = uint16_t(v.ny);
  img.nz = uint16_t(v.nz);
  img.map = AddressMap::for_dims(v.nx, v.ny, v.nz);
  img.slots.assign(img.map.slots(), 0);
  EncodeStats st;
  for (int z = 0; z < v.nz; ++z)
    for (int y = 0; y < v.ny; ++y)
      for (int x = 0; x < v.nx; x += 2) {
        uint8_t vals[kBlockVoxels], tags[kBlockVoxels];
        bool any = false;
        for (int dx = 0; dx < 3; ++dx)
          for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy) {
              const int p = element::voxel_position(dx, dy, dz);
              vals[p] = v.at(x + dx, y + dy, z + dz);
              tags[p] = m.at(x + dx, y + dy, z + dz);
              any |= vals[p] != 0;
            }
        ++st.elements;
        if (!any) { ++st.empty_elements; continue; }
        const BtcCode c = btc_encode(vals);
        img.element_ref(uint32_t(x), uint32_t(y), uint32_t(z)) =
            element::make(c.cu, c.dc, c.decision, majority_tag(vals, tags));
      }
  st.seconds_encode = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  distance_code(img, rmax);
  st.seconds_distance = seconds_since(t0);
  if (stats) *stats = st;
  return img;
}

RbcImage without_skips(const RbcImage& img) {
  RbcImage out = img;
  for (uint32_t& e : out.slots)
    if (element::empty(e)) e = 0;
  return out;
}

}  // namespace rbcvr
