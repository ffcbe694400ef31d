#include "host_sw/study/truth.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "host_sw/common/error.hpp"
#include "host_sw/common/parallel.hpp"
#include "host_sw/common/params.hpp"
#include "host_sw/preprocess/shade.hpp"
#include "host_sw/preprocess/synthetic.hpp"
#include "host_sw/ref/metrics.hpp"
#include "host_sw/ref/ref_compare.hpp"

namespace rbcvr {
namespace {

// One axis of a Gaussian blur, zero outside the grid (as shade.cpp's smoothing).
void blur_axis(const std::vector<float>& in, std::vector<float>& out, int n, int axis, double sigma, int threads) {
  const int radius = int(std::ceil(3 * sigma));
  std::vector<double> w(size_t(2 * radius + 1));
  double sum = 0;
  for (int k = -radius; k <= radius; ++k) sum += w[size_t(k + radius)] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& x : w) x /= sum;
  const size_t stride = axis == 0 ? 1 : axis == 1 ? size_t(n) : size_t(n) * n;
  parallel_for(size_t(n) * n, threads, [&](size_t line) {
    // The line's first element: the two other axes' coordinates from `line`.
    const size_t a = line % size_t(n), b = line / size_t(n);
    const size_t base = axis == 0 ? (b * n + a) * n : axis == 1 ? b * n * n + a : b * n + a;
    for (int p = 0; p < n; ++p) {
      double acc = 0;
      for (int k = std::max(-radius, -p); k <= std::min(radius, n - 1 - p); ++k)
        acc += w[size_t(k + radius)] * in[base + size_t(p + k) * stride];
      out[base + size_t(p) * stride] = float(acc);
    }
  }, 4);
}

}  // namespace

ShadedScene analytic_truth(const std::string& source, int scale, const MaterialDef& m, int smooth_order, int threads) {
  if (source.rfind("synthetic:marschner-lobb", 0) != 0)
    throw Error("truth: " + source + " has no analytic form (only synthetic:marschner-lobb)");
  const int coarse = make_synthetic(source).n;
  const int n = scale * (coarse - 1) + 1;
  if (scale < 1 || n > kMaxAxis)
    throw Error("truth: scale " + std::to_string(scale) + " of " + source + " makes a " + std::to_string(n) +
                "-voxel axis (at most " + std::to_string(kMaxAxis) + ")");
  const size_t voxels = size_t(n) * n * n;
  std::vector<float> alpha(voxels), tmp(voxels);
  const auto coord = [n](int i) { return -1.0 + 2.0 * i / (n - 1); };
  parallel_for(size_t(n) * n, threads, [&](size_t row) {
    const int y = int(row % size_t(n)), z = int(row / size_t(n));
    for (int x = 0; x < n; ++x) {
      // The continuous density; the coarse grid's 8-bit rounding puts the
      // range's lower edge at lo - 0.5.
      const double v = 255.0 * marschner_lobb(coord(x), coord(y), coord(z));
      double a = 0;
      if (v >= m.range_lo - 0.5 && v <= m.range_hi + 0.5)
        a = m.opacity * std::min(1.0, std::max(0.0, v - m.range_lo + 1) / (m.ramp + 1));
      alpha[row * size_t(n) + size_t(x)] = float(a);
    }
  }, 4);
  // The binomial kernel of order m has sigma sqrt(m) / 2 coarse voxels.
  const double sigma = std::sqrt(double(smooth_order)) / 2 * scale;
  std::vector<float> s(voxels);
  blur_axis(alpha, tmp, n, 0, sigma, threads);
  blur_axis(tmp, s, n, 1, sigma, threads);
  blur_axis(s, tmp, n, 2, sigma, threads);
  const std::vector<float>& sm = tmp;
  ShadingOptions sh;
  const auto lights = light_directions(sh);
  const double g0 = sh.surface_gradient, ka = sh.ambient;
  const bool surface = m.mode == MaterialMode::surface;
  ShadedScene out;
  out.intensity = Volume8(n, n, n);
  out.material = Volume8(n, n, n);
  const size_t sy = size_t(n), sz = size_t(n) * n;
  parallel_for(size_t(n) * n, threads, [&](size_t row) {
    const int y = int(row % size_t(n)), z = int(row / size_t(n));
    for (int x = 0; x < n; ++x) {
      const size_t i = row * size_t(n) + size_t(x);
      const double a = alpha[i];
      if (a <= 0) continue;
      // Central differences per fine voxel, times scale: per coarse voxel, as
      // the coarse grid's shading measures them.
      const double h = 0.5 * scale;
      const glm::dvec3 g{h * ((x + 1 < n ? sm[i + 1] : 0.f) - (x > 0 ? sm[i - 1] : 0.f)),
                         h * ((y + 1 < n ? sm[i + sy] : 0.f) - (y > 0 ? sm[i - sy] : 0.f)),
                         h * ((z + 1 < n ? sm[i + sz] : 0.f) - (z > 0 ? sm[i - sz] : 0.f))};
      const double len = glm::length(g);
      double value;
      if (len == 0) {
        value = surface ? 0.0 : a * (ka + (1 - ka) * kFlatDiffuse);
      } else {
        const double strength = std::min(1.0, len / g0);
        const double diffuse = diffuse_term(-g / len, lights);
        value = surface ? a * strength * (ka + (1 - ka) * diffuse)
                        : a * (ka + (1 - ka) * (strength * diffuse + (1 - strength) * kFlatDiffuse));
      }
      out.intensity.data[i] = uint8_t(std::min(255.0, 255.0 * value + 0.5));
    }
  }, 4);
  return out;
}

TruthComparison compare_with_truth(const ShadedScene& truth, int scale, const RenderOutput& golden,
                                   const Image8& ref_image, int threads) {
  RenderOutput fine = golden;
  for (RayParams& r : fine.rays.rays) {
    // The same raypoints in fine-grid units (8.16 fixed point holds 256 * 65536).
    r.X *= uint32_t(scale);
    r.Y *= uint32_t(scale);
    r.Z *= uint32_t(scale);
    r.dX *= scale;
    r.dY *= scale;
    r.dZ *= scale;
  }
  const RefComparison c = compare_with_ref(truth, fine, ComposeOptions{}, threads);
  TruthComparison t;
  t.psnr_golden = c.metric("composed").psnr;
  const auto plane = [](const Image8& i) { return plane_from_u8(i.data.data(), i.width, i.height); };
  t.psnr_ref = psnr(plane(ref_image), plane(c.ref_image));
  return t;
}

}  // namespace rbcvr
