#include "shade.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "error.hpp"
#include "parallel.hpp"
#include "params.hpp"

namespace rbcvr {

std::vector<glm::dvec3> light_directions(const ShadingOptions& o) {
  if (o.lights < 0 || o.lights > 16) throw Error("--lights " + std::to_string(o.lights) + " out of range 0..16");
  if (!(o.ambient >= 0 && o.ambient <= 1)) throw Error("--ambient " + std::to_string(o.ambient) + " out of range 0..1");
  const double len = glm::length(o.key);
  if (!(len > 0) || !std::isfinite(len)) throw Error("light key direction must be a non-zero finite vector");
  const glm::dvec3 k = o.key / len;
  std::vector<glm::dvec3> out;
  if (o.lights == 1) return {k};
  // An orthonormal frame (u, v) around the key, then equal azimuth steps on the cone.
  const glm::dvec3 helper = std::abs(k.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, k)), v = glm::cross(k, u);
  const double c = std::cos(o.cone_deg * std::numbers::pi / 180), s = std::sin(o.cone_deg * std::numbers::pi / 180);
  for (int l = 0; l < o.lights; ++l) {
    const double phi = 2 * std::numbers::pi * l / o.lights;
    out.push_back(glm::normalize(c * k + s * (std::cos(phi) * u + std::sin(phi) * v)));
  }
  return out;
}

namespace {

// 1 / (the sum of max(0, k.l) for the mean light direction k): the diffuse normalisation.
double diffuse_scale(const std::vector<glm::dvec3>& lights) {
  glm::dvec3 key(0);
  for (const auto& l : lights) key += l;
  key = glm::normalize(key);
  double key_sum = 0;
  for (const auto& l : lights) key_sum += std::max(0.0, glm::dot(key, l));
  return 1.0 / key_sum;
}

double diffuse_scaled(const glm::dvec3& n, const std::vector<glm::dvec3>& lights, double scale) {
  double sum = 0;
  for (const auto& l : lights) sum += std::max(0.0, glm::dot(n, l));
  return std::min(1.0, sum * scale);
}

}  // namespace

double diffuse_term(const glm::dvec3& n, const std::vector<glm::dvec3>& lights) {
  return lights.empty() ? 0.0 : diffuse_scaled(n, lights, diffuse_scale(lights));
}

namespace {

// [1 2 1]/4 along one axis, zero outside the volume. `stride` steps along the
// axis, `len` is its length; lines are processed in blocks of `run` contiguous
// floats so that the y and z passes stream whole rows.
void smooth_axis(const std::vector<float>& in, std::vector<float>& out, int nx, int ny, int nz, int axis,
                 int threads) {
  const size_t sx = 1, sy = size_t(nx), sz = size_t(nx) * ny;
  if (axis == 0) {
    parallel_for(size_t(ny) * nz, threads, [&](size_t row) {
      const float* a = &in[row * sx * nx];
      float* b = &out[row * size_t(nx)];
      for (int x = 0; x < nx; ++x) {
        const float l = x > 0 ? a[x - 1] : 0.0f, r = x + 1 < nx ? a[x + 1] : 0.0f;
        b[x] = 0.25f * (l + r) + 0.5f * a[x];
      }
    }, 64);
    return;
  }
  const size_t stride = axis == 1 ? sy : sz;
  const int len = axis == 1 ? ny : nz;
  const size_t run = axis == 1 ? size_t(nx) : size_t(nx) * ny;  // contiguous floats per (line position)
  const size_t outer = axis == 1 ? size_t(nz) : 1;
  parallel_for(outer * size_t(len), threads, [&](size_t job) {
    const size_t o = job / size_t(len);
    const int p = int(job % size_t(len));
    const size_t base = o * (axis == 1 ? sz : 0) + size_t(p) * stride;
    const float* c = &in[base];
    const float* l = p > 0 ? c - stride : nullptr;
    const float* r = p + 1 < len ? c + stride : nullptr;
    float* b = &out[base];
    for (size_t i = 0; i < run; ++i) {
      const float lv = l ? l[i] : 0.0f, rv = r ? r[i] : 0.0f;
      b[i] = 0.25f * (lv + rv) + 0.5f * c[i];
    }
  }, 1);
}

}  // namespace

ShadedScene shade(const Classification& c, const std::vector<MaterialDef>& materials, const ShadingOptions& o) {
  const auto lights = light_directions(o);
  const double scale = lights.empty() ? 0.0 : diffuse_scale(lights);
  const int nx = c.tags.nx, ny = c.tags.ny, nz = c.tags.nz;
  const size_t n = c.tags.voxels();
  ShadedScene out;
  out.intensity = Volume8(nx, ny, nz);
  out.material = c.tags;
  std::vector<float> field(n), tmp(n);
  const size_t sy = size_t(nx), sz = size_t(nx) * ny;
  for (size_t t = 0; t < materials.size(); ++t) {
    if (c.counts[t] == 0) continue;
    // The material's own opacity field: other materials and removed voxels are 0,
    // so each material gets its own surfaces (paper: "shaded separately").
    parallel_for(n, o.threads, [&](size_t i) {
      field[i] = c.tags.data[i] == t ? c.alpha[i] : 0.0f;
    }, 1 << 16);
    smooth_axis(field, tmp, nx, ny, nz, 0, o.threads);
    smooth_axis(tmp, field, nx, ny, nz, 1, o.threads);
    smooth_axis(field, tmp, nx, ny, nz, 2, o.threads);
    const std::vector<float>& s = tmp;
    const bool surface = materials[t].mode == MaterialMode::surface;
    const double ka = o.ambient;
    parallel_for(size_t(ny) * nz, o.threads, [&](size_t row) {
      const int y = int(row % size_t(ny)), z = int(row / size_t(ny));
      const size_t base = row * size_t(nx);
      for (int x = 0; x < nx; ++x) {
        const size_t i = base + size_t(x);
        const float a = c.alpha[i];
        if (a <= 0 || c.tags.data[i] != t) continue;
        // Central differences of the smoothed field; outside the volume reads 0.
        const double gx = 0.5 * ((x + 1 < nx ? s[i + 1] : 0.0f) - (x > 0 ? s[i - 1] : 0.0f));
        const double gy = 0.5 * ((y + 1 < ny ? s[i + sy] : 0.0f) - (y > 0 ? s[i - sy] : 0.0f));
        const double gz = 0.5 * ((z + 1 < nz ? s[i + sz] : 0.0f) - (z > 0 ? s[i - sz] : 0.0f));
        const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
        const double strength = std::min(1.0, g / kSurfaceGradient);
        // The opacity rises into the material, so the outward normal is -grad.
        const double diffuse = g > 1e-9 ? diffuse_scaled(glm::dvec3(-gx, -gy, -gz) / g, lights, scale) : 0.0;
        double value;
        if (surface) value = a * strength * (ka + (1 - ka) * diffuse);
        else value = a * (ka + (1 - ka) * (strength * diffuse + (1 - strength) * kFlatDiffuse));
        out.intensity.data[i] = uint8_t(std::clamp(std::lround(255.0 * value), 0L, 255L));
      }
    }, 4);
  }
  return out;
}

}  // namespace rbcvr
