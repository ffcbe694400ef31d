#include "host_sw/study/clip.hpp"

#include <algorithm>

#include "host_sw/common/params.hpp"

namespace rbcvr {

DataBox data_box(const Volume8& v) {
  DataBox b;
  for (int z = 0; z < v.nz; ++z)
    for (int y = 0; y < v.ny; ++y)
      for (int x = 0; x < v.nx; ++x) {
        if (v.data[v.index(x, y, z)] == 0) continue;
        const int p[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          b.lo[a] = b.empty ? p[a] : std::min(b.lo[a], p[a]);
          b.hi[a] = b.empty ? p[a] : std::max(b.hi[a], p[a]);
        }
        b.empty = false;
      }
  return b;
}

namespace {
bool sees_data(const RayParams& r, int k, const DataBox& b) {
  const int64_t start[3] = {r.X, r.Y, r.Z}, step[3] = {r.dX, r.dY, r.dZ};
  for (int a = 0; a < 3; ++a) {
    const int64_t cell = (start[a] + int64_t(k) * step[a]) >> kFracBits;
    if (cell < b.lo[a] - 1 || cell > b.hi[a]) return false;
  }
  return true;
}
}  // namespace

std::vector<RayParams> clip_rays(const std::vector<RayParams>& rays, const DataBox& box) {
  std::vector<RayParams> out;
  if (box.empty) return out;
  out.reserve(rays.size());
  for (const RayParams& r : rays) {
    int first = 0, last = int(r.N) - 1;
    while (first <= last && !sees_data(r, first, box)) ++first;
    while (last >= first && !sees_data(r, last, box)) --last;
    if (first > last) continue;
    RayParams c = r;
    c.X = uint32_t(int64_t(r.X) + int64_t(first) * r.dX);
    c.Y = uint32_t(int64_t(r.Y) + int64_t(first) * r.dY);
    c.Z = uint32_t(int64_t(r.Z) + int64_t(first) * r.dZ);
    c.F0 = uint32_t(int64_t(r.F0) + int64_t(first) * r.dF);
    c.N = uint16_t(last - first + 1);
    out.push_back(c);
  }
  return out;
}

}  // namespace rbcvr
