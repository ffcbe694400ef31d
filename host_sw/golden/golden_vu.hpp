// The golden model of one Visualization Unit: the per-raypoint function of
// docs/design.md section 9, written for reading. It is the bit-exact specification
// that the hls and rtl models are checked against.
#pragma once
#include <cstdint>

#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/formats/vu_types.hpp"
#include "tables/weight_table.hpp"

namespace rbcvr {

// What one raypoint saw: the address sequencer's cell and the element fetched.
struct RaypointEvent {
  uint32_t x, y, z;  // integer cell
  uint32_t element;
  RaypointClass cls;
};

struct NoObserver {
  void operator()(const RaypointEvent&) const {}
};

// Masks for the hardware's register widths (docs/formats.md): positions are
// 8.16 bits and wrap, the depth-cue multiplier sees bits 15:8 of F.
inline constexpr uint32_t kPositionMask = 0xFFFFFFu;

// The greyvalue processor's two arithmetic blocks, under the names they have
// in hls/vu.hpp (hls::mul8r, hls::sat_add) and rtl (rbcvr_mul8r.v,
// rbcvr_fit_mul8r2.v): the 8x8 multiplier with rounding, (a*b + 128) >> 8,
// and the 20-bit saturating accumulate.
inline constexpr uint32_t mul8r(uint32_t a, uint32_t b) { return (a * b + 128) >> 8; }
inline constexpr uint32_t sat_add(uint32_t acc, uint32_t i) { return acc + i > kAccMax ? kAccMax : acc + i; }

template <class Observer = NoObserver>
RayResult golden_ray(const RbcImage& img, const uint8_t* weights, const FrameParams& f,
                     const RayParams& ray, Observer&& observe = Observer{}) {
  RayResult out;
  out.id = ray.id;
  uint32_t px = ray.X & kPositionMask, py = ray.Y & kPositionMask, pz = ray.Z & kPositionMask;
  uint32_t fq = ray.F0;  // only bits 15:8 are ever read, so wrapping is harmless
  int32_t remaining = ray.N;
  const uint32_t octant = ray.octant & 7u;
  while (remaining > 0) {
    // Step 1: cell, offsets, element.
    const uint32_t x = px >> kFracBits, y = py >> kFracBits, z = pz >> kFracBits;
    const uint32_t a = (px >> 12) & 0xFu, b = (py >> 12) & 0xFu, g = (pz >> 12) & 0xFu;
    const uint32_t e = img.element_at(x & ~1u, y, z);
    ++out.count.visited;
    uint32_t s = 0;
    RaypointClass cls;
    // Step 2: classify and process.
    if (element::empty(e)) {
      s = element::skip(e, int(octant));
      cls = RaypointClass::kEmpty;
      ++out.count.empty;
    } else {
      const uint32_t t = element::tag(e);
      const uint8_t prop = f.materials[t];
      if (prop != kOpaque && prop != kTranslucent) {
        cls = RaypointClass::kDiscarded;
        ++out.count.discarded;
      } else {
        const uint32_t w = weights[weight_address(element::corners(e, x & 1u), a, b, g)];
        const int32_t c = int32_t(element::cu(e)) - int32_t(mul8r(w, element::dc(e)));
        if (c < int32_t(f.threshold)) {
          cls = RaypointClass::kBelow;
          ++out.count.below;
        } else {
          cls = RaypointClass::kFull;
          ++out.count.full;
          const uint32_t cue = (fq >> 8) & 0xFFu;
          const uint32_t i = mul8r(uint32_t(c), cue);
          if (prop == kTranslucent) {
            out.acc[t] = sat_add(out.acc[t], i);
          } else {
            if (i > out.opaque) out.opaque = uint8_t(i);
            if (!out.landed) {
              out.landed = 1;
              const int32_t run = int32_t(f.landing_run) + 1;
              if (run < remaining) remaining = run;
            }
          }
        }
      }
    }
    observe(RaypointEvent{x, y, z, e, cls});
    // Step 3: advance by m[s] raypoints.
    // Unsigned arithmetic: the registers wrap, as the hardware's do.
    const uint32_t step = ray.m[s];
    px = (px + step * uint32_t(ray.dX)) & kPositionMask;
    py = (py + step * uint32_t(ray.dY)) & kPositionMask;
    pz = (pz + step * uint32_t(ray.dZ)) & kPositionMask;
    fq += step * uint32_t(ray.dF);
    remaining = remaining > int32_t(step) ? remaining - int32_t(step) : 0;
  }
  return out;
}

}  // namespace rbcvr
