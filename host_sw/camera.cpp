#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include "error.hpp"
#include "parallel.hpp"
#include "rbc_format.hpp"
#include "volume.hpp"

namespace rbcvr {

namespace {

// Coordinates beyond this are refused: eye * 2^16 must stay far inside int64
// and a ray from there could never reach a 256^3 volume within 4095 raypoints.
constexpr double kMaxCoordinate = 1e6;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_vec(const char* field, const glm::dvec3& v) {
  if (!finite(v)) throw Error(std::string("camera: ") + field + " " + format_vec(v) + " is not finite");
  if (std::abs(v.x) > kMaxCoordinate || std::abs(v.y) > kMaxCoordinate || std::abs(v.z) > kMaxCoordinate)
    throw Error(std::string("camera: ") + field + " " + format_vec(v) + " exceeds 1e6 in magnitude");
}

// Exact floor of a / b for b > 0 given inv = 1.0 / b, |a| < 2^40 and b < 2^25:
// the double quotient a * inv is within 2^-12 of the true one, so its
// truncation is floor(a / b) - 1 .. floor(a / b) + 2, which three exact integer
// compares (no branches) correct.
inline int64_t floor_div(int64_t a, int64_t b, double inv) {
  int64_t q = int64_t(double(a) * inv);
  q -= int64_t(q * b > a);
  q -= int64_t(q * b > a);
  q += int64_t((q + 1) * b <= a);
  return q;
}
inline int64_t ceil_div(int64_t a, int64_t b, double inv) { return -floor_div(-a, b, inv); }

// Narrows [k0, k1] to the raypoints k whose coordinate e + k*d lies in
// 0 .. limit-1 (all integers, units of 2^-16). Returns false if none can.
// The bounds are the exact integer floors and ceilings of the quotients.
inline bool clip_axis(int64_t e, int64_t d, int64_t limit, int64_t& k0, int64_t& k1) {
  if (d == 0) return e >= 0 && e < limit;
  if (d > 0) {
    const double inv = 1.0 / double(d);
    k0 = std::max(k0, ceil_div(-e, d, inv));
    k1 = std::min(k1, floor_div(limit - 1 - e, d, inv));
  } else {
    const double inv = 1.0 / double(-d);
    k0 = std::max(k0, ceil_div(e - (limit - 1), -d, inv));
    k1 = std::min(k1, floor_div(e, -d, inv));
  }
  return k0 <= k1;
}

// Round half away from zero, like llround, but inline (llround is a libm
// call, and the host does seven of them per ray).
int64_t round_to_int(double v) { return v >= 0 ? int64_t(v + 0.5) : -int64_t(-v + 0.5); }

int64_t to_fixed(double v) { return round_to_int(v * double(kOne)); }

}  // namespace

std::string format_num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string format_vec(const glm::dvec3& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
  return buf;
}

void validate_camera(const Camera& cam) {
  check_vec("eye", cam.eye);
  check_vec("target", cam.target);
  check_vec("up", cam.up);
  if (!std::isfinite(cam.fov_deg)) throw Error("camera: fov " + format_num(cam.fov_deg) + " is not finite");
  if (!(cam.fov_deg > 0.01 && cam.fov_deg < 170))
    throw Error("camera: fov " + format_num(cam.fov_deg) + " degrees is outside 0.01..170");
  const glm::dvec3 view = cam.target - cam.eye;
  const double len = glm::length(view);
  if (!(len > 1e-9))
    throw Error("camera: eye " + format_vec(cam.eye) + " equals target " + format_vec(cam.target));
  const double up_len = glm::length(cam.up);
  if (!(up_len > 1e-12)) throw Error("camera: up " + format_vec(cam.up) + " is the zero vector");
  if (glm::length(glm::cross(view / len, cam.up / up_len)) < 1e-9)
    throw Error("camera: up " + format_vec(cam.up) + " is parallel to the view direction " + format_vec(view));
}

void validate_settings(const RaySettings& s) {
  if (s.width < 1 || s.width > 4096 || s.height < 1 || s.height > 4096)
    throw Error("rays: size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " is outside 1..4096");
  // The increments are signed 24-bit, 8.16: a step must stay well below 128.
  if (!std::isfinite(s.step) || !(s.step >= 1.0 / 256 && s.step <= 16))
    throw Error("rays: step " + format_num(s.step) + " is outside 1/256..16 grid units");
  if (s.block < 1 || s.block > 4096) throw Error("rays: block " + std::to_string(s.block) + " is outside 1..4096");
  if (!std::isfinite(s.jitter) || s.jitter < 0 || s.jitter > 1)
    throw Error("rays: jitter " + format_num(s.jitter) + " is outside 0..1");
  auto cue_ok = [](double c) { return std::isfinite(c) && c >= 0 && c <= 1; };
  if (!cue_ok(s.cue_near)) throw Error("rays: cue_near " + format_num(s.cue_near) + " is outside 0..1");
  if (!cue_ok(s.cue_far)) throw Error("rays: cue_far " + format_num(s.cue_far) + " is outside 0..1");
}

Camera default_camera(int nx, int ny, int nz) {
  Camera cam;
  cam.fov_deg = 30;
  const glm::dvec3 centre{(nx - 1) / 2.0, (ny - 1) / 2.0, (nz - 1) / 2.0};
  // The front face (y = ny-1) is the largest on screen; fit its larger half
  // extent into the field of view with 10% to spare (square image assumed).
  const double half = std::max(nx - 1, nz - 1) / 2.0;
  const double dist = 1.1 * half / std::tan(cam.fov_deg * std::numbers::pi / 360.0);
  cam.eye = {centre.x, (ny - 1) + dist, centre.z};
  cam.target = centre;
  cam.up = {0, 0, 1};
  return cam;
}

CameraBasis camera_basis(const Camera& cam) {
  CameraBasis b;
  b.forward = glm::normalize(cam.target - cam.eye);
  b.right = glm::normalize(glm::cross(b.forward, cam.up));
  b.up = glm::cross(b.right, b.forward);
  b.tan_half_fov = std::tan(cam.fov_deg * std::numbers::pi / 360.0);
  return b;
}

glm::dvec3 pixel_direction(const CameraBasis& b, int width, int height, int px, int py) {
  const double aspect = double(width) / height;
  const double sx = ((px + 0.5) / width * 2 - 1) * b.tan_half_fov * aspect;
  const double sy = (1 - (py + 0.5) / height * 2) * b.tan_half_fov;
  return glm::normalize(b.forward + sx * b.right + sy * b.up);
}

double dither_phase(int x, int y) {
  static constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  return (kBayer[y & 3][x & 3] + 0.5) / 16.0;
}

std::vector<uint32_t> block_order(int width, int height, int block) {
  std::vector<uint32_t> ids;
  ids.reserve(size_t(width) * height);
  for (int by = 0; by < height; by += block)
    for (int bx = 0; bx < width; bx += block)
      for (int y = by; y < std::min(height, by + block); ++y)
        for (int x = bx; x < std::min(width, bx + block); ++x) ids.push_back(uint32_t(y) * width + x);
  return ids;
}

void volume_depth_range(const glm::dvec3& eye, int nx, int ny, int nz, double& nearest, double& farthest) {
  const glm::dvec3 hi{nx - 1.0, ny - 1.0, nz - 1.0};
  const glm::dvec3 closest = glm::clamp(eye, glm::dvec3(0.0), hi);
  nearest = glm::length(eye - closest);
  const glm::dvec3 far{eye.x < hi.x / 2 ? hi.x : 0.0, eye.y < hi.y / 2 ? hi.y : 0.0, eye.z < hi.z / 2 ? hi.z : 0.0};
  farthest = glm::length(eye - far);
}

void nearest_block(const glm::dvec3& eye, int nx, int ny, int nz, uint8_t mdrp[3]) {
  const int n[3] = {nx, ny, nz};
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(eye[a], 0.0, double(n[a] - 2));  // cells run 0..n-2
    mdrp[a] = uint8_t(int(std::floor(c)) >> 1);
  }
}

bool ray_inside(const RayParams& r, int nx, int ny, int nz) {
  if (r.N < 1 || r.N > kMaxRaypoints) return false;
  const int64_t last = r.N - 1;
  auto in = [](int64_t p, int n) { return p >= 0 && p < (int64_t(n - 1) << kFracBits); };
  auto axis = [&](uint32_t p, int32_t d, int n) { return in(p, n) && in(int64_t(p) + last * d, n); };
  const int64_t f_last = int64_t(r.F0) + last * r.dF;
  // Linear in k, so the first and the last raypoint bound every other one.
  return axis(r.X, r.dX, nx) && axis(r.Y, r.dY, ny) && axis(r.Z, r.dZ, nz) && r.F0 < kOne && f_last >= 0 &&
         f_last < int64_t(kOne);
}

FrameRays setup_rays(const Camera& cam, int nx, int ny, int nz, const RaySettings& s) {
  validate_camera(cam);
  validate_settings(s);
  check_dimensions(nx, ny, nz, "rays");
  FrameRays out;
  out.frame.map = AddressMap::for_dims(nx, ny, nz);
  out.frame.width = uint16_t(s.width);
  out.frame.height = uint16_t(s.height);
  nearest_block(cam.eye, nx, ny, nz, out.frame.mdrp);

  double d_near, d_far;
  volume_depth_range(cam.eye, nx, ny, nz, d_near, d_far);
  const double f_max = double(kOne - 1);
  const double cue_span = std::max(d_far - d_near, 1e-9);
  auto cue = [&](double t) {  // F at distance t from the eye
    const double u = std::clamp((t - d_near) / cue_span, 0.0, 1.0);
    return std::clamp(f_max * (s.cue_near + (s.cue_far - s.cue_near) * u), 0.0, f_max);
  };

  const CameraBasis basis = camera_basis(cam);
  const int64_t ex = to_fixed(cam.eye.x), ey = to_fixed(cam.eye.y), ez = to_fixed(cam.eye.z);
  const int64_t lx = int64_t(nx - 1) << kFracBits, ly = int64_t(ny - 1) << kFracBits,
                lz = int64_t(nz - 1) << kFracBits;
  // pixel_direction's terms, per column and per row: the direction of pixel
  // (x, y) is normalize(column[x] + row[y]), the same operations in the same
  // order as pixel_direction, so bit for bit the same vector.
  const int W = s.width, H = s.height;
  const double aspect = double(W) / H;
  std::vector<glm::dvec3> column(W), row(H);
  for (int x = 0; x < W; ++x) {
    const double sx = ((x + 0.5) / W * 2 - 1) * basis.tan_half_fov * aspect;
    column[x] = basis.forward + sx * basis.right;
  }
  for (int y = 0; y < H; ++y) {
    const double sy = (1 - (y + 0.5) / H * 2) * basis.tan_half_fov;
    row[y] = sy * basis.up;
  }
  // Rays are independent: set up in parallel, then the hits are kept in issue
  // order. Pixel coordinates in block_order's order, without dividing ids.
  std::vector<uint32_t> xy;  // x | y << 16
  xy.reserve(size_t(W) * H);
  for (int by = 0; by < H; by += s.block)
    for (int bx = 0; bx < W; bx += s.block)
      for (int y = by; y < std::min(H, by + s.block); ++y)
        for (int x = bx; x < std::min(W, bx + s.block); ++x) xy.push_back(uint32_t(x) | uint32_t(y) << 16);
  const size_t n = xy.size();
  std::vector<RayParams> all(n);
  std::vector<uint8_t> hit(n, 0);
  parallel_for(n, s.threads, [&](size_t i) {
    const int px = int(xy[i] & 0xffff), py = int(xy[i] >> 16);
    const uint32_t id = uint32_t(py) * uint32_t(W) + uint32_t(px);
    const glm::dvec3 dir = glm::normalize(column[px] + row[py]);
    // Raypoint k sits at eye + k * d, in fixed point, so every ray samples
    // spheres of radius k * step around the eye; the clipping is exact integer
    // arithmetic on exactly the positions the VU will compute.
    const int64_t dx = to_fixed(dir.x * s.step), dy = to_fixed(dir.y * s.step), dz = to_fixed(dir.z * s.step);
    // The grid's origin, shifted by a fraction of a step per pixel when
    // jittering (an ordered-dither phase that breaks the rings of equal
    // sample phase on surfaces into a fine pattern).
    const double phase = s.jitter * dither_phase(px, py);
    const int64_t ox = ex + round_to_int(phase * double(dx)), oy = ey + round_to_int(phase * double(dy)),
                  oz = ez + round_to_int(phase * double(dz));
    int64_t k0 = 0, k1 = INT64_MAX / 4;
    if (!clip_axis(ox, dx, lx, k0, k1) || !clip_axis(oy, dy, ly, k0, k1) || !clip_axis(oz, dz, lz, k0, k1))
      return;
    // A ray longer than the 12-bit counter loses its far end.
    k1 = std::min(k1, k0 + kMaxRaypoints - 1);
    RayParams& r = all[i];
    r.id = id;
    r.X = uint32_t(ox + k0 * dx);
    r.Y = uint32_t(oy + k0 * dy);
    r.Z = uint32_t(oz + k0 * dz);
    r.dX = int32_t(dx);
    r.dY = int32_t(dy);
    r.dZ = int32_t(dz);
    r.N = uint16_t(k1 - k0 + 1);
    r.octant = octant_of(r.dX, r.dY, r.dZ);
    skip_table(r.dX, r.dY, r.dZ, r.m);
    // Depth cue: linear along the ray, so one increment; rounding is corrected
    // so that the last raypoint's F stays in 0..65535.
    const double len = glm::length(glm::dvec3(dx, dy, dz)) / kOne;  // actual step
    const int64_t f0 = round_to_int(cue((double(k0) + phase) * len));
    const int64_t last = r.N - 1;
    int64_t df = last ? round_to_int((cue((double(k1) + phase) * len) - double(f0)) / double(last)) : 0;
    while (f0 + last * df < 0) ++df;
    while (f0 + last * df > int64_t(f_max)) --df;
    r.F0 = uint32_t(f0);
    r.dF = int32_t(df);
    hit[i] = 1;
  }, 256);
  // Compact in place: the hits keep their issue order.
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i)
    if (hit[i]) {
      if (kept != i) all[kept] = all[i];
      ++kept;
    }
  all.resize(kept);
  out.rays = std::move(all);
  return out;
}

}  // namespace rbcvr
