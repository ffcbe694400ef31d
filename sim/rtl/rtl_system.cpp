// RtlSystem: the verilated card (Vrbcvr_top; Vrbcvr_top_hum, Vrbcvr_top1) with
// one VerilatedContext, the sim/pci bus models around it, the cache SRAM and
// the PROMs, and the host program that runs a frame over the bus.
#include "sim/rtl/rtl_system.hpp"

#include <algorithm>
#include <deque>
#include <optional>
#include <sstream>

#include "Vrbcvr_board.h"
#include "Vrbcvr_board1.h"
#include "Vrbcvr_board_fq.h"
#include "Vrbcvr_top.h"
#include "Vrbcvr_top1.h"
#include "Vrbcvr_top_hum.h"
// The models' roots: VerilatedHarness primes their clock edge detector, one
// eval a clock (verilated_harness.hpp).
#include "Vrbcvr_board1___024root.h"
#include "Vrbcvr_board___024root.h"
#include "Vrbcvr_board_fq___024root.h"
#include "Vrbcvr_top1___024root.h"
#include "Vrbcvr_top___024root.h"
#include "Vrbcvr_top_hum___024root.h"
#include "sim/rtl/prom_image.hpp"
#include "host_sw/common/error.hpp"
#include "sim/clock_loop.hpp"
#include "sim/pci/pci_arbiter.hpp"
#include "sim/pci/pci_bus.hpp"
#include "sim/pci/pci_card_driver.hpp"
#include "sim/pci/pci_card_map.hpp"
#include "sim/pci/pci_host_cpu.hpp"
#include "sim/pci/pci_host_memory.hpp"
#include "sim/pci/pci_monitor.hpp"
#include "sim/prom_model.hpp"
#include "sim/rtl/verilated_harness.hpp"

namespace rbcvr::sim {

BusCycles& BusCycles::operator-=(const BusCycles& o) {
  fills -= o.fills;
  ray_writes -= o.ray_writes;
  result_reads -= o.result_reads;
  polls -= o.polls;
  other -= o.other;
  idle -= o.idle;
  return *this;
}

namespace {

constexpr uint64_t kHalfPeriod = 15;        // trace time units (ns) per clock phase: 30 ns, 33 MHz
constexpr int kResetEdges = 2;
constexpr uint32_t kBar = 0xFEB00000u;      // where the host puts BAR0
constexpr uint32_t kImageBase = 0x10000000u;  // bus address of the memory image (16-byte aligned)
constexpr int kDevice = 0;                  // IDSEL = AD[16]
constexpr size_t kSramWords = size_t(1) << 16;
constexpr int kBlockBits = 7;
// STATUS[31:24] of rbcvr_top.
constexpr uint32_t kStFillError = 1u << 24, kStFillParity = 1u << 25, kStClearing = 1u << 26;
constexpr uint32_t kStVuError = 1u << 27;
constexpr int kStVusShift = 30;
constexpr uint32_t kStCardErrors = pci::card::kStTargetAbort | pci::card::kStMasterAbort |
                                   pci::card::kStMasterParity | pci::card::kStParity | pci::card::kStPortOverrun;

// ---- The verilated card -------------------------------------------------------

struct CardIn {
  pci::Signals bus;
  bool idsel = false, gnt_n = true;
  uint32_t sram_rdata = 0;
  uint8_t prom_data[kMaxUnits] = {0, 0};
};

struct CardOut {
  pci::Drive bus;
  bool req_n = true;
  uint16_t sram_addr = 0;
  uint32_t sram_wdata = 0;
  bool sram_we = false;
  uint32_t prom_addr[kMaxUnits] = {0, 0};
  bool lookup = false, hit = false;
  uint32_t blk = 0;
  uint8_t vu_err = 0, vu_idle = 3;
  bool inta = false;  // INTA# driven low
  bool bus_fault = false;  // the board: two drivers on LD or CD
  // The board: each VU's request channel at the cache device's pins.
  uint8_t vu_req = 0, vu_ready = 0, vu_rsp = 0;
};

class Card {
 public:
  virtual ~Card() = default;
  // The outputs after the last clock (read from the model once per clock:
  // the host's loops look at them more than once a clock).
  const CardOut& out() const { return out_; }
  virtual void tick(const CardIn& in) = 0;
  // RST# asserted across kResetEdges edges with the bus idle, then released.
  virtual void reset() = 0;

