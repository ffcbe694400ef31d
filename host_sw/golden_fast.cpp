#include "golden_fast.hpp"

#include "golden_vu.hpp"
#include "weight_table.hpp"

namespace rbcvr {

FastImage make_fast_image(const RbcImage& img) {
  FastImage f;
  f.slots = img.slots.data();
  for (uint32_t v = 0; v < 256; ++v) {
    // AddressMap::omega is linear in bits: each axis's share is omega of
    // that coordinate alone (the others 0). Bit 0 of x never matters.
    f.ox[v] = img.map.omega(v, 0, 0);
    f.oy[v] = img.map.omega(0, v, 0);
    f.oz[v] = img.map.omega(0, 0, v);
  }
  return f;
}

namespace {

inline uint32_t address(const FastImage& img, uint32_t px, uint32_t py, uint32_t pz) {
  return img.ox[px >> kFracBits] | img.oy[py >> kFracBits] | img.oz[pz >> kFracBits];
}

// golden_ray with the changes listed in golden_fast.hpp. The weight look-up is
// left out where it cannot change anything: C lies in Cu - dC .. Cu (because
// (W*dC + 128) >> 8 <= dC for W <= 255), so Cu < T is below the threshold and
// Cu - dC >= T above it; and once an opaque ray has landed, a raypoint whose
// largest possible I does not exceed O only counts as full.
RayResult one_ray(const FastImage& img, const uint8_t* weights, const FrameParams& f, const RayParams& r) {
  constexpr uint32_t kAhead = 6;
  RayResult o;
  o.id = r.id;
  uint32_t px = r.X & kPositionMask, py = r.Y & kPositionMask, pz = r.Z & kPositionMask, fq = r.F0;
  int32_t remaining = r.N;
  const uint32_t shift = 8 + 3 * (r.octant & 7u);
  uint32_t ix[kSkipCodes], iy[kSkipCodes], iz[kSkipCodes], iF[kSkipCodes];
  for (int k = 0; k < kSkipCodes; ++k) {
    ix[k] = r.m[k] * uint32_t(r.dX);
    iy[k] = r.m[k] * uint32_t(r.dY);
    iz[k] = r.m[k] * uint32_t(r.dZ);
    iF[k] = r.m[k] * uint32_t(r.dF);
  }
  const uint32_t ax = kAhead * uint32_t(r.dX), ay = kAhead * uint32_t(r.dY), az = kAhead * uint32_t(r.dZ);
  const uint32_t thr = f.threshold;
  const int32_t landing = int32_t(f.landing_run) + 1;
  RayCounters n;
  while (remaining > 0) {
    // Fetch the element kAhead raypoints on, assuming no skip (inside objects,
    // where the fetches cost most, that is where the ray will be).
    __builtin_prefetch(&img.slots[address(img, (px + ax) & kPositionMask, (py + ay) & kPositionMask,
                                          (pz + az) & kPositionMask)]);
    const uint32_t e = img.slots[address(img, px, py, pz)];
    ++n.visited;
    uint32_t s = 0;
    if (element::empty(e)) {
      s = (e >> shift) & 7u;
      ++n.empty;
    } else {
      const uint32_t t = element::tag(e);
      const uint8_t prop = f.materials[t];
      const uint32_t cu = element::cu(e), dc = element::dc(e);
      const uint32_t cue = (fq >> 8) & 0xFFu;
      if (prop != kOpaque && prop != kTranslucent) {
        ++n.discarded;
      } else if (cu < thr) {
        ++n.below;
      } else if (prop == kOpaque && o.landed && cu >= dc && cu - dc >= thr && ((cu * cue + 128) >> 8) <= o.opaque) {
        ++n.full;
      } else {
        int32_t c = int32_t(cu);
        if (dc) {
          const uint32_t x0 = (px >> kFracBits) & 1u;
          const uint32_t a = (px >> 12) & 0xFu, b = (py >> 12) & 0xFu, g = (pz >> 12) & 0xFu;
          c -= int32_t((weights[weight_address(element::corners(e, x0), a, b, g)] * dc + 128) >> 8);
        }
        if (c < int32_t(thr)) {
          ++n.below;
        } else {
          ++n.full;
          const uint32_t i = (uint32_t(c) * cue + 128) >> 8;
          if (prop == kTranslucent) {
            const uint32_t sum = o.acc[t] + i;
            o.acc[t] = sum > kAccMax ? kAccMax : sum;
          } else {
            if (i > o.opaque) o.opaque = uint8_t(i);
            if (!o.landed) {
              o.landed = 1;
              if (landing < remaining) remaining = landing;
            }
          }
        }
      }
    }
    px = (px + ix[s]) & kPositionMask;
    py = (py + iy[s]) & kPositionMask;
    pz = (pz + iz[s]) & kPositionMask;
    fq += iF[s];
    const int32_t step = int32_t(r.m[s]);
    remaining = remaining > step ? remaining - step : 0;
  }
  o.count = n;
  return o;
}

}  // namespace

void fast_golden_rays(const FastImage& img, const uint8_t* weights, const FrameParams& f, const RayParams* rays,
                      RayResult* results, size_t n) {
  for (size_t i = 0; i < n; ++i) results[i] = one_ray(img, weights, f, rays[i]);
}

}  // namespace rbcvr
