#include "host_sw/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define RBCVR_SETUP_AVX512 1
#endif

#include <glm/geometric.hpp>

#include "host_sw/common/error.hpp"
#include "host_sw/common/parallel.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/formats/volume.hpp"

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

// Round half away from zero, like llround, but inline (llround is a libm
// call, and the host does seven of them per ray).
int64_t round_to_int(double v) { return v >= 0 ? int64_t(v + 0.5) : -int64_t(-v + 0.5); }

int64_t to_fixed(double v) { return round_to_int(v * double(kOne)); }

// Narrows [k0, k1] to the raypoints k whose coordinate e + k*d lies in
// 0 .. limit-1 (all integers, units of 2^-16), given inv = 1.0 / |d|. Returns
// false if none can. The bounds are the exact integer floors and ceilings of
// the quotients.
inline bool clip_axis_inv(int64_t e, int64_t d, double inv, int64_t limit, int64_t& k0, int64_t& k1) {
  if (d == 0) return e >= 0 && e < limit;
  if (d > 0) {
    k0 = std::max(k0, ceil_div(-e, d, inv));
    k1 = std::min(k1, floor_div(limit - 1 - e, d, inv));
  } else {
    k0 = std::max(k0, ceil_div(e - (limit - 1), -d, inv));
    k1 = std::min(k1, floor_div(e, -d, inv));
  }
  return k0 <= k1;
}

#ifdef RBCVR_SETUP_AVX512
// Eight rays per AVX-512 register. Every operation is an IEEE double add,
// multiply, divide or square root with explicit round-to-nearest (the _round
// intrinsics are builtins the compiler cannot contract into FMAs), in the
// scalar code's order, so each lane gives the scalar code's bits.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq")
constexpr int kRn = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
// (The all-lanes mask forms: GCC 12's unmasked ones warn on an undefined source.)
inline __m512d vadd(__m512d a, __m512d b) { return _mm512_mask_add_round_pd(a, 0xff, a, b, kRn); }
inline __m512d vsub(__m512d a, __m512d b) { return _mm512_mask_sub_round_pd(a, 0xff, a, b, kRn); }
inline __m512d vmul(__m512d a, __m512d b) { return _mm512_mask_mul_round_pd(a, 0xff, a, b, kRn); }
inline __m512d vdiv(__m512d a, __m512d b) { return _mm512_mask_div_round_pd(a, 0xff, a, b, kRn); }
inline __m512d vsqrt(__m512d a) { return _mm512_mask_sqrt_round_pd(a, 0xff, a, kRn); }
// round_to_int per lane: v >= 0 ? int64(v + 0.5) : -int64(-v + 0.5).
inline __m512i vround(__m512d v) {
  const __m512d zero = _mm512_setzero_pd();
  const __mmask8 neg = ~_mm512_cmp_pd_mask(v, zero, _CMP_GE_OQ);
  const __m512d a = _mm512_mask_sub_pd(v, neg, zero, v);  // -v where negative
  const __m512i t = _mm512_cvttpd_epi64(vadd(a, _mm512_set1_pd(0.5)));
  return _mm512_mask_sub_epi64(t, neg, _mm512_setzero_si512(), t);
}
// std::clamp(v, lo, hi): v < lo ? lo : (hi < v ? hi : v).
inline __m512d vclamp(__m512d v, __m512d lo, __m512d hi) {
  __m512d r = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(v, lo, _CMP_LT_OQ), v, lo);
  return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(hi, v, _CMP_LT_OQ), r, hi);
}
#pragma GCC pop_options
#endif

// What a ray's setup reads: the frame-wide constants of setup_rays.
struct SetupCtx {
  const double *cx, *cy, *cz, *rx, *ry, *rz;  // column[x] and row[y], per component
  const uint32_t* xy;
  size_t n;
  RayParams* all;
  uint8_t* hit;
  uint32_t W;
  int64_t ex, ey, ez, lx, ly, lz;
  double step, d_near, cue_span, f_max, cue_near, cue_far;
  double phase[16];  // jitter * dither_phase(x, y), at (y & 3) * 4 + (x & 3)
};

