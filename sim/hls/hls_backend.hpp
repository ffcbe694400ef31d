// The clocked HLS models behind the VuBackend door:
//   "hls"         every ray through hls::Vu with an ideal memory (the unit alone,
//                 BackendOptions::memory_latency clocks a fetch), rays spread
//                 over host threads in chunks, one unit per chunk
//                 (sim/chunked_backend.hpp);
//   "hls-fit"     the same for hls::VuFit<2>, the twin of the board's VU;
//   "hls-system"  the clocked system model (sim/hls/system_model.hpp): 1 or 2
//                 units, the Manhattan cache and PCI line fills, with clocks,
//                 hits, misses and bus cycles in the returned RunStats.
#pragma once
#include <cstddef>
#include <cstdint>

#include "host_sw/backend/vu_backend.hpp"
#include "sim/chunked_backend.hpp"
#include "sim/ideal_memory.hpp"

namespace rbcvr::sim {

// Runs rays[0..n) through one hls::Vu (frame registers first, then each ray's
// writes while the previous ray runs) with an ideal memory; results[i] gets
// rays[i]'s result. Returns false if the unit did not finish within
// max_clocks (0: a limit from the ray count).
bool run_hls_rays(const RbcImage& img, const uint8_t* weights, const FrameParams& frame, const RayParams* rays,
                  size_t n, RayResult* results, const IdealMemory::Config& mem, UnitRunStats* stats,
                  uint64_t max_clocks = 0);

}  // namespace rbcvr::sim

namespace rbcvr {

// Registers "hls", "hls-fit" and "hls-system"; call once before make_backend().
void register_hls_backends();

}  // namespace rbcvr