 protected:
  CardOut out_;
};

// The board's bench carries its PROM chips (loaded from the generator's
// image, named here before the first eval runs their $readmemh); the k+1
// card's PROMs are served from C++.
template <class V>
concept HasPromPorts = requires(V& t) { t.prom0_addr_o; };

template <class V>
class VerilatedCard final : public Card {
  // Every card here has only rising-clk_i and falling-rst_ni logic, which
  // the one-eval clock needs. Should a Verilator release rename its trigger
  // state, update VerilatedHarness::clock() (or drop this: the two-eval
  // clock is as right, only slower).
  static_assert(VerilatedHarness<V>::kOneEvalClock, "the harness cannot prime this model's clock edge");

 public:
  VerilatedCard(uint32_t seed, const std::string& trace, bool one_eval) : h_("rbcvr_top", seed, trace, kHalfPeriod) {
    h_.one_eval(one_eval);
    if constexpr (!HasPromPorts<V>) h_.plusargs({"+rbcvr_prom_image=" + prom_image_path()});
    apply(CardIn{});
    h_.settle();
    out_ = read_out();
  }

  void tick(const CardIn& in) override {
    apply(in);
    h_.clock();
    out_ = read_out();
  }

  void reset() override {
    apply(CardIn{});
    h_.reset(kResetEdges);
    out_ = read_out();
  }

 private:
  CardOut read_out() const {
    const V& t = h_.top();
    CardOut o;
    o.bus = pci_outputs(t);
    o.req_n = t.req_n_o;
    o.sram_addr = uint16_t(t.sram_addr_o);
    o.sram_wdata = t.sram_wdata_o;
    o.sram_we = t.sram_we_o;
    if constexpr (HasPromPorts<V>) {
      o.prom_addr[0] = t.prom0_addr_o;
      o.prom_addr[1] = t.prom1_addr_o;
    }
    o.lookup = t.dbg_lookup_o;
    o.hit = t.dbg_hit_o;
    o.blk = t.dbg_blk_o;
    o.vu_err = uint8_t(t.dbg_vu_err_o);
    o.vu_idle = uint8_t(t.dbg_vu_idle_o);
    o.inta = t.inta_oe_o;
    if constexpr (requires { t.dbg_bus_fault_o; }) o.bus_fault = t.dbg_bus_fault_o;
    if constexpr (requires { t.dbg_vu_req_o; }) {
      o.vu_req = uint8_t(t.dbg_vu_req_o);
      o.vu_ready = uint8_t(t.dbg_vu_ready_o);
      o.vu_rsp = uint8_t(t.dbg_vu_rsp_o);
    }
    return o;
  }

  void apply(const CardIn& in) {
    V& t = h_.top();
    drive_pci_inputs(t, in.bus);
    t.idsel_i = in.idsel;
    t.gnt_n_i = in.gnt_n;
    t.sram_rdata_i = in.sram_rdata;
    if constexpr (HasPromPorts<V>) {
      t.prom0_data_i = in.prom_data[0];
      t.prom1_data_i = in.prom_data[1];
    }
  }

  VerilatedHarness<V> h_;
};

// What a host transaction is for (bus-cycle accounting).
enum class Purpose : uint8_t { kOther, kRay, kResult, kPoll };

// Thrown inside a frame when stop_after clocks have passed.
struct StopFrame {};

uint32_t lcg(uint32_t& x) {
  x = x * 1664525u + 1013904223u;
  return x;
}

}  // namespace

// ---- The system ---------------------------------------------------------------

struct RtlSystem::Impl {
  RtlSystemOptions opt;
  std::unique_ptr<Card> card;
  std::vector<uint32_t> sram;
  std::vector<uint8_t> image;  // host memory contents (the slots, little-endian)
  int rmax = 0;                // SRAM entries the ray bursts carry (the volume's largest skip code)
  bool have_volume = false;

