// A clocked model of the accelerator around the Visualization Units (a
// performance model, not synthesizable): one or two units taking rays in turn
// (sim/clock_loop.hpp), a round-robin arbiter on their element request ports,
// the cache controller in front of a BlockCache (host_sw/perf/cache_model.hpp),
// and the PCI master doing a 4-data-phase burst line fill on a miss. One clock
// is one 33 MHz PCI clock (30 ns). docs/hls_vu.md discusses it.
#pragma once
#include <cstdint>
#include <vector>

#include "host_sw/common/params.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/formats/vu_types.hpp"
#include "host_sw/perf/cache_model.hpp"

namespace rbcvr::sim {

// A line fill, in PCI clocks: bus arbitration (REQ# to GNT#), the address
// phase, the host bridge's initial latency before the first TRDY#, the four
// data phases of the burst, and the write of the last word into the cache RAM
// from which the element is forwarded. Defaults sum to 15 clocks = 450 ns, the
// paper's line fill.
struct PciTiming {
  int arbitration = 2;
  int address = 1;
  int initial_latency = 7;
  int data_phases = 4;
  int cache_write = 1;
  int fill_clocks() const { return arbitration + address + initial_latency + data_phases + cache_write; }
};

// The host's own transactions on the PCI bus, which line fills queue behind:
// a ray's burst and a result's reads. Zero: the host feeds the units'
// register ports off the bus.
struct HostBus {
  int ray_overhead = 0;   // bus clocks of a ray burst beyond its data words (ray_words(rmax))
  int result_clocks = 0;  // bus clocks to collect one result (STATUS on INTA#, the eight words)
  // Bus clocks a line fill holds the bus (address phase, initial latency,
  // data phases, turnaround); the rest of its latency leaves the bus free
  // for others. 0: the fill holds it for all of fill_clocks().
  int fill_hold = 0;
  // Clocks the cache controller holds a hit before it takes the next
  // request; the unit sees the element hit_clocks after the take (the
  // board's pad registers add the difference). 0: hit_clocks.
  int hit_busy = 0;
  // With hit_busy and hit_under_miss: the board's controller, which has one
  // lookup slot and one fill slot. A lookup is decided decide_clocks after
  // its take; a miss moves into the fill slot (the lookup slot takes the
  // next request hit_busy after the take), and a lookup that misses, or hits
  // the block being filled, while the fill slot is busy is taken again when
  // the fill slot frees, fill_release clocks before the fill's answer
  // reaches the unit.
  int decide_clocks = 0;
  int fill_release = 0;
};

// The board's clocks as its VUs see them (measured on the board's
// co-simulation, docs/rtl.md "Models against the board"): a hit from the
// request's acceptance to the element at the unit, the clocks a fill takes
// beyond the paper's 15, the host's bus clocks per ray beyond its data words
// and per result. The fill's extra clocks are fitted, not measured: 5 (a
// fill 20 clocks to the unit) puts the model within +2.4 % to +5.2 % of the
// board on the figure 14a frame, where the co-simulation's 21 gave +5.0 % to
// +7.8 % (docs/rtl.md "The models against the board").
inline constexpr int kBoardHitClocks = 6;
inline constexpr int kBoardFillExtra = 5;
inline constexpr int kBoardRayOverhead = 4;
inline constexpr int kBoardResultClocks = 22;
inline constexpr int kBoardFillHold = 13;
inline constexpr int kBoardHitBusy = 4;
// The board's hit-under-miss controller (rtl/cache/rbcvr_board_cache_ctrl.v,
// HitUnderMiss = 1): the tag compare 3 clocks after the take; the fill slot
// frees in the clock after the fill's answer is on the pins, which the unit
// sees a clock later, so a deferred lookup is retaken a clock before that.
inline constexpr int kBoardDecideClocks = 3;
inline constexpr int kBoardFillRelease = 1;

// Which unit the model clocks: the k+1 VU (hls::Vu, as rtl/vu) or the 30 ns
// VU of the board (hls::VuFit<2>, as rtl/vu_fit).
enum class SystemUnit : uint8_t { kK1, kBoard };

struct SystemConfig {
  SystemUnit unit = SystemUnit::kK1;
  int vus = 2;                  // 1 or 2 Visualization Units
  int hit_clocks = 2;           // tag RAM lookup + cache RAM read: 60 ns, the paper's hit
  PciTiming pci;
  // Let the other unit's hits through while a fill is on the bus: with
  // host.hit_busy (the board) as the board's controller does it (HostBus),
  // else a controller that takes a request every clock.
  bool hit_under_miss = false;
  HostBus host;
  // The board's timing (docs/board.md): its VU, its cache device's hit and
  // fill clocks as the VU sees them, the host's traffic on the bus.
  static SystemConfig board(int vus = 2);
};

struct SystemStats {
  uint64_t clocks = 0;           // first register write to the last result
  uint64_t raypoints = 0;        // visited raypoints (the rays' counters)
  uint64_t fetches = 0;          // element requests served (squashed ones past a landing run included)
  uint64_t hits = 0, misses = 0;
  uint64_t bus_clocks = 0;       // clocks the PCI bus carried line fills
  uint64_t host_bus_clocks = 0;  // clocks it carried the host's rays and results (HostBus)
  uint64_t vu_busy_clocks[2] = {0, 0};
  bool errors = false;           // a unit's sticky error flag
  double ns() const { return double(clocks) * kPciClockNs; }
  double frame_rate_hz() const { return clocks ? 1e9 / ns() : 0.0; }
  double hit_ratio() const { return hits + misses ? double(hits) / double(hits + misses) : 0.0; }
};

// Runs the frame's rays (issue order) on the system. `cache` keeps its state:
// the caller invalidates it once per volume; begin_frame is called here.
// results (if given) receives every ray's result, rays[i] -> (*results)[i].
SystemStats run_system(const RbcImage& img, const uint8_t* weights, const FrameParams& frame,
                       const std::vector<RayParams>& rays, BlockCache& cache, const SystemConfig& cfg,
                       std::vector<RayResult>* results = nullptr);

}  // namespace rbcvr::sim
