// The back end of a clocked unit alone (hls::Vu, hls::VuFit, the Verilated
// RtlVu): every ray through a unit with an ideal memory of
// BackendOptions::memory_latency clocks a fetch. The rays go in chunks of
// 256, each chunk on a fresh unit, the chunks spread over host threads. A
// ray's result does not depend on the rays before it, so neither the split
// nor the thread count can change a result; the clocks reported are those of
// one unit running every chunk one after the other.
//
// A new unit model needs only a factory, unit = make(chunk index):
//   register_backend("name", "summary", [](const BackendOptions& o) {
//     return make_chunked_backend("name", o, [](size_t) { return MyUnit(); });
//   });
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "host_sw/common/error.hpp"
#include "host_sw/common/parallel.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "sim/clock_loop.hpp"
#include "sim/ideal_memory.hpp"

namespace rbcvr::sim {

struct UnitRunStats {
  uint64_t clocks = 0;     // from the first frame-register write to the last result
  uint64_t raypoints = 0;  // visited raypoints
  uint64_t requests = 0;   // element fetches (squashed speculative ones included)
  bool errors = false;     // a sticky error flag of the unit or a bad memory address
  bool finished = false;   // every ray's result came back within the clock limit
};

// Runs rays[0..n) through `unit` (frame registers first, then each ray's
// writes while the previous ray runs) with an ideal memory; results[i] gets
// rays[i]'s result. max_clocks 0: a limit from the ray count.
template <class Unit>
UnitRunStats run_unit_rays(Unit& unit, const RbcImage& img, const uint8_t* weights, const FrameParams& frame,
                           const RayParams* rays, size_t n, RayResult* results, const IdealMemory::Config& mem,
                           uint64_t max_clocks = 0) {
  IdealPorts ports(img, frame.base, mem);
  if (max_clocks == 0) max_clocks = clock_limit(n, 8 + uint64_t(mem.latency));
  const LoopStats ls = run_clocked(&unit, 1, ports, weights, frame, rays, n, results, max_clocks);
  UnitRunStats s;
  s.clocks = ls.clocks;
  s.raypoints = ls.raypoints;
  s.requests = ports.requests();
  s.errors = ls.errors || ports.bad_addresses() != 0;
  s.finished = ls.finished;
  return s;
}

template <class MakeUnit>
class ChunkedUnitBackend : public VuBackend {
 public:
  ChunkedUnitBackend(std::string name, const BackendOptions& o, MakeUnit make)
      : name_(std::move(name)), threads_(o.threads), make_(std::move(make)) {
    mem_.latency = o.memory_latency;
  }
  std::string name() const override { return name_; }
  RunStats run(const FrameSetup& setup, const std::vector<RayParams>& rays, std::vector<RayResult>& results) override {
    check_frame(setup);
    check_rays(rays);
    results.assign(rays.size(), RayResult{});
    constexpr size_t kChunk = 256;
    const size_t chunks = (rays.size() + kChunk - 1) / kChunk;
    std::vector<UnitRunStats> per(chunks);
    parallel_for(
        chunks, threads_,
        [&](size_t c) {
          const size_t begin = c * kChunk;
          const size_t n = std::min(kChunk, rays.size() - begin);
          auto unit = make_(c);
          per[c] = run_unit_rays(unit, *setup.image, setup.weights, setup.frame, rays.data() + begin, n,
                                 results.data() + begin, mem_);
          if (!per[c].finished) throw Error(name_ + ": the clocked unit did not finish its rays");
          if (per[c].errors) throw Error(name_ + ": the clocked unit raised an error flag");
        },
        1);
    RunStats st;
    st.clocked = true;
    for (const UnitRunStats& p : per) {
      st.clocks += p.clocks;
      st.fetches += p.requests;
    }
    st.hits = st.fetches;  // an ideal memory answers every fetch like a hit
    return st;
  }

 private:
  std::string name_;
  int threads_;
  IdealMemory::Config mem_;
  MakeUnit make_;
};

template <class MakeUnit>
std::unique_ptr<VuBackend> make_chunked_backend(std::string name, const BackendOptions& o, MakeUnit make) {
  return std::make_unique<ChunkedUnitBackend<MakeUnit>>(std::move(name), o, std::move(make));
}

}  // namespace rbcvr::sim