// The integer part of a ray's setup once its increments, origin and the
// reciprocals 1 / |d| are known: clip, fill r, the skip table. Returns false
// for a ray that misses.
inline bool clip_and_fill(const SetupCtx& c, uint32_t id, const int64_t d[3], const int64_t o[3],
                          const double inv[3], RayParams& r, int64_t& k0, int64_t& k1) {
  k0 = 0;
  k1 = INT64_MAX / 4;
  if (!clip_axis_inv(o[0], d[0], inv[0], c.lx, k0, k1) || !clip_axis_inv(o[1], d[1], inv[1], c.ly, k0, k1) ||
      !clip_axis_inv(o[2], d[2], inv[2], c.lz, k0, k1))
    return false;
  k1 = std::min(k1, k0 + kMaxRaypoints - 1);
  r.id = id;
  r.X = uint32_t(o[0] + k0 * d[0]);
  r.Y = uint32_t(o[1] + k0 * d[1]);
  r.Z = uint32_t(o[2] + k0 * d[2]);
  r.dX = int32_t(d[0]);
  r.dY = int32_t(d[1]);
  r.dZ = int32_t(d[2]);
  r.N = uint16_t(k1 - k0 + 1);
  r.octant = octant_of(r.dX, r.dY, r.dZ);
  return true;
}

// F0 and dF from the rounded first F and the unrounded dF quotient.
inline void finish_cue(const SetupCtx& c, RayParams& r, int64_t f0, int64_t df) {
  const int64_t last = r.N - 1;
  if (!last) df = 0;
  while (f0 + last * df < 0) ++df;
  while (f0 + last * df > int64_t(c.f_max)) --df;
  r.F0 = uint32_t(f0);
  r.dF = int32_t(df);
}

#ifdef RBCVR_SETUP_AVX512
bool have_avx512_setup() {
  static const bool ok = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  return ok;
}

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq")
inline __m512d vcue(const SetupCtx& c, __m512d t) {
  const __m512d zero = _mm512_setzero_pd();
  const __m512d u = vclamp(vdiv(vsub(t, _mm512_set1_pd(c.d_near)), _mm512_set1_pd(c.cue_span)), zero,
                           _mm512_set1_pd(1.0));
  const __m512d v = vmul(_mm512_set1_pd(c.f_max),
                         vadd(_mm512_set1_pd(c.cue_near), vmul(_mm512_set1_pd(c.cue_far - c.cue_near), u)));
  return vclamp(v, zero, _mm512_set1_pd(c.f_max));
}

inline __m512i iabs(__m512i a) { return _mm512_mask_abs_epi64(a, 0xff, a); }
inline __m512i imax(__m512i a, __m512i b) { return _mm512_mask_max_epi64(a, 0xff, a, b); }
inline __m512i imin(__m512i a, __m512i b) { return _mm512_mask_min_epi64(a, 0xff, a, b); }
// skip_table for eight rays: the same operations per lane.
inline void vskip_table(__m512i dx, __m512i dy, __m512i dz, int64_t m[kSkipCodes][8]) {
  const __m512i one = _mm512_set1_epi64(1);
  const __m512i dmax = imax(imax(iabs(dx), iabs(dy)),
                                        imax(iabs(dz), one));
  const __m512d inv = vdiv(_mm512_set1_pd(1.0), _mm512_cvtepi64_pd(dmax));
  for (int s = 1; s < kSkipCodes; ++s) {
    const __m512i a = _mm512_set1_epi64(int64_t(s) * kOne);
    __m512i v = _mm512_cvttpd_epi64(vmul(_mm512_set1_pd(double(int64_t(s) * kOne)), inv));
    v = _mm512_mask_sub_epi64(v, _mm512_cmpgt_epi64_mask(_mm512_mullo_epi64(v, dmax), a), v, one);
    v = _mm512_mask_add_epi64(v, _mm512_cmple_epi64_mask(_mm512_mullo_epi64(_mm512_add_epi64(v, one), dmax), a), v,
                              one);
    v = imin(imax(v, one), _mm512_set1_epi64(kMaxRaypoints));
    _mm512_store_si512(m[s], v);
  }
}

// floor_div per lane (the same compares); lanes with b = 0 give garbage.
inline __m512i vfloor_div(__m512i a, __m512i b, __m512d inv) {
  const __m512i one = _mm512_set1_epi64(1);
  __m512i q = _mm512_cvttpd_epi64(vmul(_mm512_cvtepi64_pd(a), inv));
  q = _mm512_mask_sub_epi64(q, _mm512_cmpgt_epi64_mask(_mm512_mullo_epi64(q, b), a), q, one);
  q = _mm512_mask_sub_epi64(q, _mm512_cmpgt_epi64_mask(_mm512_mullo_epi64(q, b), a), q, one);
  return _mm512_mask_add_epi64(q, _mm512_cmple_epi64_mask(_mm512_mullo_epi64(_mm512_add_epi64(q, one), b), a), q,
                               one);
}

