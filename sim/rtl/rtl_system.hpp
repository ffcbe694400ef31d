// The whole accelerator card in Verilog (rtl/top, module rbcvr_top: PCI
// unit, cache controller, arbiter, one or two VUs) under Verilator, on one
// PCI bus with the bus-functional host of sim/pci: the host CPU that
// enumerates the card and drives frames, host memory holding the .rbc memory
// image, the central arbiter, and the protocol monitor checking every clock
// (a violation ends the run with its clock and rule). The harness also
// serves the card's cache SRAM and weight PROMs. pImpl: no Verilator header
// leaks out of this file. docs/rtl.md describes the system and its clocks.
//
// A frame: enumerate the card (once after construction or reset), invalidate
// the cache once per loaded volume and wait for its valid sweep, write MDRP
// and the frame registers, then until every ray is back: read STATUS, read
// every valid result (eight words, the tag first), send the next ray to every
// VU whose shadow registers are free (one burst through the compact ray
// window), and when there was nothing to do stay off the bus for a while
// (poll_gap, doubling up to poll_gap_max).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "host_sw/common/params.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/formats/vu_types.hpp"
#include "host_sw/perf/cache_model.hpp"

namespace rbcvr::sim {

// PCI clocks by what the bus carried: the clock a transaction's master
// drives FRAME# or IRDY# (address phase to the turnaround clock, every
// attempt, Retry included) counts for that transaction's kind.
struct BusCycles {
  uint64_t fills = 0;         // the card's line fills
  uint64_t ray_writes = 0;    // the host's ray bursts
  uint64_t result_reads = 0;  // the host's result bursts
  uint64_t polls = 0;         // the host's STATUS reads
  uint64_t other = 0;         // configuration cycles, frame registers, control
  uint64_t idle = 0;          // nobody on the bus
  uint64_t busy() const { return fills + ray_writes + result_reads + polls + other; }
  uint64_t total() const { return busy() + idle; }
  BusCycles& operator-=(const BusCycles& o);
};

// The bus kinds of BusCycles, as the timeline's arrays are indexed.
enum class BusKind : uint8_t { kFill, kRay, kResult, kStatus, kOther, kIdle };
inline constexpr int kBusKinds = 6;

// A VU's clock: busy (a ray running: computing, or a hit's own round trip),
// waiting for an element (its request out longer than an uncontended hit's
// kVuHitRoundTrip clocks: a miss's fill, a deferred lookup, the other VU's
// take), idle (no ray, while the frame has rays not back).
enum class VuState : uint8_t { kBusy, kWait, kIdle };
inline constexpr int kVuStates = 3;
// The clocks an uncontended hit's request is out at the cache device's pins,
// from the first clock of req_valid to its rsp_valid (both counted): ready
// offered a clock after the ask, the answer 4 clocks after the take
// (rtl/cache/rbcvr_board_cache_ctrl.v).
inline constexpr int kVuHitRoundTrip = 6;

// The frame over time (RtlSystemOptions::timeline_bucket): per bucket of
// bucket_clocks clocks (the last one may be shorter) the bus clocks of each
// kind, classified as BusCycles counts them, and each VU's clocks by state.
// Every bucket's bus kinds sum to its length, so do each VU's states; the
// sums over the buckets are the frame's BusCycles and clocks.
struct RtlTimeline {
  uint64_t bucket_clocks = 0;
  uint64_t clocks = 0;
  int vus = 0;
  // The k+1 card has no request channel on its pins for the harness: its
  // VUs are busy or idle, never "wait" (false).
  bool vu_wait_known = false;
  std::vector<uint32_t> bus[kBusKinds];             // indexed by BusKind
  std::vector<uint32_t> vu[2][kVuStates];           // indexed by VuState
  size_t buckets() const { return bus[0].size(); }
};
// "rbcvr-timeline-1" JSON (docs/rtl.md, "The bus over time").
std::string timeline_json(const RtlTimeline& t);

struct RtlSystemStats {
  bool finished = false;    // every ray came back (false: stopped by stop_after)
  uint64_t clocks = 0;      // first frame-register write to the last result read
  uint64_t rays = 0, raypoints = 0;
  uint64_t fetches = 0, hits = 0, misses = 0;  // cache lookups
  BusCycles bus;            // over the frame's clocks
  uint64_t host_transactions = 0;
  uint64_t host_retries = 0, host_disconnects = 0;  // the card's target terminations seen by the host
  uint64_t memory_retries = 0, memory_disconnects = 0, memory_wait_states = 0;  // host memory's faults
  uint64_t gnt_removals = 0;
  uint64_t fill_wait_clocks = 0;   // the card's REQ# asserted while it was not on the bus
  uint64_t vu_idle_clocks[2] = {0, 0};  // a VU without a ray (waiting for the host)
  uint64_t vu_wait_clocks[2] = {0, 0};  // a VU waiting for an element (VuState::kWait)
  RtlTimeline timeline;     // the frame over time (empty unless timeline_bucket)
  double ns() const { return double(clocks) * kPciClockNs; }
  double hit_ratio() const { return hits + misses ? double(hits) / double(hits + misses) : 0.0; }
};

struct RtlProgress {
  uint64_t clocks = 0;  // since the frame started
  size_t rays_done = 0, rays_total = 0;
};

// One cache lookup as the controller decided it (record_lookups).
struct CacheLookup {
  BlockCoord block;
  bool hit = false;
  uint64_t clock = 0;  // the lookup's clock (RtlSystem::clock() numbering)
};

// Which Verilog card runs.
enum class RtlCard : uint8_t {
  // The board (rtl/board, docs/board.md): the PCI, cache and VU devices as
  // the area flow measures them, the 30 ns VU, the paper's cache controller.
  kBoard,
  // The k+1 card (rtl/top, rbcvr_top): the unpipelined VU, which does not
  // fit its XC4013 nor meet 30 ns; a study variant, with hit-under-miss.
  kK1,
};

// "board" or "k1"; parse_rtl_card throws naming the text otherwise.
const char* rtl_card_name(RtlCard c);
RtlCard parse_rtl_card(const std::string& name);

struct RtlSystemOptions {
  RtlCard card = RtlCard::kBoard;
  int vus = 2;               // 1: the card built with one VU (Vrbcvr_board1, Vrbcvr_top1)
  // The k+1 card only. false: the paper's cache controller, one request at a
  // time (Vrbcvr_top); true: it serves the other VU's hits while a fill is on
  // the bus (HitUnderMiss = 1, Vrbcvr_top_hum). With one VU both are the same.
  // The board's cache device has hit-under-miss built in (HitUnderMiss = 1).
  bool hit_under_miss = false;
  // The board only, two VUs: its cache device with the fill queue and
  // 16-bit tags (Vrbcvr_board_fq; docs/rtl_cache.md "Fill queue"): a second
  // miss is decided under a fill and its fill follows the first on the bus
  // at once. The tags are exact for one MDRP, so an MDRP write sweeps the
  // cache: valid flags do not survive an MDRP change as the paper's do.
  bool fill_queue = false;
  // Non-zero: the card's registers start from Verilator's randReset(2) with
  // this seed and the cache SRAM powers up random; with faults, also the
  // seed of the bus models' random faults. 0: registers start at 0.
  uint32_t seed = 0;
  // Random wait states and disconnects (with and without data) of host
  // memory, Retry of the card's fills, master wait states of the host CPU,
  // GNT# removal by the arbiter, short latency timers.
  bool faults = false;
  std::string trace_path;    // FST of the card's every signal ("" = none)
  uint64_t max_clocks = 0;   // per frame; 0: a generous limit from the ray count
  std::function<void(const RtlProgress&)> progress;
  uint64_t progress_every = 1u << 20;  // clocks between progress calls
  // The host's STATUS polling: after a read that found nothing to do it
  // stays off the bus poll_gap clocks, doubling with every such read up to
  // poll_gap_max (polls are bus cycles the fills cannot use; a VU holds one
  // ray running and one pending, so the host has a ray's time to react).
  int poll_gap = 4;
  int poll_gap_max = 256;
  // true: the host waits for INTA# (INTMASK: results, free shadow sets while
  // rays remain, errors) and reads STATUS once an interrupt; false: it polls
  // STATUS with the gaps above.
  bool interrupts = true;
  bool park_on_card = true;  // the arbiter parks the idle bus on the card
  // The host CPU's latency timer (0: 255, or 16 with faults). A short one
  // makes the host give the bus up to a waiting line fill sooner, at the
  // cost of the burst's rest in a new transaction.
  int host_latency_timer = 0;
  // Host memory's clocks from the address phase to the first TRDY# of a
  // read: 8 makes a line fill the paper's 450 ns (15 clocks).
  int memory_first_trdy = 8;
  bool record_lookups = false;
  // Non-zero: run_frame records the frame over time in buckets of this many
  // clocks (RtlSystemStats::timeline). 0: nothing recorded (one test a clock).
  uint64_t timeline_bucket = 0;
  // true: every clock evaluates the card's falling edge too, as with a
  // trace. The default skips that eval (it only settles the input logic
  // again, verilated_harness.hpp); tests/rtl/test_rtl_system.cpp shows both
  // give the same frames clock for clock.
  bool two_eval_clock = false;
  // Host memory answers reads of image bytes [abort_begin, abort_end) with
  // a target abort (to see that a failed line fill cannot hang the card).
  uint32_t abort_begin = 0, abort_end = 0;
};

class RtlSystem {
 public:
  explicit RtlSystem(const RtlSystemOptions& opt = {});
  ~RtlSystem();
  RtlSystem(RtlSystem&&) noexcept;
  RtlSystem& operator=(RtlSystem&&) noexcept;

  // Puts an encoded volume into host memory; the next frame invalidates the
  // cache (once per loaded volume).
  void load_volume(const RbcImage& img);
  // Renders the rays (issue order) of one frame of the loaded volume:
  // results[i] belongs to rays[i]. Throws rbcvr::Error on a protocol
  // violation, a failed transaction, a lost or repeated ray, an error flag or
  // the clock limit. stop_after > 0 ends the frame after that many clocks
  // (finished = false, results incomplete), for a reset in mid frame. After
  // a stopped or failed frame the next needs reset() first.
  RtlSystemStats run_frame(const uint8_t* weights, const FrameParams& frame, const std::vector<RayParams>& rays,
                           std::vector<RayResult>& results, uint64_t stop_after = 0);
  // RST# for the card and every bus model: enumeration, the frame registers
  // and the cache's valid flags are gone (the card sweeps them).
  void reset();

  int vus() const;
  uint64_t clock() const;  // PCI clocks since construction
  const std::vector<CacheLookup>& lookups() const;  // every lookup (record_lookups)
  void clear_lookups();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbcvr::sim