  // The bus models, rebuilt on reset.
  struct Bench {
    pci::Bus bus;
    int cpu_id, mem_id, card_id;
    pci::HostCpu cpu;
    pci::HostMemory mem;
    pci::Arbiter arb;
    pci::Monitor mon;
    std::unique_ptr<pci::CardDriver> driver;
    Bench(const pci::HostCpu::Config& c, const std::vector<uint8_t>& img, const pci::HostMemory::Config& m,
          const pci::Arbiter::Config& a)
        : cpu_id(bus.add_agent("host cpu")),
          mem_id(bus.add_agent("host memory")),
          card_id(bus.add_agent("card")),
          cpu(c),
          mem(img, m),
          arb(2, a),
          mon(monitor_config(card_id)) {}
    pci::Monitor::Config monitor_config(int card) const {
      pci::Monitor::Config mc;
      mc.card = card;
      mc.image = &mem.image();
      mc.image_base = mem.config().base;
      return mc;
    }
  };
  std::unique_ptr<Bench> b;
  bool enumerated = false, need_invalidate = true;
  bool dirty = false;          // a frame stopped or failed in the middle: reset() first
  uint64_t now = 0;            // clocks since construction
  size_t violations_seen = 0;
  Prom prom[kMaxUnits];
  // Per-clock vectors, kept to avoid allocating every clock.
  pci::Drive drives[3];
  std::vector<bool> gnt = std::vector<bool>(3, true), req = std::vector<bool>(2, true);
  // Accounting.
  BusCycles bus;
  uint64_t lookups_total = 0, hits_total = 0, fill_waits = 0;
  uint64_t vu_idle_clocks[kMaxUnits] = {0, 0};
  uint64_t vu_wait_clocks[kMaxUnits] = {0, 0};
  // Each VU's element request: taken by the cache device and not answered
  // yet, and the clocks it has been out (VuState::kWait beyond a hit's).
  bool vu_taken[kMaxUnits] = {false, false};
  int vu_out_clocks[kMaxUnits] = {0, 0};
  // The timeline of the frame in progress (timeline_bucket), from clock tl_start.
  RtlTimeline tl;
  bool tl_on = false;
  uint64_t tl_start = 0;
  std::vector<Purpose> purpose;  // per host transaction id
  size_t cpu_head = 0;           // the first host transaction not done
  std::vector<CacheLookup> lookups;
  bool vu_error = false;
  // The frame in progress.
  uint64_t frame_start = 0, frame_limit = 0, stop_at = 0;
  size_t rays_done = 0, rays_total = 0;
  uint64_t next_progress = 0;

  explicit Impl(const RtlSystemOptions& o) : opt(o), sram(kSramWords, 0) {
    if (opt.vus != 1 && opt.vus != 2) throw Error("rtl system: vus " + std::to_string(opt.vus) + " must be 1 or 2");
    if (opt.poll_gap < 0 || opt.poll_gap_max < opt.poll_gap)
      throw Error("rtl system: poll gaps must be 0 <= poll_gap <= poll_gap_max");
    if (opt.card == RtlCard::kBoard) {
      if (opt.hit_under_miss && opt.vus == 2)
        throw Error("rtl system: --hit-under-miss selects the k1 card's variant; the board's cache device has hit-under-miss "
              "built in (HitUnderMiss = 1, docs/rtl_cache.md)");
      if (opt.fill_queue && opt.vus != 2)
        throw Error("rtl system: the board with the fill queue is built with two VUs (a lone VU never has a second miss)");
      if (opt.fill_queue) card = std::make_unique<VerilatedCard<Vrbcvr_board_fq>>(opt.seed, opt.trace_path, !opt.two_eval_clock);
      else if (opt.vus == 1) card = std::make_unique<VerilatedCard<Vrbcvr_board1>>(opt.seed, opt.trace_path, !opt.two_eval_clock);
      else card = std::make_unique<VerilatedCard<Vrbcvr_board>>(opt.seed, opt.trace_path, !opt.two_eval_clock);
    } else if (opt.fill_queue) {
      throw Error("rtl system: the fill queue is a configuration of the board's cache device, not of the k1 card");
    } else if (opt.vus == 1) {
      card = std::make_unique<VerilatedCard<Vrbcvr_top1>>(opt.seed, opt.trace_path, !opt.two_eval_clock);
    } else if (opt.hit_under_miss) {
      card = std::make_unique<VerilatedCard<Vrbcvr_top_hum>>(opt.seed, opt.trace_path, !opt.two_eval_clock);
    } else {
      card = std::make_unique<VerilatedCard<Vrbcvr_top>>(opt.seed, opt.trace_path, !opt.two_eval_clock);
    }
    if (opt.seed) {
      // The cache SRAM powers up random: no hit may ever read a word no fill wrote.
      uint32_t x = opt.seed;
      for (uint32_t& w : sram) w = lcg(x);
    }
    card->reset();
    make_bench();
  }

  uint32_t fault_seed() const { return opt.seed ? opt.seed : 1u; }