// clip_axis_inv per lane: narrows k0, k1 and returns the lanes that can still hit
// on this axis (d = 0: e inside). For d > 0 the bounds are -floor(e / d) and
// floor((limit-1-e) / d), for d < 0 -floor((limit-1-e) / -d) and floor(e / -d).
inline __mmask8 vclip_axis(__m512i e, __m512i d, __m512d inv, int64_t limit, __m512i& k0, __m512i& k1) {
  const __m512i zero = _mm512_setzero_si512(), lim = _mm512_set1_epi64(limit);
  const __m512i ad = iabs(d);
  const __m512i fe = vfloor_div(e, ad, inv), fb = vfloor_div(_mm512_sub_epi64(_mm512_set1_epi64(limit - 1), e), ad, inv);
  const __mmask8 pos = _mm512_cmpgt_epi64_mask(d, zero), nz = _mm512_cmpneq_epi64_mask(d, zero);
  const __m512i lo = _mm512_sub_epi64(zero, _mm512_mask_blend_epi64(pos, fb, fe));
  const __m512i hi = _mm512_mask_blend_epi64(pos, fe, fb);
  k0 = _mm512_mask_max_epi64(k0, nz, k0, lo);
  k1 = _mm512_mask_min_epi64(k1, nz, k1, hi);
  const __mmask8 inside = _mm512_cmpge_epi64_mask(e, zero) & _mm512_cmplt_epi64_mask(e, lim);
  return __mmask8(nz | inside);
}

