// The testbench of the PCI unit suites: the verilated rbcvr_pci_unit, the
// host CPU, the host memory, the arbiter and the monitor on one pci::Bus,
// with the two VUs and the cache controller replaced by small C++ stand-ins.
// One step() is one PCI clock: every agent's registered outputs are resolved
// into the bus of this clock, the monitor checks it, then every agent takes
// the rising edge that ends it.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "sim/pci/pci_arbiter.hpp"
#include "sim/pci/pci_bus.hpp"
#include "sim/pci/pci_card_driver.hpp"
#include "sim/pci/pci_card_map.hpp"
#include "sim/pci/pci_host_cpu.hpp"
#include "sim/pci/pci_host_memory.hpp"
#include "sim/pci/pci_monitor.hpp"
#include "sim/rtl/rtl_pci_unit.hpp"

namespace rbcvr::test::pci_tb {

using namespace rbcvr::pci;

inline constexpr int kRegStart = 15;
inline constexpr int kFirstPerRayReg = 8;

// The VUs' side of the unit's register and result ports. A START write makes
// a VU's shadow registers busy for `busy_clocks` clocks (at least one, like
// hls::Vu taking the ray on the next edge); per-ray writes that arrive while
// they are busy are counted as lost (the VU would drop them). Results queued
// in `results` are offered one at a time and leave on a pop.
class VuStandIn {
 public:
  struct Write {
    uint64_t clock = 0;
    int vu = 0;
    uint8_t addr = 0;
    uint32_t data = 0;
  };
  int busy_clocks = 1;
  uint8_t idle = 3;
  std::vector<Write> writes;
  std::deque<std::array<uint32_t, 8>> results[2];
  uint64_t pops[2] = {0, 0};
  uint64_t lost_writes = 0, bad_pops = 0, starts[2] = {0, 0};

  uint8_t shadow_free() const { return uint8_t((busy_left_[0] == 0 ? 1 : 0) | (busy_left_[1] == 0 ? 2 : 0)); }
  uint8_t res_valid() const { return uint8_t((valid_[0] ? 1 : 0) | (valid_[1] ? 2 : 0)); }
  uint64_t res_word(uint8_t sel) const {
    uint64_t w = 0;
    for (int u = 0; u < 2; ++u)
      if (valid_[u]) w |= uint64_t(results[u].front()[sel & 7u]) << (32 * u);
    return w;
  }
  std::vector<Write> writes_to(int vu) const {
    std::vector<Write> out;
    for (const Write& w : writes)
      if (w.vu == vu) out.push_back(w);
    return out;
  }

  void tick(const sim::PciUnitOut& o, uint64_t clock) {
    bool start[2] = {false, false};
    for (int u = 0; u < 2; ++u) {
      if (!(o.vu_wr_valid >> u & 1u)) continue;
      writes.push_back({clock, u, o.vu_wr_addr, o.vu_wr_data});
      if (o.vu_wr_addr >= kFirstPerRayReg && busy_left_[u] > 0) ++lost_writes;
      if (o.vu_wr_addr == kRegStart && busy_left_[u] == 0) start[u] = true;
    }
    for (int u = 0; u < 2; ++u) {
      if (o.vu_res_pop >> u & 1u) {
        if (!valid_[u]) ++bad_pops;
        else {
          results[u].pop_front();
          ++pops[u];
        }
      }
      if (busy_left_[u] > 0) --busy_left_[u];
      if (start[u]) {
        busy_left_[u] = busy_clocks < 1 ? 1 : busy_clocks;
        ++starts[u];
      }
      valid_[u] = !results[u].empty();
    }
  }

 private:
  int busy_left_[2] = {0, 0};
  bool valid_[2] = {false, false};
};

// The cache controller's side of the fill port: requests the queued block
// addresses one after the other (fill_req_i held until fill_done_o or
// fill_err_o, the next one `gap` clocks later) and keeps what came back.
class FillClient {
 public:
  struct Fill {
    uint32_t addr = 0;
    uint64_t req_clock = 0, end_clock = 0;
    bool done = false, err = false, perr = false;
    uint32_t words[4] = {0, 0, 0, 0};
    int got = 0;
    int order_errors = 0;  // a word out of address order, repeated, or after done
  };
  std::vector<Fill> fills;
  int gap = 0;

  void add(uint32_t addr) {
    Fill f;
    f.addr = addr;
    fills.push_back(f);
  }
  bool req() const { return active_; }
  uint32_t addr() const { return active_ ? fills[cur_].addr : 0; }
  bool finished() const { return !active_ && next_ == fills.size(); }

  void tick(const sim::PciUnitOut& o, uint64_t clock) {
    if (o.fill_perr) {
      if (active_) fills[cur_].perr = true;
      else if (cur_ < fills.size()) fills[cur_].perr = true;  // a clock after fill_done_o
    }
    if (active_) {
      Fill& f = fills[cur_];
      if (o.fill_valid) {
        if (o.fill_idx != f.got || f.got >= 4) ++f.order_errors;
        if (o.fill_idx < 4) f.words[o.fill_idx] = o.fill_data;
        ++f.got;
      }
      if (o.fill_done || o.fill_err) {
        f.done = o.fill_done;
        f.err = o.fill_err;
        f.end_clock = clock;
        active_ = false;
        wait_ = gap;
      }
    } else if (o.fill_valid || o.fill_done || o.fill_err) {
      if (cur_ < fills.size()) ++fills[cur_].order_errors;
    }
    if (!active_ && next_ < fills.size()) {
      if (wait_ > 0) {
        --wait_;
      } else {
        cur_ = next_++;
        active_ = true;
        fills[cur_].req_clock = clock + 1;
      }
    }
  }

