// A fast path of the golden model: the same per-raypoint function as
// golden_ray (golden_vu.hpp), restructured for a CPU. tests/test_render.cpp
// and tests/test_golden_fast.cpp prove each kernel bit-identical to golden_ray,
// counters included, on rendered frames and on constrained-random rays
// (wrapping positions, reserved material codes, odd skip tables, lane seams).
//
// What differs is only how the work is scheduled, not what is computed:
//  - the element address Omega is three table look-ups OR-ed together
//    (Omega is a bit-field concatenation, so it splits per axis);
//  - the eight skip increments m[s]*d per ray are precomputed, as the paper's
//    SRAM-based incrementers do (figure 12);
//  - the element a few raypoints ahead is prefetched, in both kernels (the
//    next position depends on the element just fetched, so the fetches
//    would otherwise queue one behind the other);
//  - the scalar kernel skips the weight look-up where its result cannot matter;
//  - with AVX-512 (chosen at run time), sixteen rays advance in lockstep, one
//    per vector lane, and two such groups of sixteen in turn, so that one
//    group's element gather overlaps the other's arithmetic; a lane whose
//    ray has ended takes the next ray at once (rays end at different times).
//    With the PROM's own table the weight is computed in the lanes from its
//    definition (cheaper than a gather into 1 MiB); any other table is
//    gathered. Each ray's arithmetic stays its own, so every RayResult is
//    unchanged;
//  - the host threads take rays from one queue in guided batches of whole
//    screen-block strips, so neighbouring rays, which share cache blocks,
//    run on the same core.
#pragma once
#include <cstddef>
#include <cstdint>

#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/formats/vu_types.hpp"

namespace rbcvr {

struct FastImage {
  const uint32_t* slots = nullptr;
  uint8_t bx = 2, by = 2, bz = 2;      // the image's AddressMap
  uint32_t ox[256], oy[256], oz[256];  // Omega = ox[x] | oy[y] | oz[z] (x & ~1 implied)
};

FastImage make_fast_image(const RbcImage& img);

// Which implementation runs the rays. kAuto takes the vector kernel where the
// CPU has it; the others are for tests and benchmarks, which prove each one
// identical to golden_ray.
enum class FastKernel { kAuto, kScalar, kLanes16 };
bool fast_kernel_available(FastKernel kernel);
const char* fast_kernel_name(FastKernel kernel);  // what kAuto resolves to, for kAuto

// results[i] = golden_ray(img, weights, frame, rays[i]) for i < n, on
// `threads` host threads (0 = all cores; the results do not depend on it).
// Throws if `kernel` is not available on this CPU.
void fast_golden_rays(const FastImage& img, const uint8_t* weights, const FrameParams& frame,
                      const RayParams* rays, RayResult* results, size_t n, int threads = 1,
                      FastKernel kernel = FastKernel::kAuto);

}  // namespace rbcvr