  void make_bench() {
    pci::HostCpu::Config c;
    pci::HostMemory::Config m;
    pci::Arbiter::Config a;
    m.base = kImageBase;
    m.first_trdy = opt.memory_first_trdy;
    if (opt.abort_end > opt.abort_begin) {
      m.abort_lo = kImageBase + opt.abort_begin;
      m.abort_hi = kImageBase + opt.abort_end;
    }
    a.park = opt.park_on_card;
    a.park_agent = 1;  // master 1: the card
    const uint32_t s = fault_seed();
    c.seed = s;
    m.seed = s * 3 + 1;
    a.seed = s * 7 + 2;
    if (opt.faults) {
      c.irdy_wait_percent = 10;
      c.max_irdy_wait = 3;
      c.latency_timer = 16;
      m.wait_percent = 20;
      m.max_wait = 3;
      m.disconnect_data_percent = 10;
      m.disconnect_nodata_percent = 5;
      m.retry_percent = 10;
      a.remove_percent = 3;
    }
    if (opt.host_latency_timer > 0) c.latency_timer = uint8_t(std::min(opt.host_latency_timer, 255));
    b = std::make_unique<Bench>(c, image, m, a);
    b->driver = std::make_unique<pci::CardDriver>(b->cpu, [this](size_t id) { wait_txn(id); }, kDevice);
    b->driver->set_bar(kBar);
    purpose.clear();
    cpu_head = 0;
    violations_seen = 0;
    enumerated = false;
  }

  // ---- One PCI clock ----------------------------------------------------------
  void step() {
    Bench& x = *b;
    const CardOut co = card->out();  // a copy: used after the card ticks
    drives[0] = x.cpu.out();
    drives[1] = x.mem.out();
    drives[2] = co.bus;
    const pci::Signals s = x.bus.resolve(drives, 3);
    const bool gnt_cpu = x.arb.gnt_n(0), gnt_card = x.arb.gnt_n(1);
    gnt[0] = gnt_cpu;
    gnt[2] = gnt_card;
    x.mon.clock(s, gnt);
    if (x.mon.violations().size() > violations_seen) {
      const pci::Monitor::Violation& v = x.mon.violations()[violations_seen];
      throw Error("rtl system: PCI protocol violation at clock " + std::to_string(v.clock) + ": " +
                  pci::Monitor::rule_name(v.rule) + ": " + v.what);
    }
    const BusKind kind = account(s, x);
    // A line fill waiting for the bus (REQ# asserted, someone else on it or
    // no grant yet); a VU without a ray while the frame is not done, or
    // waiting for an element.
    if (!co.req_n && s.driver[pci::kFrame] != x.card_id && s.driver[pci::kIrdy] != x.card_id) ++fill_waits;
    VuState vs[kMaxUnits] = {VuState::kBusy, VuState::kBusy};
    for (int u = 0; u < opt.vus; ++u) {
      const bool asks = co.vu_req >> u & 1u;
      const bool out = asks || vu_taken[u];
      vu_out_clocks[u] = out ? vu_out_clocks[u] + 1 : 0;
      if (co.vu_rsp >> u & 1u) vu_taken[u] = false;
      else if (asks && (co.vu_ready >> u & 1u)) vu_taken[u] = true;
      if (rays_done < rays_total && (co.vu_idle >> u & 1u)) {
        vs[u] = VuState::kIdle;
        ++vu_idle_clocks[u];
      } else if (vu_out_clocks[u] > kVuHitRoundTrip) {
        vs[u] = VuState::kWait;
        ++vu_wait_clocks[u];
      }
      if (co.vu_rsp >> u & 1u) vu_out_clocks[u] = 0;
    }
    if (tl_on) record_timeline(kind, vs);

    CardIn in;
    in.bus = s;
    in.idsel = s.driven(pci::kAd) && (s.ad >> (16 + kDevice) & 1u);
    in.gnt_n = gnt_card;
    in.sram_rdata = sram[co.sram_addr];
    for (int u = 0; u < kMaxUnits; ++u) in.prom_data[u] = prom[u].data();

    x.cpu.tick(s, gnt_cpu);
    x.mem.tick(s);
    req[0] = x.cpu.req_n();
    req[1] = co.req_n;
    x.arb.tick(req, s);
    card->tick(in);
    if (co.sram_we) sram[co.sram_addr] = co.sram_wdata;
    for (int u = 0; u < kMaxUnits; ++u) prom[u].tick(co.prom_addr[u]);
    if (co.lookup) {
      ++lookups_total;
      if (co.hit) ++hits_total;
      if (opt.record_lookups) {
        const uint32_t m = (1u << kBlockBits) - 1;
        // dbg_lookup_o is registered: the lookup was in the previous clock.
        lookups.push_back(
            {BlockCoord{co.blk & m, co.blk >> kBlockBits & m, co.blk >> (2 * kBlockBits) & m}, co.hit, now - 1});
      }
    }
    if (co.vu_err) vu_error = true;
    if (co.bus_fault)
      throw Error("rtl system: two drivers on the board's LD or CD trace at clock " + std::to_string(now));
    ++now;
    if (stop_at && now >= stop_at) throw StopFrame{};
    if (frame_limit && now >= frame_limit)
      throw Error("rtl system: the frame did not finish in " + std::to_string(frame_limit - frame_start) +
                  " clocks (" + std::to_string(rays_done) + " of " + std::to_string(rays_total) + " rays back)");
    if (opt.progress && now >= next_progress) {
      next_progress = now + std::max<uint64_t>(opt.progress_every, 1);
      opt.progress(RtlProgress{now - frame_start, rays_done, rays_total});
    }
  }

