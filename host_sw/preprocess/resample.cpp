#include "host_sw/preprocess/resample.hpp"

#include <algorithm>
#include <cmath>

#include "host_sw/common/error.hpp"
#include "host_sw/common/parallel.hpp"
#include "host_sw/common/params.hpp"

namespace rbcvr {

namespace {

// For each output index, the input indices its box covers and their weights (summing to 1).
struct Taps {
  std::vector<int> first;               // per output: first input index
  std::vector<std::vector<float>> w;    // per output: weights of first, first+1, ...
};

// Shrinking an axis (n_out < n_in) averages the input voxels each output
// interval covers (a box filter, exact fractional end weights); growing it
// (n_out > n_in, the thick slices of an anisotropic scan made isotropic) would
// make a box filter a staircase of repeated slices, so each output voxel
// interpolates linearly between the two input voxels about its centre, both
// grids cell-centred: output i sits at input coordinate (i + 0.5) n_in / n_out - 0.5.
Taps axis_taps(int n_in, int n_out) {
  Taps t;
  const double f = double(n_in) / n_out;
  t.first.resize(size_t(n_out));
  t.w.resize(size_t(n_out));
  if (n_out > n_in) {
    for (int i = 0; i < n_out; ++i) {
      const double u = std::clamp((i + 0.5) * f - 0.5, 0.0, double(n_in - 1));
      const int j0 = std::min(n_in - 1, int(std::floor(u)));
      const double frac = u - j0;
      t.first[size_t(i)] = j0;
      t.w[size_t(i)].push_back(float(1 - frac));
      if (j0 + 1 < n_in && frac > 0) t.w[size_t(i)].push_back(float(frac));
    }
    return t;
  }
  for (int i = 0; i < n_out; ++i) {
    const double a = i * f, b = (i + 1) * f;
    const int j0 = int(std::floor(a)), j1 = std::min(n_in - 1, int(std::ceil(b)) - 1);
    t.first[size_t(i)] = j0;
    for (int j = j0; j <= j1; ++j) {
      const double overlap = std::min(b, double(j + 1)) - std::max(a, double(j));
      t.w[size_t(i)].push_back(float(std::max(0.0, overlap) / f));
    }
  }
  return t;
}

}  // namespace

std::array<int, 3> fitted_dims(const std::array<int, 3>& dims, int max_axis) {
  const int largest = std::max({dims[0], dims[1], dims[2]});
  if (largest <= max_axis) return dims;
  const double f = double(largest) / max_axis;
  std::array<int, 3> out{};
  for (int a = 0; a < 3; ++a)
    out[size_t(a)] = std::clamp(int(std::floor(dims[size_t(a)] / f + 1e-9)), std::min(kMinAxis, dims[size_t(a)]), max_axis);
  return out;
}

RawVolume resample_volume(const RawVolume& in, const std::array<int, 3>& out_dims, int threads) {
  const int nx = in.nx, ny = in.ny, nz = in.nz;
  const int ox = out_dims[0], oy = out_dims[1], oz = out_dims[2];
  const Taps tx = axis_taps(nx, ox), ty = axis_taps(ny, oy), tz = axis_taps(nz, oz);
  // Separable: x, then y, then z; each pass is independent per output line.
  std::vector<float> ax(size_t(ox) * ny * nz);
  parallel_for(size_t(ny) * nz, threads, [&](size_t row) {
    const float* src = &in.data[row * size_t(nx)];
    float* dst = &ax[row * size_t(ox)];
    for (int i = 0; i < ox; ++i) {
      float s = 0;
      const auto& w = tx.w[size_t(i)];
      for (size_t k = 0; k < w.size(); ++k) s += w[k] * src[tx.first[size_t(i)] + int(k)];
      dst[i] = s;
    }
  });
  std::vector<float> ay(size_t(ox) * oy * nz, 0.0f);
  parallel_for(size_t(nz), threads, [&](size_t z) {
    for (int j = 0; j < oy; ++j) {
      float* dst = &ay[(z * size_t(oy) + size_t(j)) * size_t(ox)];
      const auto& w = ty.w[size_t(j)];
      for (size_t k = 0; k < w.size(); ++k) {
        const float* src = &ax[(z * size_t(ny) + size_t(ty.first[size_t(j)]) + k) * size_t(ox)];
        for (int i = 0; i < ox; ++i) dst[i] += w[k] * src[i];
      }
    }
  }, 1);
  RawVolume out;
  out.nx = ox;
  out.ny = oy;
  out.nz = oz;
  out.dx = float(in.dx * double(nx) / ox);
  out.dy = float(in.dy * double(ny) / oy);
  out.dz = float(in.dz * double(nz) / oz);
  out.datatype = in.datatype;
  out.data.assign(size_t(ox) * oy * oz, 0.0f);
  const size_t plane = size_t(ox) * oy;
  parallel_for(size_t(oz), threads, [&](size_t z) {
    float* dst = &out.data[z * plane];
    const auto& w = tz.w[z];
    for (size_t k = 0; k < w.size(); ++k) {
      const float* src = &ay[(size_t(tz.first[z]) + k) * plane];
      for (size_t i = 0; i < plane; ++i) dst[i] += w[k] * src[i];
    }
  }, 1);
  return out;
}

std::array<int, 3> isotropic_dims(const std::array<int, 3>& dims, const std::array<double, 3>& spacing_mm) {
  const double lo = std::min({spacing_mm[0], spacing_mm[1], spacing_mm[2]});
  const double hi = std::max({spacing_mm[0], spacing_mm[1], spacing_mm[2]});
  if (hi <= lo * (1 + kIsotropicTolerance)) return dims;
  std::array<int, 3> out{};
  for (int a = 0; a < 3; ++a)
    out[size_t(a)] = std::max(dims[size_t(a)], int(std::lround(dims[size_t(a)] * spacing_mm[size_t(a)] / lo)));
  return out;
}

std::vector<float> nearest_resample(const std::vector<float>& in, const std::array<int, 3>& d,
                                    const std::array<int, 3>& o) {
  auto pick = [](int i, int n_in, int n_out) {
    return std::min(n_in - 1, int(std::floor((i + 0.5) * n_in / n_out)));
  };
  std::vector<float> out(size_t(o[0]) * o[1] * o[2]);
  size_t idx = 0;
  for (int z = 0; z < o[2]; ++z)
    for (int y = 0; y < o[1]; ++y)
      for (int x = 0; x < o[0]; ++x)
        out[idx++] = in[(size_t(pick(z, d[2], o[2])) * d[1] + size_t(pick(y, d[1], o[1]))) * d[0] +
                        size_t(pick(x, d[0], o[0]))];
  return out;
}

}  // namespace rbcvr
