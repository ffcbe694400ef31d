// The PCI monitor catches what it claims to: clean traces recorded from real
// runs (the unit as target and as master, the host CPU, the host memory)
// pass without a violation, and each kind of violation planted into a copy
// of one of them is reported, at the planted clock, under its rule. Two
// timing rules are shown on live runs of a host memory set up to break them
// (and not to, one clock short of the limit).
#include <gtest/gtest.h>

#include <bit>
#include <functional>

#include "tests/rtl/test_rtl_pci_harness.hpp"

namespace rbcvr::test::pci_tb {
namespace {

using Rule = Monitor::Rule;
using Trace = std::vector<Clock>;

constexpr uint32_t kImageBase = 0x00300000u;

BenchOptions options(uint32_t seed) {
  BenchOptions o;
  o.seed = seed;
  o.image = pattern_image(8192, seed);
  o.mem.base = kImageBase;
  o.mem.seed = seed;
  o.cpu.seed = seed;
  o.arb.seed = seed;
  o.record = true;
  return o;
}

// The recorded scenarios. Agent ids: 0 host CPU, 1 host memory, 2 card.
constexpr int kCpu = 0, kCard = 2;

struct Recorded {
  Trace trace;
  std::vector<uint8_t> image;
};

// Ray writes to the card (one retried), result reads with master wait
// states, a configuration read nobody answers, and card fills: plain and
// one word a transaction (the memory disconnects every data phase).
Recorded record(bool disconnecting_memory) {
  BenchOptions o = options(disconnecting_memory ? 2 : 1);
  if (disconnecting_memory) o.mem.disconnect_data_percent = 100;
  PciBench b(o);
  b.enumerate(64);
  b.vu.busy_clocks = 40;
  b.driver.send_ray(0, RayParams{}, 1, 3);
  b.wait(b.driver.send_ray(0, RayParams{}, 2, 3));  // retried while the first is "running"
  b.vu.results[1].push_back({1, 2, 3, 4, 5, 6, 7, 8});
  b.run(2);
  b.wait(b.driver.read_result(1));
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kConfigRead;
  t.addr = config_address(5, 0, 0);
  b.wait(b.cpu.submit(t));
  b.fill.add(kImageBase + 0x40);
  b.fill.add(kImageBase + 0x1230);
  EXPECT_TRUE(b.run_until([&] { return b.fill.finished(); }, 400));
  b.run(4);
  EXPECT_TRUE(b.mon.clean()) << b.mon.report();
  return {b.trace_log, o.image};
}

// A read of the card's result window with master wait states (TRDY# waits
// for IRDY#).
Recorded record_waiting_reads() {
  BenchOptions o = options(3);
  o.cpu.irdy_wait_percent = 100;
  o.cpu.max_irdy_wait = 2;
  PciBench b(o);
  b.enumerate(64);
  b.vu.results[0].push_back({1, 2, 3, 4, 5, 6, 7, 8});
  b.run(2);
  b.wait(b.driver.read_result(0));
  b.run(4);
  EXPECT_TRUE(b.mon.clean()) << b.mon.report();
  return {b.trace_log, o.image};
}

std::vector<Monitor::Violation> check(const Recorded& r, const Trace& t, int max_phases = 4) {
  Monitor::Config c;
  c.card = kCard;
  c.card_max_phases = max_phases;
  c.image = &r.image;
  c.image_base = kImageBase;
  Monitor m(c);
  for (const Clock& k : t) m.clock(k.bus, k.gnt_n);
  return m.violations();
}

bool address_phase(const Trace& t, size_t k) {
  return !t[k].bus.frame_n && (k == 0 || (t[k - 1].bus.frame_n && t[k - 1].bus.irdy_n));
}
// Address phases by `master` whose command passes `cmd_ok`.
std::vector<size_t> transactions(const Trace& t, int master, const std::function<bool(uint8_t)>& cmd_ok) {
  std::vector<size_t> out;
  for (size_t k = 0; k < t.size(); ++k)
    if (address_phase(t, k) && t[k].bus.driver[kFrame] == master && cmd_ok(t[k].bus.cbe)) out.push_back(k);
  return out;
}
bool is_fill(uint8_t c) { return is_mem_read(c); }
bool is_mem_write(uint8_t c) { return c == cmd::kMemWrite; }
// The first clock at or after `from` that passes `pred`.
size_t find(const Trace& t, size_t from, const std::function<bool(const Signals&)>& pred) {
  for (size_t k = from; k < t.size(); ++k)
    if (pred(t[k].bus)) return k;
  ADD_FAILURE() << "pattern not found";
  return from;
}

struct Plant {
  const char* name;
  Rule rule;
  // Mutates the trace, returns the clock where the violation must be reported.
  std::function<size_t(Trace&)> plant;
  bool waiting_reads = false;  // plant into the waiting-read trace
  bool disconnects = false;    // plant into the disconnecting-memory trace
  int max_phases = 4;
};

TEST(RtlPciMonitor, RecordedTracesAreClean) {
  for (bool d : {false, true}) {
    const Recorded r = record(d);
    const auto v = check(r, r.trace);
    EXPECT_TRUE(v.empty()) << v.size() << " violations, first " << Monitor::rule_name(v[0].rule) << ": " << v[0].what;
    EXPECT_FALSE(transactions(r.trace, kCard, is_fill).empty());
  }
  const Recorded w = record_waiting_reads();
  EXPECT_TRUE(check(w, w.trace).empty());
}

TEST(RtlPciMonitor, CatchesEveryPlantedViolation) {
  const Recorded plain = record(false), disc = record(true), waits = record_waiting_reads();
  const auto first_write = [&](const Trace& t) { return transactions(t, kCpu, is_mem_write).at(2); };
  const auto first_fill = [&](const Trace& t) { return transactions(t, kCard, is_fill).at(0); };
  const std::vector<Plant> plants = {
      {"two drivers on AD", Rule::kContention,
       [&](Trace& t) { size_t k = first_write(t) + 3; t[k].bus.driver[kAd] = kSeveral; return k; }},
      {"target drives AD in the read turnaround clock", Rule::kTurnaround,
       [&](Trace& t) {
         const size_t a = transactions(t, kCpu, [](uint8_t c) { return c == cmd::kMemReadMultiple; }).at(0);
         t[a + 1].bus.driver[kAd] = int8_t(kCard);
         return a + 1;
       }},
      {"TRDY# released while asserted", Rule::kReleasedAsserted,
       [&](Trace& t) {
         size_t k = find(t, first_write(t), [](const Signals& s) { return !s.trdy_n && s.driver[kTrdy] == kCard; });
         t[k + 1].bus.driver[kTrdy] = kNobody;
         t[k + 1].bus.trdy_n = true;
         return k + 1;
       }},
      {"two GNT# at once", Rule::kGrantMultiple,
       [&](Trace& t) { t[40].gnt_n = {false, true, false}; return size_t(40); }},
      {"FRAME# without GNT#", Rule::kNoGrant,
       [&](Trace& t) { size_t a = first_write(t); t[a - 1].gnt_n[kCpu] = true; return a; }},
      {"fast back-to-back", Rule::kFastBackToBack,
       [&](Trace& t) {
         const size_t a = first_write(t);
         size_t l = find(t, a + 1, [](const Signals& s) { return s.frame_n && !s.irdy_n && !s.trdy_n; });
         Signals& s = t[l + 1].bus;
         s.frame_n = false;
         s.driver[kFrame] = int8_t(kCpu);
         return l + 1;
       }},
      {"address phase with AD floating", Rule::kAddressUndriven,
       [&](Trace& t) { size_t a = first_write(t); t[a].bus.driver[kAd] = kNobody; return a; }},
      {"FRAME# deasserted without IRDY#", Rule::kFrameWithoutIrdy,
       [&](Trace& t) {
         size_t l = find(t, first_write(t) + 1, [](const Signals& s) { return s.frame_n && !s.irdy_n; });
         t[l].bus.irdy_n = true;
         return l;
       }},
      {"IRDY# removed while waiting for TRDY#", Rule::kIrdyRemoved,
       [&](Trace& t) { size_t a = first_fill(t); t[a + 3].bus.irdy_n = true; return a + 3; }},
      {"FRAME# dropped while waiting", Rule::kFrameChanged,
       [&](Trace& t) { size_t a = first_fill(t); t[a + 3].bus.frame_n = true; return a + 3; }},
      {"C/BE# changed while waiting", Rule::kCbeUnstable,
       [&](Trace& t) { size_t a = first_fill(t); t[a + 4].bus.cbe = 0x5; return a + 4; }},
      {"FRAME# kept after STOP#", Rule::kFrameAfterStop,
       [&](Trace& t) {
         size_t k = find(t, first_fill(t), [](const Signals& s) { return !s.stop_n && !s.irdy_n && !s.frame_n; });
         t[k + 1].bus.frame_n = false;
         return k + 1;
       },
       false, true},
      {"IRDY# ten clocks late", Rule::kMasterLatency,
       [&](Trace& t) {
         size_t a = first_fill(t);
         for (size_t k = a + 1; k <= a + 9; ++k) t[k].bus.irdy_n = true;
         return a + 10;
       }},
      {"master abort after 3 clocks", Rule::kMasterAbortEarly,
       [&](Trace& t) {
         size_t a = transactions(t, kCpu, [](uint8_t c) { return c == cmd::kConfigRead; }).back();
         t[a + 3].bus.irdy_n = true;
         return a + 3;
       }},
      {"no master abort after 7 clocks", Rule::kMasterAbortLate,
       [&](Trace& t) {
         size_t a = transactions(t, kCpu, [](uint8_t c) { return c == cmd::kConfigRead; }).back();
         for (size_t k = a + 5; k <= a + 7; ++k) {
           t[k].bus.irdy_n = false;
           t[k].bus.driver[kIrdy] = int8_t(kCpu);
         }
         return a + 7;
       }},
      {"TRDY# without DEVSEL#", Rule::kTrdyWithoutDevsel,
       [&](Trace& t) {
         size_t k = find(t, first_write(t), [](const Signals& s) { return !s.trdy_n; });
         t[k].bus.devsel_n = true;
         return k;
       }},
      {"Retry without DEVSEL#", Rule::kStopWithoutDevsel,
       [&](Trace& t) {
         size_t k = find(t, 0, [](const Signals& s) { return !s.stop_n && s.trdy_n && s.driver[kStop] == kCard; });
         t[k].bus.devsel_n = true;
         return k;
       }},
      {"TRDY# changed while waiting for IRDY#", Rule::kTargetChanged,
       [&](Trace& t) {
         size_t k = find(t, 0, [](const Signals& s) { return !s.trdy_n && s.stop_n && s.irdy_n && s.driver[kTrdy] == kCard; });
         t[k + 1].bus.stop_n = false;
         return k + 1;
       },
       true},
      {"write data changed while waiting", Rule::kAdUnstable,
       [&](Trace& t) { size_t a = first_write(t); t[a + 2].bus.ad ^= 0x100; return a + 2; }},
      {"read data changed while waiting", Rule::kAdUnstable,
       [&](Trace& t) {
         size_t k = find(t, 0, [](const Signals& s) { return !s.trdy_n && s.irdy_n && s.driver[kTrdy] == kCard; });
         t[k + 1].bus.ad ^= 1;
         return k + 1;
       },
       true},
      {"STOP# released before FRAME#", Rule::kStopReleased,
       [&](Trace& t) {
         // A Retry: STOP# without TRDY#, held into the final phase.
         size_t k = find(t, 0, [](const Signals& s) { return !s.stop_n && s.trdy_n && s.driver[kStop] == kCard; });
         t[k + 1].bus.stop_n = true;
         return k + 1;
       }},
      {"DEVSEL# 6 clocks after the address", Rule::kDevselLate,
       [&](Trace& t) {
         size_t a = first_fill(t);
         for (size_t k = a + 2; k <= a + 5; ++k) t[k].bus.devsel_n = true;
         return a + 6;
       }},
      {"wrong PAR", Rule::kParity,
       [&](Trace& t) { size_t a = first_write(t); t[a + 3].bus.par = !t[a + 3].bus.par; return a + 3; }},
      {"a fill of four data phases against a limit of three", Rule::kBurstLength,
       [&](Trace& t) {
         size_t a = first_fill(t);
         return find(t, a, [](const Signals& s) { return !s.irdy_n && !s.trdy_n && s.frame_n; });
       },
       false, false, 3},
      {"a fill word that is not the image's", Rule::kFillData,
       [&](Trace& t) {
         size_t k = find(t, first_fill(t), [](const Signals& s) { return !s.irdy_n && !s.trdy_n; });
         t[k].bus.ad ^= 0x80000000u;
         return k;
       }},
      {"a resumed fill reads a word again", Rule::kFillRepeated,
       [&](Trace& t) {
         size_t a = transactions(t, kCard, is_fill).at(1);
         t[a].bus.ad -= 4;
         return find(t, a, [](const Signals& s) { return !s.irdy_n && !s.trdy_n; });
       },
       false, true},
      {"a resumed fill skips a word", Rule::kFillLost,
       [&](Trace& t) {
         size_t a = transactions(t, kCard, is_fill).at(1);
         t[a].bus.ad += 4;
         return a;
       },
       false, true},
  };
  for (const Plant& p : plants) {
    const Recorded& base = p.waiting_reads ? waits : (p.disconnects ? disc : plain);
    Trace t = base.trace;
    const size_t at = p.plant(t);
    const auto v = check(base, t, p.max_phases);
    bool caught = false;
    for (const auto& x : v) caught = caught || (x.rule == p.rule && x.clock == at);
    std::string got;
    for (const auto& x : v) got += std::string(" ") + Monitor::rule_name(x.rule) + "@" + std::to_string(x.clock);
    EXPECT_TRUE(caught) << p.name << ": want " << Monitor::rule_name(p.rule) << "@" << at << ", got" << got;
  }
}

// Latency limits on live runs: 16 clocks to the first TRDY#, 8 between data
// phases. One clock over is a violation, at the limit is not.
TEST(RtlPciMonitor, TargetLatencyLimits) {
  for (int first : {16, 17}) {
    BenchOptions o = options(4);
    o.record = false;
    o.mem.first_trdy = first;
    PciBench b(o);
    b.enumerate(64);
    b.fill.add(kImageBase);
    ASSERT_TRUE(b.run_until([&] { return b.fill.finished(); }, 400));
    EXPECT_EQ(b.mon.count(Rule::kInitialLatency), first > 16 ? 1u : 0u) << "first TRDY# after " << first;
    EXPECT_EQ(b.mon.violations().size(), b.mon.count(Rule::kInitialLatency)) << b.mon.report();
  }
  for (int wait : {7, 8}) {
    BenchOptions o = options(5);
    o.record = false;
    o.mem.wait_percent = 100;
    o.mem.max_wait = wait;
    PciBench b(o);
    b.enumerate(64);
    for (int i = 0; i < 10; ++i) b.fill.add(kImageBase + 16 * uint32_t(i));
    ASSERT_TRUE(b.run_until([&] { return b.fill.finished(); }, 4000));
    if (wait == 7) {
      EXPECT_TRUE(b.mon.clean()) << b.mon.report();
    } else {
      EXPECT_GT(b.mon.count(Rule::kSubsequentLatency), 0u);
      EXPECT_EQ(b.mon.violations().size(), b.mon.count(Rule::kSubsequentLatency)) << b.mon.report();
    }
  }
}

// The bus's own detector: two agents enabling one line.
TEST(RtlPciMonitor, BusRecordsContention) {
  Bus bus;
  bus.add_agent("a");
  bus.add_agent("b");
  Drive d1, d2;
  d1.oe = line_bit(kIrdy);
  d1.irdy_n = false;
  d2.oe = line_bit(kIrdy) | line_bit(kTrdy);
  const Signals s = bus.resolve({d1, d2});
  EXPECT_EQ(s.driver[kIrdy], kSeveral);
  EXPECT_EQ(s.driver[kTrdy], 1);
  ASSERT_EQ(bus.conflicts().size(), 1u);
  EXPECT_EQ(bus.conflicts()[0].line, kIrdy);
  const Signals idle = bus.resolve({Drive{}, Drive{}});
  EXPECT_TRUE(idle.frame_n && idle.irdy_n && idle.trdy_n && idle.devsel_n && idle.stop_n && idle.perr_n)
      << "pull-ups on the control lines";
  EXPECT_EQ(idle.driver[kAd], kNobody);
}

// PAR folds by XOR (pci_signals.hpp): the parity of the 36 lines' ones,
// as counting them says.
TEST(RtlPciMonitor, ParityIsTheCountOfOnes) {
  uint32_t x = 1;
  for (int i = 0; i < 100000; ++i) {
    x = x * 1664525u + 1013904223u;
    const uint32_t ad = i < 64 ? (i < 32 ? 1u << i : ~(1u << (i - 32))) : x;
    const uint8_t cbe = uint8_t(x >> 7);  // the upper four bits are no lines
    const bool want = ((std::popcount(ad) + std::popcount(unsigned(cbe & 0xFu))) & 1) != 0;
    ASSERT_EQ(parity(ad, cbe), want) << std::hex << ad << " " << unsigned(cbe);
  }
}

}  // namespace
}  // namespace rbcvr::test::pci_tb