 private:
  size_t next_ = 0, cur_ = 0;
  bool active_ = false;
  int wait_ = 0;
};

struct BenchOptions {
  std::vector<uint8_t> image;      // host memory contents
  HostMemory::Config mem;
  Arbiter::Config arb;
  HostCpu::Config cpu;
  uint32_t seed = 1;               // randReset seed of the unit
  std::string trace;               // FST path ("" = none)
  int device = 0;                  // IDSEL = AD[16 + device]
  Monitor::Config monitor;         // card, image filled in by the bench
  bool record = false;             // keep every clock's bus in `trace_log`
};

struct Clock {
  Signals bus;
  std::vector<bool> gnt_n;
};

class PciBench {
  BenchOptions opt_;  // first: the members below are built from it

 public:
  static constexpr uint32_t kBar = 0xFEB00000u;

  explicit PciBench(const BenchOptions& o)
      : opt_(o),
        cpu_id(bus.add_agent("host cpu")),
        mem_id(bus.add_agent("host memory")),
        card_id(bus.add_agent("card")),
        cpu(o.cpu),
        mem(o.image, o.mem),
        arb(2, o.arb),
        mon(monitor_config()),
        unit(sim::RtlPciUnit::Options{o.seed, o.trace, true}),
        driver(cpu, [this](size_t id) { wait(id); }, o.device) {}

  Bus bus;
  const int cpu_id, mem_id, card_id;
  HostCpu cpu;
  HostMemory mem;
  Arbiter arb;  // master 0: host CPU, master 1: card
  Monitor mon;
  sim::RtlPciUnit unit;
  VuStandIn vu;
  FillClient fill;
  CardDriver driver;
  uint64_t clock = 0;
  uint8_t top_status = 0;
  bool top_error = false;
  std::vector<Clock> trace_log;
  std::function<void(const Signals&, const sim::PciUnitOut&)> observe;

  void step() {
    const sim::PciUnitOut uo = unit.out();
    const Signals s = bus.resolve({cpu.out(), mem.out(), uo.bus});
    const bool gnt_cpu = arb.gnt_n(0), gnt_card = arb.gnt_n(1);
    const std::vector<bool> gnt = {gnt_cpu, true, gnt_card};
    mon.clock(s, gnt);
    if (opt_.record) trace_log.push_back({s, gnt});
    if (observe) observe(s, uo);
    sim::PciUnitIn in;
    in.bus = s;
    in.idsel = s.driven(kAd) && (s.ad >> (16 + opt_.device) & 1u);
    in.gnt_n = gnt_card;
    in.fill_req = fill.req();
    in.fill_addr = fill.addr();
    in.vu_shadow_free = vu.shadow_free();
    in.vu_idle = vu.idle;
    in.vu_res_valid = vu.res_valid();
    in.vu_res_word = vu.res_word(uo.vu_res_sel);
    in.top_status = top_status;
    in.top_error = top_error;
    cpu.tick(s, gnt_cpu);
    mem.tick(s);
    arb.tick({cpu.req_n(), uo.req_n}, s);
    fill.tick(uo, clock);
    vu.tick(uo, clock);
    unit.tick(in);
    ++clock;
  }

  bool run_until(const std::function<bool()>& done, uint64_t max_clocks) {
    for (uint64_t i = 0; i < max_clocks; ++i) {
      if (done()) return true;
      step();
    }
    return done();
  }
  void run(uint64_t clocks) {
    for (uint64_t i = 0; i < clocks; ++i) step();
  }
  void wait(size_t txn, uint64_t max_clocks = 200000) {
    if (!run_until([&] { return cpu.txn(txn).done(); }, max_clocks))
      ADD_FAILURE() << "transaction " << txn << " did not finish in " << max_clocks << " clocks";
  }
  // Enumerate the card at kBar with latency timer `lt`.
  CardDriver::Enumeration enumerate(uint8_t lt = 64) { return driver.enumerate(kBar, lt); }

 private:
  // The card's fills are checked against the host memory's image (`mem` is
  // built before `mon`).
  Monitor::Config monitor_config() const {
    Monitor::Config c = opt_.monitor;
    c.card = card_id;
    c.image = &mem.image();
    c.image_base = mem.config().base;
    return c;
  }
};

// Bytes 0..n-1 of a memory image with a recognisable, address-derived pattern.
inline std::vector<uint8_t> pattern_image(size_t bytes, uint32_t seed = 1) {
  std::vector<uint8_t> m(bytes);
  uint32_t x = seed * 2654435761u + 1u;
  for (size_t i = 0; i < bytes; ++i) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    m[i] = uint8_t(x >> 24);
  }
  return m;
}

}  // namespace rbcvr::test::pci_tb