// Rays 8g .. 8g+7 (lanes past n repeat the last ray and are dropped).
void setup_group_avx512(const SetupCtx& c, size_t g) {
  const size_t i0 = g * 8;
  const int lanes = int(std::min<size_t>(8, c.n - i0));
  alignas(64) double cx[8], cy[8], cz[8], rx[8], ry[8], rz[8], ph[8];
  for (int l = 0; l < 8; ++l) {
    const uint32_t p = c.xy[i0 + size_t(std::min(l, lanes - 1))];
    const uint32_t px = p & 0xffff, py = p >> 16;
    cx[l] = c.cx[px], cy[l] = c.cy[px], cz[l] = c.cz[px];
    rx[l] = c.rx[py], ry[l] = c.ry[py], rz[l] = c.rz[py];
    ph[l] = c.phase[(py & 3) * 4 + (px & 3)];
  }
  // dir = normalize(column + row) = v * (1 / sqrt((v.x*v.x + v.y*v.y) + v.z*v.z)).
  const __m512d vx = vadd(_mm512_load_pd(cx), _mm512_load_pd(rx));
  const __m512d vy = vadd(_mm512_load_pd(cy), _mm512_load_pd(ry));
  const __m512d vz = vadd(_mm512_load_pd(cz), _mm512_load_pd(rz));
  const __m512d one = _mm512_set1_pd(1.0), fixed = _mm512_set1_pd(double(kOne)), step = _mm512_set1_pd(c.step);
  const __m512d inv = vdiv(one, vsqrt(vadd(vadd(vmul(vx, vx), vmul(vy, vy)), vmul(vz, vz))));
  const __m512i dxi = vround(vmul(vmul(vmul(vx, inv), step), fixed));
  const __m512i dyi = vround(vmul(vmul(vmul(vy, inv), step), fixed));
  const __m512i dzi = vround(vmul(vmul(vmul(vz, inv), step), fixed));
  const __m512d ddx = _mm512_cvtepi64_pd(dxi), ddy = _mm512_cvtepi64_pd(dyi), ddz = _mm512_cvtepi64_pd(dzi);
  const __m512d phase = _mm512_load_pd(ph);
  const __m512i ox = _mm512_add_epi64(_mm512_set1_epi64(c.ex), vround(vmul(phase, ddx)));
  const __m512i oy = _mm512_add_epi64(_mm512_set1_epi64(c.ey), vround(vmul(phase, ddy)));
  const __m512i oz = _mm512_add_epi64(_mm512_set1_epi64(c.ez), vround(vmul(phase, ddz)));
  // Clip on the three axes with 1 / |d| (inf where d = 0: unused there).
  __m512i k0 = _mm512_setzero_si512(), k1 = _mm512_set1_epi64(INT64_MAX / 4);
  __mmask8 hit = __mmask8((1u << lanes) - 1);
  hit &= vclip_axis(ox, dxi, vdiv(one, _mm512_abs_pd(ddx)), c.lx, k0, k1);
  hit &= vclip_axis(oy, dyi, vdiv(one, _mm512_abs_pd(ddy)), c.ly, k0, k1);
  hit &= vclip_axis(oz, dzi, vdiv(one, _mm512_abs_pd(ddz)), c.lz, k0, k1);
  hit &= _mm512_cmple_epi64_mask(k0, k1);
  // A ray longer than the 12-bit counter loses its far end.
  k1 = imin(k1, _mm512_add_epi64(k0, _mm512_set1_epi64(kMaxRaypoints - 1)));
  const __m512d len = vmul(vsqrt(vadd(vadd(vmul(ddx, ddx), vmul(ddy, ddy)), vmul(ddz, ddz))),
                           _mm512_set1_pd(1.0 / double(kOne)));  // / 2^16, exactly
  alignas(64) int64_t m[kSkipCodes][8];
  vskip_table(dxi, dyi, dzi, m);
  alignas(64) int64_t d[3][8], x[3][8], n8[8];
  _mm512_store_si512(d[0], dxi);
  _mm512_store_si512(d[1], dyi);
  _mm512_store_si512(d[2], dzi);
  _mm512_store_si512(x[0], _mm512_add_epi64(ox, _mm512_mullo_epi64(k0, dxi)));
  _mm512_store_si512(x[1], _mm512_add_epi64(oy, _mm512_mullo_epi64(k0, dyi)));
  _mm512_store_si512(x[2], _mm512_add_epi64(oz, _mm512_mullo_epi64(k0, dzi)));
  const __m512i n = _mm512_add_epi64(_mm512_sub_epi64(k1, k0), _mm512_set1_epi64(1));
  _mm512_store_si512(n8, n);
  bool ok[8];
  for (int l = 0; l < 8; ++l) {
    ok[l] = (hit >> l) & 1;
    if (!ok[l]) continue;
    const uint32_t p = c.xy[i0 + size_t(l)];
    RayParams& r = c.all[i0 + size_t(l)];
    r.id = (p >> 16) * c.W + (p & 0xffff);
    r.X = uint32_t(x[0][l]);
    r.Y = uint32_t(x[1][l]);
    r.Z = uint32_t(x[2][l]);
    r.dX = int32_t(d[0][l]);
    r.dY = int32_t(d[1][l]);
    r.dZ = int32_t(d[2][l]);
    r.N = uint16_t(n8[l]);
    r.octant = octant_of(r.dX, r.dY, r.dZ);
    r.m[0] = 1;
    for (int s = 1; s < kSkipCodes; ++s) r.m[s] = uint16_t(m[s][l]);
  }
  const __m512d k0d = _mm512_cvtepi64_pd(k0), k1d = _mm512_cvtepi64_pd(k1);
  // last = N - 1 (1 where the ray misses or N = 1: not used there).
  const __m512i last = _mm512_sub_epi64(n, _mm512_set1_epi64(1));
  const __m512d lastd = _mm512_cvtepi64_pd(
      _mm512_mask_blend_epi64(__mmask8(hit & _mm512_cmpgt_epi64_mask(last, _mm512_setzero_si512())),
                              _mm512_set1_epi64(1), last));
  // Depth cue: f0 = round(cue((k0 + phase) * len)), dF = round((cue((k1 + phase) * len) - f0) / last).
  const __m512i f0 = vround(vcue(c, vmul(vadd(k0d, phase), len)));
  const __m512d c1 = vcue(c, vmul(vadd(k1d, phase), len));
  const __m512i df = vround(vdiv(vsub(c1, _mm512_cvtepi64_pd(f0)), lastd));
  alignas(64) int64_t f0s[8], dfs[8];
  _mm512_store_si512(f0s, f0);
  _mm512_store_si512(dfs, df);
  for (int l = 0; l < lanes; ++l)
    if (ok[l]) {
      finish_cue(c, c.all[i0 + size_t(l)], f0s[l], dfs[l]);
      c.hit[i0 + size_t(l)] = 1;
    }
}
#pragma GCC pop_options
#endif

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
    throw Error("camera: fov " + format_num(cam.fov_deg) + " degrees must be over 0.01 and under 170");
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

