// A fast path of the golden model: the same per-raypoint function as
// golden_ray (golden_vu.hpp), restructured for a CPU. tests/test_render.cpp
// proves it bit-identical to golden_ray, counters included, on rendered
// frames and on constrained-random rays (wrapping positions, reserved
// material codes, odd skip tables).
//
// What differs is only how the work is scheduled, not what is computed:
//  - the element address Omega is three table look-ups OR-ed together
//    (Omega is a bit-field concatenation, so it splits per axis);
//  - the eight skip increments m[s]*d per ray are precomputed, as the paper's
//    SRAM-based incrementers do (figure 12);
//  - the element a few raypoints ahead is prefetched (the next position
//    depends on the element just fetched, so the fetches would otherwise
//    queue one behind the other);
//  - the weight look-up is skipped where its result cannot matter.
#pragma once
#include <cstddef>
#include <cstdint>

#include "rbc_format.hpp"
#include "vu_types.hpp"

namespace rbcvr {

struct FastImage {
  const uint32_t* slots = nullptr;
  uint32_t ox[256], oy[256], oz[256];  // Omega = ox[x] | oy[y] | oz[z] (x & ~1 implied)
};

FastImage make_fast_image(const RbcImage& img);

// results[i] = golden_ray(img, weights, frame, rays[i]) for i < n.
void fast_golden_rays(const FastImage& img, const uint8_t* weights, const FrameParams& frame,
                      const RayParams* rays, RayResult* results, size_t n);

}  // namespace rbcvr