  // Which kind of transfer this clock carries, by the master driving IRDY#
  // (else FRAME#).
  BusKind account(const pci::Signals& s, const Bench& x) {
    int owner = s.driver[pci::kIrdy];
    if (owner == pci::kNobody) owner = s.driver[pci::kFrame];
    if (owner == pci::kNobody) {
      ++bus.idle;
      return BusKind::kIdle;
    }
    if (owner == x.card_id) {
      ++bus.fills;
      return BusKind::kFill;
    }
    if (owner == x.cpu_id) {
      while (cpu_head < purpose.size() && x.cpu.txn(cpu_head).done()) ++cpu_head;
      switch (cpu_head < purpose.size() ? purpose[cpu_head] : Purpose::kOther) {
        case Purpose::kRay: ++bus.ray_writes; return BusKind::kRay;
        case Purpose::kResult: ++bus.result_reads; return BusKind::kResult;
        case Purpose::kPoll: ++bus.polls; return BusKind::kStatus;
        case Purpose::kOther: break;
      }
    }
    ++bus.other;
    return BusKind::kOther;
  }

  // This clock into the timeline's bucket (the clock numbered from tl_start).
  void record_timeline(BusKind kind, const VuState* vs) {
    const size_t i = size_t((now - tl_start) / tl.bucket_clocks);
    if (i == tl.buckets()) {
      for (auto& v : tl.bus) v.push_back(0);
      for (int u = 0; u < tl.vus; ++u)
        for (auto& v : tl.vu[u]) v.push_back(0);
    }
    ++tl.bus[int(kind)][i];
    for (int u = 0; u < tl.vus; ++u) ++tl.vu[u][int(vs[u])][i];
    ++tl.clocks;
  }

  // ---- Host transactions --------------------------------------------------------
  void note(size_t id, Purpose p) {
    if (purpose.size() <= id) purpose.resize(id + 1, Purpose::kOther);
    purpose[id] = p;
  }

  void wait_txn(size_t id) {
    if (purpose.size() <= id) purpose.resize(id + 1, Purpose::kOther);
    while (!b->cpu.txn(id).done()) step();
    const pci::HostCpu::Txn& t = b->cpu.txn(id);
    if (t.status != pci::HostCpu::Status::kOk) {
      static const char* const kNames[] = {"pending", "ok", "master abort", "target abort", "gave up"};
      std::ostringstream m;
      m << "rtl system: host transaction " << id << " to 0x" << std::hex << t.addr << std::dec << " ended in "
        << kNames[int(t.status)] << " at clock " << now;
      throw Error(m.str());
    }
  }

  uint32_t read_status() {
    pci::HostCpu::Txn t;
    t.kind = pci::HostCpu::Kind::kMemRead;
    t.addr = kBar + pci::card::offset(pci::card::kControl, pci::card::kWordStatus);
    t.count = 1;
    const size_t id = b->cpu.submit(std::move(t));
    note(id, Purpose::kPoll);
    wait_txn(id);
    return b->cpu.txn(id).data[0];
  }

  void idle(int clocks) {
    for (int i = 0; i < clocks; ++i) step();
  }

  // The host off the bus until the card asserts INTA# (step() ends a frame
  // that never interrupts at its clock limit).
  void wait_interrupt() {
    while (!card->out().inta) step();
  }