const char* ray_order_name(RayOrder o) { return o == RayOrder::kHilbert ? "hilbert" : "blocks"; }

RayOrder parse_ray_order(const std::string& name) {
  if (name == "blocks") return RayOrder::kBlocks;
  if (name == "hilbert") return RayOrder::kHilbert;
  throw Error("rays: order '" + name + "' is not one of blocks, hilbert");
}

namespace {

// Point d of a Hilbert curve filling a side x side square (side a power of
// two): the curve is built from the finest level up, each level placing the
// quadrant given by two bits of d and turning the coarser levels' frame so
// that the quadrants join end to start.
void hilbert_point(uint32_t side, uint64_t d, uint32_t& x, uint32_t& y) {
  x = y = 0;
  for (uint32_t s = 1; s < side; s *= 2, d /= 4) {
    const uint32_t rx = 1 & uint32_t(d / 2), ry = 1 & (uint32_t(d) ^ rx);
    if (ry == 0) {
      if (rx == 1) x = s - 1 - x, y = s - 1 - y;
      std::swap(x, y);
    }
    x += s * rx;
    y += s * ry;
  }
}

}  // namespace

std::vector<uint32_t> issue_order(int width, int height, int block, RayOrder order) {
  if (order == RayOrder::kBlocks) return block_order(width, height, block);
  uint32_t side = 1;
  while (side < uint32_t(std::max(width, height))) side *= 2;
  std::vector<uint32_t> ids;
  ids.reserve(size_t(width) * height);
  for (uint64_t d = 0; d < uint64_t(side) * side; ++d) {
    uint32_t x, y;
    hilbert_point(side, d, x, y);
    if (x < uint32_t(width) && y < uint32_t(height)) ids.push_back(y * uint32_t(width) + x);
  }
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

// setup_rays with the vector path allowed or not (tests compare the two).
void setup_rays_into(const Camera& cam, int nx, int ny, int nz, const RaySettings& s, bool vector, FrameRays& out) {
  validate_camera(cam);
  validate_settings(s);
  check_dimensions(nx, ny, nz, "rays");
  out.frame = FrameParams{};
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
  // order. Pixel coordinates in block_order's order, without dividing ids: a
  // list that depends on the image and block size only, so it is kept for the
  // next frame. The scratch buffers (and `out.rays`, when the caller reuses it
  // from frame to frame) keep their memory: a frame allocates nothing once warm.
  const size_t n = size_t(W) * H;
  // (References bound here: inside the parallel bodies a thread_local name
  // would mean the worker's own buffer.)
  thread_local std::vector<uint32_t> xy_buffer;  // x | y << 16
  thread_local int xy_key[4] = {0, 0, 0, 0};     // W, H, block, order of xy_buffer
  thread_local std::vector<uint8_t> hit_buffer;
  std::vector<uint32_t>& xy = xy_buffer;
  std::vector<uint8_t>& hit = hit_buffer;
  if (xy_key[0] != W || xy_key[1] != H || xy_key[2] != s.block || xy_key[3] != int(s.order)) {
    xy = issue_order(W, H, s.block, s.order);
    for (uint32_t& v : xy) v = (v % uint32_t(W)) | (v / uint32_t(W)) << 16;
    xy_key[0] = W, xy_key[1] = H, xy_key[2] = s.block, xy_key[3] = int(s.order);
  }
  hit.assign(n, 0);
  // Every field of a hit is written below; misses are dropped, so stale
  // contents left from an earlier frame never show.
  std::vector<RayParams>& all = out.rays;
  all.resize(n);
  std::vector<double> comp(3 * size_t(W + H));  // column[x].x, .y, .z, then row[y].x, .y, .z
  double* const cc = comp.data();
  double* const rc = cc + 3 * size_t(W);
  for (int x = 0; x < W; ++x) cc[x] = column[x].x, cc[W + x] = column[x].y, cc[2 * W + x] = column[x].z;
  for (int y = 0; y < H; ++y) rc[y] = row[y].x, rc[H + y] = row[y].y, rc[2 * H + y] = row[y].z;
  SetupCtx c{cc,  cc + W, cc + 2 * W, rc, rc + H, rc + 2 * H, xy.data(), n,          all.data(),
             hit.data(), uint32_t(W), ex, ey, ez, lx, ly, lz, s.step, d_near, cue_span, f_max,
             s.cue_near, s.cue_far, {}};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) c.phase[y * 4 + x] = s.jitter * dither_phase(x, y);
#ifdef RBCVR_SETUP_AVX512
  if (vector && have_avx512_setup()) {
    parallel_for((n + 7) / 8, s.threads, [&](size_t g) { setup_group_avx512(c, g); }, 32);
  } else
#endif
  {
    (void)vector;
    parallel_for(n, s.threads, [&](size_t i) {
      const int px = int(xy[i] & 0xffff), py = int(xy[i] >> 16);
      const uint32_t id = uint32_t(py) * uint32_t(W) + uint32_t(px);
      const glm::dvec3 dir = glm::normalize(column[px] + row[py]);
      // Raypoint k sits at eye + k * d, in fixed point, so every ray samples
      // spheres of radius k * step around the eye; the clipping is exact integer
      // arithmetic on exactly the positions the VU will compute.
      const int64_t d[3] = {to_fixed(dir.x * s.step), to_fixed(dir.y * s.step), to_fixed(dir.z * s.step)};
      // The grid's origin, shifted by a fraction of a step per pixel when
      // jittering (an ordered-dither phase that breaks the rings of equal
      // sample phase on surfaces into a fine pattern).
      const double phase = c.phase[(py & 3) * 4 + (px & 3)];
      const int64_t o[3] = {ex + round_to_int(phase * double(d[0])), ey + round_to_int(phase * double(d[1])),
                            ez + round_to_int(phase * double(d[2]))};
      const double inv[3] = {1.0 / double(std::abs(d[0])), 1.0 / double(std::abs(d[1])),
                             1.0 / double(std::abs(d[2]))};
      int64_t k0, k1;
      RayParams& r = all[i];
      if (!clip_and_fill(c, id, d, o, inv, r, k0, k1)) return;
      skip_table(r.dX, r.dY, r.dZ, r.m);
      // Depth cue: linear along the ray, so one increment; rounding is corrected
      // so that the last raypoint's F stays in 0..65535.
      const double len = glm::length(glm::dvec3(d[0], d[1], d[2])) / kOne;  // actual step
      const int64_t f0 = round_to_int(cue((double(k0) + phase) * len));
      const int64_t last = r.N - 1;
      const int64_t df = last ? round_to_int((cue((double(k1) + phase) * len) - double(f0)) / double(last)) : 0;
      finish_cue(c, r, f0, df);
      hit[i] = 1;
    }, 256);
  }
  // Compact in place: the hits keep their issue order.
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i)
    if (hit[i]) {
      if (kept != i) all[kept] = all[i];
      ++kept;
    }
  all.resize(kept);
}

