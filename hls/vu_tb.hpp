// Testbench side of the Visualization Unit (NOT synthesizable; excluded from
// the rule scan of tests/test_hls_rules.cpp): the host's register writes, an
// ideal code-element memory with a fixed latency, the weight PROM, and a
// driver that runs a list of rays through one clocked unit.
#pragma once
#include <cstddef>
#include <cstdint>

#include "rbc_format.hpp"
#include "vu.hpp"
#include "vu_types.hpp"

namespace hls::tb {

struct RegWrite {
  uint8_t addr = 0;
  uint32_t data = 0;
};

inline constexpr int kFrameWrites = 5;
inline constexpr int kRayWrites = 6 + 5 * kSkipEntries + 1;  // scalars, SRAM, START

// The per-frame registers (base, bits, T, L, P).
void frame_writes(const rbcvr::FrameParams& f, RegWrite out[kFrameWrites]);
// The per-ray shadow registers and increment SRAM, then START. `tag` comes
// back with the result. The host computes the SRAM products m[s]*d here.
void ray_writes(const rbcvr::RayParams& r, uint32_t tag, RegWrite out[kRayWrites]);

// The result registers of a unit as a RayResult (id left 0).
rbcvr::RayResult result_of(const VuOut& o);

// A code-element memory with a fixed (or bounded random) latency in clocks.
// Registered outputs like the unit's: evaluate out() of everything, then tick.
class IdealMemory {
 public:
  struct Config {
    int latency = 2;        // clocks from the accepting edge to the response (1..32)
    int max_extra = 0;      // plus a random 0..max_extra per request
    int stall_percent = 0;  // chance that req_ready is low in a clock
    uint32_t seed = 1;
  };
  IdealMemory(const rbcvr::RbcImage* img, uint32_t base, const Config& cfg);
  bool req_ready() const { return ready_q_; }
  bool rsp_valid() const { return valid_[cycle_ % kSlots]; }
  uint32_t rsp_data() const { return data_[cycle_ % kSlots]; }
  void tick(bool req_valid, uint32_t req_addr);
  uint64_t requests() const { return requests_; }
  uint64_t bad_addresses() const { return bad_; }

 private:
  static constexpr int kSlots = 64;
  uint32_t rand();
  const rbcvr::RbcImage* img_;
  uint32_t base_;
  Config cfg_;
  bool valid_[kSlots] = {};
  uint32_t data_[kSlots] = {};
  uint64_t cycle_ = 0, requests_ = 0, bad_ = 0;
  bool ready_q_ = true;
  uint32_t rng_;
};

// The weight PROM: data one clock after the address.
class Prom {
 public:
  explicit Prom(const uint8_t* table) : table_(table) {}
  uint8_t data() const { return data_q_; }
  void tick(uint32_t addr) { data_q_ = table_[addr & (rbcvr::kWeightTableSize - 1)]; }

 private:
  const uint8_t* table_;
  uint8_t data_q_ = 0;
};

struct RunStats {
  uint64_t clocks = 0;     // from the first frame-register write to the last result
  uint64_t raypoints = 0;  // visited raypoints
  uint64_t requests = 0;   // element fetches (squashed speculative ones included)
  bool errors = false;     // a sticky error flag of the unit or a bad memory address
};

// Runs rays[0..n) through one unit (frame registers first, then each ray's
// writes while the previous ray runs) with an ideal memory; results[i] gets
// rays[i].id. Returns false if the unit did not finish within max_clocks.
bool run_rays(const rbcvr::RbcImage& img, const uint8_t* weights, const rbcvr::FrameParams& frame,
              const rbcvr::RayParams* rays, size_t n, rbcvr::RayResult* results,
              const IdealMemory::Config& mem, RunStats* stats, uint64_t max_clocks = 0);

}  // namespace hls::tb