  void check_status(uint32_t st) const {
    if (st & (kStCardErrors | kStFillError | kStFillParity | kStVuError)) {
      std::ostringstream m;
      m << "rtl system: the card reports an error, STATUS 0x" << std::hex << st;
      if (st & kStFillError) m << " (a line fill failed)";
      if (st & kStFillParity) m << " (parity error in fill data)";
      if (st & kStVuError) m << " (a VU's error flag)";
      throw Error(m.str());
    }
  }

  void enumerate() {
    const pci::CardDriver::Enumeration e = b->driver->enumerate(kBar, opt.faults ? 8 : 64);
    if (!e.found || e.vendor != pci::card::kVendorId || e.device != pci::card::kDeviceId || e.bar != kBar)
      throw Error("rtl system: the card did not enumerate");
    if (opt.interrupts && e.interrupt_pin != pci::card::kInterruptPinInta)
      throw Error("rtl system: the card has no INTA# (interrupt pin " + std::to_string(e.interrupt_pin) + ")");
    if (b->driver->read32(pci::card::offset(pci::card::kControl, pci::card::kWordId)) != pci::card::kIdWord)
      throw Error("rtl system: the card's ID word is wrong");
    const uint32_t st = read_status();
    const int vus = int(st >> kStVusShift);
    if (vus != opt.vus)
      throw Error("rtl system: the card says it has " + std::to_string(vus) + " VUs, expected " +
                  std::to_string(opt.vus));
    enumerated = true;
  }

  void invalidate() {
    b->driver->write32(pci::card::offset(pci::card::kControl, pci::card::kWordControl), pci::card::kCtlInvalidate);
    // The valid sweep takes 384 clocks; the host waits it out before the frame.
    while (read_status() & kStClearing) idle(opt.poll_gap_max);
    need_invalidate = false;
  }

  // ---- A frame ------------------------------------------------------------------
  RtlSystemStats run_frame(const uint8_t* weights, const FrameParams& frame, const std::vector<RayParams>& rays,
                           std::vector<RayResult>& results, uint64_t stop_after) {
    if (!have_volume) throw Error("rtl system: no volume loaded");
    if (dirty) throw Error("rtl system: the last frame stopped in the middle; reset() the card first");
    if (!weights) throw Error("rtl system: no weight table");
    // The board's PROMs hold the generator's image: a frame for another
    // table cannot run on it.
    if (opt.card == RtlCard::kBoard) check_prom_image(weights);
    for (int u = 0; u < kMaxUnits; ++u) prom[u] = Prom(weights);
    results.assign(rays.size(), RayResult{});
    rays_done = 0;
    rays_total = rays.size();
    frame_start = now;
    frame_limit = now + (opt.max_clocks ? opt.max_clocks : clock_limit(rays.size(), 40) + 100000);
    stop_at = stop_after ? now + stop_after : 0;
    next_progress = now + opt.progress_every;
    RtlSystemStats st;
    dirty = true;
    try {
      if (!enumerated) enumerate();
      if (need_invalidate) invalidate();
      const BusCycles bus0 = bus;
      const uint64_t lookups0 = lookups_total, hits0 = hits_total, waits0 = fill_waits;
      const uint64_t idle0[kMaxUnits] = {vu_idle_clocks[0], vu_idle_clocks[1]};
      const uint64_t wait0[kMaxUnits] = {vu_wait_clocks[0], vu_wait_clocks[1]};
      const uint64_t t0 = now;
      if (opt.timeline_bucket) {
        tl = RtlTimeline{};
        tl.bucket_clocks = opt.timeline_bucket;
        tl.vus = opt.vus;
        tl.vu_wait_known = opt.card == RtlCard::kBoard;
        tl_start = now;
        tl_on = true;
      }
      const pci::HostMemory::Stats mem0 = b->mem.stats();
      const uint64_t removals0 = b->arb.removals();
      const size_t txn0 = purpose.size();
      run_rays(frame, rays, results);
      st.finished = true;
      dirty = false;
      st.clocks = now - t0;
      st.bus = bus;
      st.bus -= bus0;
      st.fetches = lookups_total - lookups0;
      st.hits = hits_total - hits0;
      st.misses = st.fetches - st.hits;
      st.fill_wait_clocks = fill_waits - waits0;
      for (int u = 0; u < kMaxUnits; ++u) {
        st.vu_idle_clocks[u] = vu_idle_clocks[u] - idle0[u];
        st.vu_wait_clocks[u] = vu_wait_clocks[u] - wait0[u];
      }
      if (tl_on) st.timeline = std::move(tl);
      const pci::HostMemory::Stats& mem = b->mem.stats();
      st.memory_retries = mem.retries - mem0.retries;
      st.memory_disconnects = mem.disconnects_with_data + mem.disconnects_without_data -
                              mem0.disconnects_with_data - mem0.disconnects_without_data;
      st.memory_wait_states = mem.wait_states - mem0.wait_states;
      st.gnt_removals = b->arb.removals() - removals0;
      st.host_transactions = purpose.size() - txn0;
      for (size_t id = txn0; id < purpose.size(); ++id) {
        st.host_retries += uint64_t(b->cpu.txn(id).retries);
        st.host_disconnects += uint64_t(b->cpu.txn(id).disconnects);
      }
    } catch (const StopFrame&) {
      st.finished = false;
      st.clocks = now - frame_start;
    }
    tl_on = false;
    tl = RtlTimeline{};
    stop_at = 0;
    frame_limit = 0;
    st.rays = rays_done;
    for (const RayResult& r : results) st.raypoints += r.count.visited;
    return st;
  }