FrameRays setup_rays_path(const Camera& cam, int nx, int ny, int nz, const RaySettings& s, bool vector) {
  FrameRays out;
  setup_rays_into(cam, nx, ny, nz, s, vector, out);
  return out;
}

FrameRays setup_rays(const Camera& cam, int nx, int ny, int nz, const RaySettings& s) {
  return setup_rays_path(cam, nx, ny, nz, s, true);
}

void setup_rays(const Camera& cam, int nx, int ny, int nz, const RaySettings& s, FrameRays& out) {
  setup_rays_into(cam, nx, ny, nz, s, true, out);
}

Camera far_view(int nx, int ny, int nz) { return default_camera(nx, ny, nz); }

Camera magnified_view(int nx, int ny, int nz) {
  Camera c = default_camera(nx, ny, nz);
  c.fov_deg /= 2.5;  // a magnified portion of the same picture (paper figure 14b)
  return c;
}

std::vector<Camera> sweep_views(int nx, int ny, int nz, int steps) {
  if (steps < 2) throw Error("camera presets: sweep steps " + std::to_string(steps) + " must be at least 2");
  const Camera far = far_view(nx, ny, nz);
  const glm::dvec3 centre = far.target;
  const glm::dvec3 back = glm::normalize(far.eye - far.target);
  const double d_far = glm::length(far.eye - far.target);
  std::vector<Camera> out;
  for (int i = 0; i < steps; ++i) {
    // Eye distance from the centre 2 * d_far * (1 - u)^2: quadratic, so the
    // steps are dense near and inside the volume, where the hit ratio changes.
    const double u = double(i) / (steps - 1);
    const double d = 2 * d_far * (1 - u) * (1 - u);
    Camera c = far;
    c.eye = centre + back * d;
    c.target = c.eye - back;  // looking the same way, also from inside
    out.push_back(c);
  }
  return out;
}

}  // namespace rbcvr