  void run_rays(const FrameParams& frame, const std::vector<RayParams>& rays, std::vector<RayResult>& results) {
    namespace card = pci::card;
    pci::CardDriver& drv = *b->driver;
    FrameParams f = frame;
    f.base = kImageBase;  // where this host put the image (results do not depend on it)
    const size_t frame_txn = drv.send_frame(f);
    note(frame_txn, Purpose::kOther);
    wait_txn(frame_txn);

    const size_t n = rays.size();
    std::deque<uint32_t> inflight[kMaxUnits];  // rays sent to each VU, oldest first
    std::vector<bool> returned(n, false);
    size_t next = 0;
    struct Read {
      int vu;
      size_t txn;
    };
    std::vector<Read> reads;
    int gap = opt.poll_gap;
    // With interrupts: every result and error interrupts; a free shadow set
    // only while there are rays left to send (else it would interrupt for
    // ever at the frame's end).
    uint32_t mask = 0;
    auto set_mask = [&](uint32_t m) {
      if (!opt.interrupts || m == mask) return;
      mask = m;
      const size_t id = drv.set_interrupt_mask(m);
      note(id, Purpose::kOther);
    };
    uint32_t all_results = 0, all_shadows = 0;
    for (int u = 0; u < opt.vus; ++u) {
      all_results |= card::int_result(u);
      all_shadows |= card::int_shadow_free(u);
    }
    set_mask(all_results | card::kIntError | (next < n ? all_shadows : 0u));
    while (rays_done < n) {
      if (opt.interrupts) wait_interrupt();
      const uint32_t st = read_status();
      check_status(st);
      reads.clear();
      std::optional<size_t> last;
      for (int u = 0; u < opt.vus; ++u) {
        if (!(st & card::st_result_valid(u))) continue;
        const size_t id = drv.read_result(u, 0);
        note(id, Purpose::kResult);
        reads.push_back({u, id});
        last = id;
      }
      for (int u = 0; u < opt.vus && next < n; ++u) {
        if (!(st & card::st_shadow_free(u))) continue;
        const size_t id = drv.send_ray(u, rays[next], uint32_t(next), rmax);
        note(id, Purpose::kRay);
        inflight[u].push_back(uint32_t(next));
        ++next;
        last = id;
      }
      if (next == n) set_mask(all_results | card::kIntError);
      if (!last) {
        if (opt.interrupts) continue;  // a stale interrupt: INTA# follows STATUS a clock later
        idle(gap);
        gap = std::min(opt.poll_gap_max, std::max(1, 2 * gap));
        continue;
      }
      gap = opt.poll_gap;
      wait_txn(*last);  // the host CPU runs them in order
      for (const Read& r : reads) {
        wait_txn(r.txn);
        RayResult res = drv.result(r.txn);
        const uint32_t tag = res.id;
        if (inflight[r.vu].empty() || inflight[r.vu].front() != tag || tag >= n || returned[tag]) {
          std::ostringstream m;
          m << "rtl system: VU " << r.vu << " returned tag " << tag << " at clock " << now << ", expected "
            << (inflight[r.vu].empty() ? std::string("none") : std::to_string(inflight[r.vu].front()))
            << " (a ray lost or repeated)";
          throw Error(m.str());
        }
        inflight[r.vu].pop_front();
        returned[tag] = true;
        res.id = rays[tag].id;
        results[tag] = res;
        ++rays_done;
      }
    }
    if (vu_error) throw Error("rtl system: a VU raised its sticky error flag");
  }

  void load_volume(const RbcImage& img) {
    image.resize(img.slots.size() * 4);
    int max_skip = 0;
    for (size_t i = 0; i < img.slots.size(); ++i) {
      const uint32_t e = img.slots[i];
      image[4 * i] = uint8_t(e);
      image[4 * i + 1] = uint8_t(e >> 8);
      image[4 * i + 2] = uint8_t(e >> 16);
      image[4 * i + 3] = uint8_t(e >> 24);
      if (element::empty(e))
        for (int o = 0; o < kOctants; ++o) max_skip = std::max(max_skip, int(element::skip(e, o)));
    }
    // A ray burst carries the SRAM entries 0..rmax: every skip code the VU can meet.
    rmax = std::min(kMaxRmax, std::max(int(img.rmax), max_skip));
    have_volume = true;
    need_invalidate = true;
    // Host memory is part of the bench: rebuild it around the new image. The
    // card keeps its configuration, so the bench is rebuilt without a reset
    // only between frames (the bus is idle then).
    const bool was_enumerated = enumerated;
    make_bench();
    enumerated = was_enumerated;
  }

  void reset() {
    card->reset();
    for (int u = 0; u < kMaxUnits; ++u) {
      vu_taken[u] = false;
      vu_out_clocks[u] = 0;
    }
    tl_on = false;
    make_bench();
    need_invalidate = true;
    vu_error = false;
    dirty = false;
  }
};

RtlSystem::RtlSystem(const RtlSystemOptions& opt) : impl_(std::make_unique<Impl>(opt)) {}
RtlSystem::~RtlSystem() = default;
RtlSystem::RtlSystem(RtlSystem&&) noexcept = default;
RtlSystem& RtlSystem::operator=(RtlSystem&&) noexcept = default;

void RtlSystem::load_volume(const RbcImage& img) { impl_->load_volume(img); }

RtlSystemStats RtlSystem::run_frame(const uint8_t* weights, const FrameParams& frame, const std::vector<RayParams>& rays,
                                    std::vector<RayResult>& results, uint64_t stop_after) {
  return impl_->run_frame(weights, frame, rays, results, stop_after);
}

void RtlSystem::reset() { impl_->reset(); }
int RtlSystem::vus() const { return impl_->opt.vus; }
uint64_t RtlSystem::clock() const { return impl_->now; }
const std::vector<CacheLookup>& RtlSystem::lookups() const { return impl_->lookups; }
void RtlSystem::clear_lookups() { impl_->lookups.clear(); }

namespace {

void json_array(std::string& o, const std::vector<uint32_t>& v) {
  o += '[';
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) o += ',';
    o += std::to_string(v[i]);
  }
  o += ']';
}

}  // namespace

std::string timeline_json(const RtlTimeline& t) {
  static const char* const kBusNames[kBusKinds] = {"fill", "ray", "result", "status", "other", "idle"};
  static const char* const kVuNames[kVuStates] = {"busy", "wait", "idle"};
  std::string o = "{\n  \"format\": \"rbcvr-timeline-1\",\n";
  o += "  \"clock_ns\": " + std::to_string(int(kPciClockNs)) + ",\n";
  o += "  \"bucket_clocks\": " + std::to_string(t.bucket_clocks) + ",\n";
  o += "  \"clocks\": " + std::to_string(t.clocks) + ",\n";
  o += "  \"vus\": " + std::to_string(t.vus) + ",\n";
  o += "  \"bus\": {";
  for (int k = 0; k < kBusKinds; ++k) {
    o += std::string(k ? ",\n" : "\n") + "    \"" + kBusNames[k] + "\": ";
    json_array(o, t.bus[k]);
  }
  o += "\n  },\n  \"vu\": [";
  for (int u = 0; u < t.vus; ++u) {
    o += u ? ",\n    {" : "\n    {";
    for (int k = 0; k < kVuStates; ++k) {
      o += std::string(k ? ", " : "") + "\"" + kVuNames[k] + "\": ";
      json_array(o, t.vu[u][k]);
    }
    o += '}';
  }
  o += "\n  ]\n}\n";
  return o;
}

const char* rtl_card_name(RtlCard c) { return c == RtlCard::kBoard ? "board" : "k1"; }

RtlCard parse_rtl_card(const std::string& name) {
  if (name == "board") return RtlCard::kBoard;
  if (name == "k1") return RtlCard::kK1;
  throw Error("card '" + name + "' is not one of board, k1");
}

}  // namespace rbcvr::sim
