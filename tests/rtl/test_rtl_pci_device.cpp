// The board's PCI device (rtl/board/rbcvr_pci_device.v: rbcvr_pci_unit with
// RegInputs = 1 inside the XC3195A's pins) on one simulated PCI bus with the
// host CPU, the host memory, the arbiter and the monitor, and with the board's
// neighbours as stand-ins: the VU devices on the local data bus LD (a result
// word driven the clock after res_rd, from a register, as rbcvr_vu_device
// does) and the cache device on the fill interface (the word taken from CD
// the clock after fill_valid). What the unit suites cannot see is checked
// here: slow DEVSEL#, register and control writes on LD with their strobes,
// the one-clock result latency (wait states, never a wrong word), LD never
// driven by two devices, and the CD timing of the fill words.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <deque>
#include <map>
#include <vector>

#include "sim/pci/pci_arbiter.hpp"
#include "sim/pci/pci_bus.hpp"
#include "sim/pci/pci_card_driver.hpp"
#include "sim/pci/pci_card_map.hpp"
#include "sim/pci/pci_host_cpu.hpp"
#include "sim/pci/pci_host_memory.hpp"
#include "sim/pci/pci_monitor.hpp"
#include "sim/reg_driver.hpp"
#include "sim/rtl/rtl_pci_unit.hpp"
#include "tests/rtl/test_rtl_pci_harness.hpp"  // pattern_image

namespace rbcvr::test::pci_dev {
namespace {

using namespace rbcvr::pci;
using pci_tb::pattern_image;

constexpr int kRegStart = 15;
constexpr int kFirstPerRayReg = 8;
constexpr uint32_t kStDevselSlow = 2u << (16 + 9);

// The two VU devices' side of LD and of their status pins: a register write
// is taken when wr_valid[u] is high (the word from the device's own LD
// drive); START makes the shadow set busy from the next clock for
// `busy_clocks`; res_rd[u] in clock t makes VU u drive result word res_sel
// on LD in t + 1; res_pop removes the front result (res_valid follows a clock
// later). Every clock it checks the LD rules of docs/board.md.
class VuDevices {
 public:
  struct Write {
    uint64_t clock = 0;
    int vu = 0;  // -1: the cache's control write (cwr_valid)
    uint8_t addr = 0;
    uint32_t data = 0;
  };
  int busy_clocks = 1;
  std::vector<Write> writes;
  std::deque<std::array<uint32_t, 8>> results[2];
  uint64_t pops[2] = {0, 0}, bad_pops = 0, lost_writes = 0, starts[2] = {0, 0};
  uint64_t ld_faults = 0;      // two drivers on LD, a strobe without the word, the word without a strobe
  uint64_t res_reads = 0;      // clocks a VU drove a result word

  uint8_t shadow_free() const { return uint8_t((busy_[0] == 0 ? 1 : 0) | (busy_[1] == 0 ? 2 : 0)); }
  uint8_t res_valid() const { return uint8_t((valid_[0] ? 1 : 0) | (valid_[1] ? 2 : 0)); }
  // LD as resolved in this clock (wired OR of the enabled drivers).
  uint32_t ld(const sim::PciDeviceOut& o) const {
    return (o.ld_oe ? o.ld : 0u) | (drive_ ? word_ : 0u);
  }
  std::vector<Write> writes_to(int vu) const {
    std::vector<Write> out;
    for (const Write& w : writes)
      if (w.vu == vu) out.push_back(w);
    return out;
  }

  void tick(const sim::PciDeviceOut& o, uint64_t clock) {
    if (o.ld_oe && drive_) ++ld_faults;
    if ((o.wr_valid != 0 || o.cwr_valid) != o.ld_oe) ++ld_faults;
    if (o.res_rd == 3) ++ld_faults;  // both VUs would drive LD in the next clock
    if (drive_) ++res_reads;
    bool start[2] = {false, false};
    for (int u = 0; u < 2; ++u) {
      if (!(o.wr_valid >> u & 1u)) continue;
      writes.push_back({clock, u, o.wr_addr, o.ld});
      if (o.wr_addr >= kFirstPerRayReg && busy_[u] > 0) ++lost_writes;
      if (o.wr_addr == kRegStart && busy_[u] == 0) start[u] = true;
    }
    if (o.cwr_valid) writes.push_back({clock, -1, o.wr_addr, o.ld});
    // The result word register: the current result, before this edge's pop.
    drive_ = false;
    for (int u = 0; u < 2; ++u) {
      if (!(o.res_rd >> u & 1u)) continue;
      drive_ = true;
      word_ = valid_[u] ? results[u].front()[o.res_sel & 7u] : 0xDEADBEEFu;
    }
    for (int u = 0; u < 2; ++u) {
      if (o.res_pop >> u & 1u) {
        if (!valid_[u]) {
          ++bad_pops;
        } else {
          results[u].pop_front();
          ++pops[u];
        }
      }
      if (busy_[u] > 0) --busy_[u];
      if (start[u]) {
        busy_[u] = busy_clocks < 1 ? 1 : busy_clocks;
        ++starts[u];
      }
      valid_[u] = !results[u].empty();
    }
  }

 private:
  int busy_[2] = {0, 0};
  bool valid_[2] = {false, false};
  bool drive_ = false;
  uint32_t word_ = 0;
};

// The cache device's side of the fills: fill_req held until fill_done or
// fill_err; the word announced by fill_valid / fill_idx in clock t is taken
// from CD in t + 1, where cd_oe must be high (and nowhere else).
class CacheFills {
 public:
  struct Fill {
    uint32_t addr = 0;
    bool done = false, err = false;
    uint32_t words[4] = {0, 0, 0, 0};
    int got = 0;
  };
  std::vector<Fill> fills;
  uint64_t cd_faults = 0, order_errors = 0;

  void add(uint32_t addr) {
    Fill f;
    f.addr = addr;
    fills.push_back(f);
  }
  bool req() const { return active_; }
  uint32_t addr() const { return active_ ? fills[cur_].addr : 0; }
  bool finished() const { return !active_ && next_ == fills.size(); }

  void tick(const sim::PciDeviceOut& o) {
    if (o.cd_oe != pending_) ++cd_faults;
    if (pending_ && o.cd_oe && pending_fill_ < fills.size()) fills[pending_fill_].words[pending_idx_] = o.cd;
    pending_ = false;
    if (active_) {
      Fill& f = fills[cur_];
      if (o.fill_valid) {
        if (o.fill_idx != f.got || f.got >= 4) ++order_errors;
        pending_ = true;
        pending_idx_ = o.fill_idx & 3u;
        pending_fill_ = cur_;
        ++f.got;
      }
      if (o.fill_done || o.fill_err) {
        f.done = o.fill_done;
        f.err = o.fill_err;
        active_ = false;
      }
    } else if (o.fill_valid || o.fill_done || o.fill_err) {
      ++order_errors;
    }
    if (!active_ && next_ < fills.size()) {
      cur_ = next_++;
      active_ = true;
    }
  }

 private:
  size_t next_ = 0, cur_ = 0, pending_fill_ = 0;
  bool active_ = false, pending_ = false;
  uint32_t pending_idx_ = 0;
};

struct Options {
  uint32_t seed = 1;
  HostMemory::Config mem;
  Arbiter::Config arb;
  HostCpu::Config cpu;
  std::string trace;
};

class DeviceBench {
  Options opt_;
  std::vector<uint8_t> image_;

 public:
  static constexpr uint32_t kBar = 0xFEB00000u;

  explicit DeviceBench(const Options& o)
      : opt_(o),
        image_(pattern_image(4096, o.seed)),
        cpu_id(bus.add_agent("host cpu")),
        mem_id(bus.add_agent("host memory")),
        card_id(bus.add_agent("card")),
        cpu(o.cpu),
        mem(image_, o.mem),
        arb(2, o.arb),
        mon(monitor_config()),
        dev(sim::RtlPciDevice::Options{o.seed, o.trace, true}),
        driver(cpu, [this](size_t id) { wait(id); }, 0) {}

  Bus bus;
  const int cpu_id, mem_id, card_id;
  HostCpu cpu;
  HostMemory mem;
  Arbiter arb;
  Monitor mon;
  sim::RtlPciDevice dev;
  VuDevices vu;
  CacheFills fill;
  CardDriver driver;
  uint64_t clock = 0;
  uint8_t cache_status = 0;
  bool vu_err = false;
  uint64_t target_waits = 0;  // clocks with DEVSEL#, IRDY# and neither TRDY# nor STOP# from the card
  std::function<void(const Signals&, const sim::PciDeviceOut&)> observe;

  void step() {
    const sim::PciDeviceOut o = dev.out();
    const Signals s = bus.resolve({cpu.out(), mem.out(), o.bus});
    const bool gnt_cpu = arb.gnt_n(0), gnt_card = arb.gnt_n(1);
    mon.clock(s, {gnt_cpu, true, gnt_card});
    if (s.driver[kDevsel] == card_id && !s.devsel_n && !s.irdy_n && s.trdy_n && s.stop_n) ++target_waits;
    if (observe) observe(s, o);
    sim::PciDeviceIn in;
    in.bus = s;
    in.idsel = s.driven(kAd) && (s.ad >> 16 & 1u);
    in.gnt_n = gnt_card;
    in.ld = vu.ld(o);
    in.res_valid = vu.res_valid();
    in.shadow_free = vu.shadow_free();
    in.idle = 3;
    in.vu_err = vu_err;
    in.fill_req = fill.req();
    in.fill_addr = fill.addr();
    in.cache_status = cache_status;
    cpu.tick(s, gnt_cpu);
    mem.tick(s);
    arb.tick({cpu.req_n(), o.req_n}, s);
    fill.tick(o);
    vu.tick(o, clock);
    dev.tick(in);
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
  CardDriver::Enumeration enumerate(uint8_t lt = 64) { return driver.enumerate(kBar, lt); }

 private:
  Monitor::Config monitor_config() const {
    Monitor::Config c;
    c.card = card_id;
    c.image = &mem.image();
    c.image_base = mem.config().base;
    return c;
  }
};

#define EXPECT_MONITOR_CLEAN(b) EXPECT_TRUE((b).mon.clean()) << (b).mon.report()

Options default_options(uint32_t seed = 1) {
  Options o;
  o.seed = seed;
  o.mem.base = 0x00100000u;
  o.cpu.seed = seed;
  o.arb.seed = seed;
  return o;
}

RayParams sample_ray(uint32_t k) {
  RayParams r;
  r.id = 1000 + k;
  r.X = 0x012345 + k * 0x10101;
  r.Y = 0x023456 + k * 0x20202;
  r.Z = 0x034567 + k * 0x30303;
  r.dX = int32_t(0x00F000 - int32_t(k) * 0x111);
  r.dY = -int32_t(0x000800 + k * 7);
  r.dZ = int32_t(0x000400 + k * 3);
  r.F0 = 0xC000 + k;
  r.dF = -int32_t(0x20 + k);
  r.N = uint16_t(100 + k);
  r.octant = octant_of(r.dX, r.dY, r.dZ);
  skip_table(r.dX, r.dY, r.dZ, r.m);
  return r;
}

std::map<uint8_t, uint32_t> expected_ray_registers(const RayParams& r, uint32_t tag, int rmax) {
  sim::RegWrite w[sim::kRayWrites];
  sim::ray_writes(r, tag, w);
  std::map<uint8_t, uint32_t> m;
  for (const sim::RegWrite& x : w) {
    const bool sram = x.addr >= 32;
    if (sram && (x.addr - 32) / 8 > rmax) continue;
    if (x.addr != kRegStart) m[x.addr] = x.data;
  }
  return m;
}

size_t mem_write(DeviceBench& b, uint32_t offset, std::vector<uint32_t> words) {
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kMemWrite;
  t.addr = DeviceBench::kBar + offset;
  t.data = std::move(words);
  return b.cpu.submit(t);
}

size_t mem_read(DeviceBench& b, uint32_t offset, size_t count) {
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kMemRead;
  t.addr = DeviceBench::kBar + offset;
  t.count = count;
  return b.cpu.submit(t);
}

std::array<uint32_t, 8> sample_result(uint32_t k) {
  std::array<uint32_t, 8> w{};
  for (uint32_t i = 0; i < 8; ++i) w[i] = 0x10000000u * (i + 1) + k * 0x101u + i;
  return w;
}

TEST(RtlPciDevice, EnumeratesWithSlowDevsel) {
  DeviceBench b(default_options(3));
  const auto e = b.enumerate();
  ASSERT_TRUE(e.found);
  EXPECT_EQ(e.vendor, card::kVendorId);
  EXPECT_EQ(e.device, card::kDeviceId);
  EXPECT_EQ(e.bar_size, card::kBarBytes);
  EXPECT_EQ(e.bar, DeviceBench::kBar);
  EXPECT_EQ(b.driver.config_read(card::kCfgCommand) & (3u << 25), kStDevselSlow);
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordId)), card::kIdWord);
  // DEVSEL# three clocks after the address phase, never earlier.
  int first = -1;
  uint64_t a = 0;
  bool in = false;
  b.observe = [&](const Signals& s, const sim::PciDeviceOut&) {
    if (!s.frame_n && !in) {
      in = true;
      a = b.clock;
    }
    if (in && !s.devsel_n && s.driver[kDevsel] == b.card_id && first < 0) first = int(b.clock - a);
    if (s.frame_n && s.irdy_n) in = false;
  };
  b.driver.read32(card::offset(card::kControl, card::kWordStatus));
  EXPECT_EQ(first, 3);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciDevice, RegisterWritesGoOutOnLd) {
  DeviceBench b(default_options(4));
  b.enumerate();
  std::vector<uint32_t> words;
  for (uint32_t i = 0; i < 8; ++i) words.push_back(0x5000u + i);
  b.wait(mem_write(b, card::offset(card::kRaw1), words));
  b.wait(mem_write(b, card::offset(card::kBroadcast), {0xA0u, 0xA1u, 0xA2u}));
  b.run(6);
  const auto w1 = b.vu.writes_to(1), w0 = b.vu.writes_to(0);
  ASSERT_EQ(w1.size(), 11u);
  for (uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(w1[i].addr, i);
    EXPECT_EQ(w1[i].data, words[i]);
    if (i > 0) {
      EXPECT_EQ(w1[i].clock, w1[i - 1].clock + 1) << "one write a clock, as the burst came";
    }
  }
  ASSERT_EQ(w0.size(), 3u);
  for (uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(w0[i].addr, i);
    EXPECT_EQ(w0[i].data, 0xA0u + i);
    EXPECT_EQ(w1[8 + i].clock, w0[i].clock) << "a broadcast is both strobes in one clock";
  }
  // A ray through the compact window: every register exact, START last.
  for (int rmax : {0, 3, 7}) {
    b.vu.writes.clear();
    const RayParams r = sample_ray(uint32_t(rmax));
    b.wait(b.driver.send_ray(0, r, 77, rmax));
    b.run(10);
    const auto w = b.vu.writes_to(0);
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w.back().addr, kRegStart);
    std::map<uint8_t, uint32_t> got;
    for (const auto& x : w)
      if (x.addr != kRegStart) got[x.addr] = x.data;
    EXPECT_EQ(got, expected_ray_registers(r, 77, rmax)) << "rmax " << rmax;
  }
  EXPECT_EQ(b.vu.lost_writes, 0u);
  EXPECT_EQ(b.vu.ld_faults, 0u);
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordStatus)) & card::kStPortOverrun, 0u);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciDevice, ControlAndMdrpWritesGoToTheCacheOnLd) {
  DeviceBench b(default_options(5));
  b.enumerate();
  b.driver.write32(card::offset(card::kControl, card::kWordControl), card::kCtlInvalidate);
  b.driver.write32(card::offset(card::kControl, card::kWordMdrp), 0x1FFFFFu);
  b.driver.write32(card::offset(card::kControl, card::kWordControl), card::kCtlClearErrors);
  b.driver.write32(card::offset(card::kControl, card::kWordIntMask), 0x3u);  // not for the cache
  b.run(6);
  const auto c = b.vu.writes_to(-1);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].addr, card::kWordControl);
  EXPECT_EQ(c[0].data, card::kCtlInvalidate);
  EXPECT_EQ(c[1].addr, card::kWordMdrp);
  EXPECT_EQ(c[1].data, 0x1FFFFFu);
  EXPECT_EQ(c[2].addr, card::kWordControl);
  EXPECT_EQ(c[2].data, card::kCtlClearErrors);
  EXPECT_TRUE(b.vu.writes_to(0).empty() && b.vu.writes_to(1).empty()) << "no VU strobe for a control word";
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordMdrp)), 0x1FFFFFu) << "kept for read-back";
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordIntMask)), 0x3u);
  EXPECT_EQ(b.vu.ld_faults, 0u);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciDevice, ResultReadsTakeTheWordFromLdAClockAfterResRd) {
  DeviceBench b(default_options(6));
  b.enumerate();
  b.vu.results[0].push_back(sample_result(1));
  b.vu.results[1].push_back(sample_result(2));
  b.vu.results[1].push_back(sample_result(3));
  b.run(4);
  for (int k = 0; k < 3; ++k) {
    const int u = k == 0 ? 0 : 1;
    const auto want = sample_result(uint32_t(k + 1));
    const size_t id = mem_read(b, card::offset(card::result(u)), 8);
    b.wait(id);
    ASSERT_EQ(b.cpu.txn(id).status, HostCpu::Status::kOk);
    ASSERT_EQ(b.cpu.txn(id).data.size(), 8u);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(b.cpu.txn(id).data[size_t(i)], want[size_t(i)]) << "word " << i;
    EXPECT_EQ(b.cpu.txn(id).bus_transactions, 1);
    b.run(4);
  }
  EXPECT_EQ(b.vu.pops[0], 1u);
  EXPECT_EQ(b.vu.pops[1], 2u);
  EXPECT_EQ(b.vu.bad_pops, 0u);
  EXPECT_GT(b.target_waits, 0u) << "the LD latency costs wait states before the first word";
  // A partial burst from word 5 pops; one that ends on word 6 does not.
  b.vu.results[0].push_back(sample_result(4));
  b.vu.results[0].push_back(sample_result(5));
  b.run(4);
  const size_t p = mem_read(b, card::offset(card::kResult0, 5), 2);
  b.wait(p);
  EXPECT_EQ(b.cpu.txn(p).data[0], sample_result(4)[5]);
  EXPECT_EQ(b.cpu.txn(p).data[1], sample_result(4)[6]);
  b.run(4);
  EXPECT_EQ(b.vu.pops[0], 1u);
  const size_t q = mem_read(b, card::offset(card::kResult0, 5), 3);
  b.wait(q);
  EXPECT_EQ(b.cpu.txn(q).data[2], sample_result(4)[7]);
  b.run(4);
  EXPECT_EQ(b.vu.pops[0], 2u);
  EXPECT_EQ(b.driver.read32(card::offset(card::kResult0, 0)), sample_result(5)[0]);
  EXPECT_EQ(b.vu.ld_faults, 0u);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciDevice, ReadWithoutAResultIsRetried) {
  DeviceBench b(default_options(7));
  b.enumerate();
  const size_t id = mem_read(b, card::offset(card::kResult1), 8);
  b.run(60);
  EXPECT_FALSE(b.cpu.txn(id).done());
  b.vu.results[1].push_back(sample_result(9));
  b.wait(id);
  EXPECT_GT(b.cpu.txn(id).retries, 0);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(b.cpu.txn(id).data[size_t(i)], sample_result(9)[size_t(i)]);
  b.run(4);
  EXPECT_EQ(b.vu.pops[1], 1u);
  EXPECT_EQ(b.vu.ld_faults, 0u);
  EXPECT_MONITOR_CLEAN(b);
}

// Rays and result reads back to back, with master wait states: the ray
// tail's register writes and the VUs' result words share LD and never meet.
TEST(RtlPciDevice, RaysAndResultReadsShareLd) {
  for (uint32_t seed : {11u, 12u, 13u}) {
    Options o = default_options(seed);
    o.cpu.irdy_wait_percent = seed == 11 ? 0 : 30;
    o.cpu.max_irdy_wait = 3;
    o.arb.park = true;
    o.arb.park_agent = 0;
    DeviceBench b(o);
    b.enumerate();
    b.vu.busy_clocks = 3;
    std::vector<size_t> reads;
    for (uint32_t k = 0; k < 8; ++k) {
      const int u = int(k % 2);
      b.vu.results[u].push_back(sample_result(100 + k));
      b.driver.send_ray(u, sample_ray(k), k, 3);
      reads.push_back(b.driver.read_result(u, 1));
    }
    b.wait(reads.back());
    b.run(10);
    for (uint32_t k = 0; k < 8; ++k) {
      const auto& t = b.cpu.txn(reads[k]);
      ASSERT_EQ(t.status, HostCpu::Status::kOk) << "seed " << seed;
      for (size_t i = 0; i < 7; ++i) EXPECT_EQ(t.data[i], sample_result(100 + k)[i + 1]) << "seed " << seed << " ray " << k;
    }
    EXPECT_EQ(b.vu.starts[0] + b.vu.starts[1], 8u);
    EXPECT_EQ(b.vu.pops[0] + b.vu.pops[1], 8u);
    EXPECT_EQ(b.vu.lost_writes, 0u);
    EXPECT_EQ(b.vu.bad_pops, 0u);
    EXPECT_EQ(b.vu.ld_faults, 0u) << "seed " << seed;
    EXPECT_GT(b.vu.res_reads, 0u);
    EXPECT_MONITOR_CLEAN(b);
  }
}

// Fills under every target termination and latency: each word on CD the
// clock after its fill_valid, equal to the memory image, in order.
TEST(RtlPciDevice, FillWordsComeOnCdAClockAfterFillValid) {
  for (uint32_t seed : {21u, 22u, 23u}) {
    Options o = default_options(seed);
    o.mem.wait_percent = 20;
    o.mem.max_wait = 3;
    o.mem.disconnect_data_percent = 10;
    o.mem.disconnect_nodata_percent = 5;
    o.mem.retry_percent = 10;
    o.mem.devsel_clocks = 1 + int(seed % 3);
    o.mem.first_trdy = 5 + int(seed % 4);
    DeviceBench b(o);
    b.enumerate();
    for (uint32_t k = 0; k < 40; ++k) b.fill.add(o.mem.base + 16u * ((k * 37u + seed) % 256u));
    ASSERT_TRUE(b.run_until([&] { return b.fill.finished(); }, 40000));
    b.run(4);
    for (const auto& f : b.fill.fills) {
      ASSERT_TRUE(f.done) << "seed " << seed;
      for (uint32_t i = 0; i < 4; ++i)
        EXPECT_EQ(f.words[i], b.mem.word(f.addr + 4 * i)) << "seed " << seed << " block " << std::hex << f.addr;
    }
    EXPECT_EQ(b.fill.cd_faults, 0u);
    EXPECT_EQ(b.fill.order_errors, 0u);
    EXPECT_MONITOR_CLEAN(b);
  }
}

// A result burst streams (StreamResults, the board's default): with no
// master wait states the card asserts TRDY# in consecutive clocks, the first
// at A+4 (three clocks after the address: slow DEVSEL# and LD's clock), so
// eight words take eight TRDY# clocks and no target wait state after the
// first phase. STATUS and configuration reads keep a wait state a phase.
TEST(RtlPciDevice, AResultBurstReadsAWordAClock) {
  DeviceBench b(default_options(41));
  b.enumerate();
  b.vu.results[1].push_back(sample_result(41));
  b.vu.results[1].push_back(sample_result(42));
  b.run(4);
  uint64_t a = 0, first = 0, last = 0, trdy = 0, waits_after_first = 0;
  bool in = false;
  b.observe = [&](const Signals& s, const sim::PciDeviceOut&) {
    if (!s.frame_n && !in && s.irdy_n) {
      in = true;
      a = b.clock;
      first = last = trdy = waits_after_first = 0;
    }
    if (!in) return;
    const bool card = s.driver[kDevsel] == b.card_id && !s.devsel_n;
    if (card && !s.trdy_n && !s.irdy_n) {
      if (trdy == 0) first = b.clock - a;
      last = b.clock - a;
      ++trdy;
    } else if (card && trdy > 0 && !s.irdy_n && s.stop_n) {
      ++waits_after_first;
    }
    if (s.frame_n && s.irdy_n && trdy > 0) in = false;
  };
  for (int k = 0; k < 2; ++k) {
    const size_t id = mem_read(b, card::offset(card::kResult1), 8);
    b.wait(id);
    ASSERT_EQ(b.cpu.txn(id).status, HostCpu::Status::kOk);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(b.cpu.txn(id).data[size_t(i)], sample_result(uint32_t(41 + k))[size_t(i)]);
    EXPECT_EQ(b.cpu.txn(id).bus_transactions, 1);
    EXPECT_EQ(trdy, 8u) << "eight data phases";
    EXPECT_EQ(first, 4u) << "the first TRDY# at A+4";
    EXPECT_EQ(last, 11u) << "the eighth at A+11: one word a clock";
    EXPECT_EQ(waits_after_first, 0u);
    EXPECT_EQ(b.cpu.txn(id).bus_clocks, 13u) << "address, three clocks, eight words, turnaround";
    b.run(4);
  }
  EXPECT_EQ(b.vu.pops[1], 2u);
  // A register read burst (ID, STATUS, the CONTROL word) keeps the wait state
  // after each phase: its data comes from a register of last clock's address.
  const size_t r = mem_read(b, card::offset(card::kControl, card::kWordId), 3);
  b.wait(r);
  EXPECT_EQ(b.cpu.txn(r).data[0], card::kIdWord);
  EXPECT_EQ(trdy, 3u);
  EXPECT_EQ(last - first, 4u) << "two clocks a register word";
  EXPECT_EQ(b.vu.ld_faults, 0u);
  EXPECT_MONITOR_CLEAN(b);
}

// Master wait states in a streamed result burst: the word LD brought for a
// phase the host did not take is asked for again, never kept twice nor
// skipped. Every burst of every start and length, with and without random
// IRDY# wait states of one to four clocks, returns the same words, and
// pops exactly the bursts that complete word 7.
TEST(RtlPciDevice, ResultBurstsWithMasterWaitStatesReturnTheSameWords) {
  std::vector<std::vector<uint32_t>> got[2];
  uint64_t waits[2] = {0, 0};
  for (int w = 0; w < 2; ++w) {
    for (uint32_t seed : {51u, 52u, 53u}) {
      Options o = default_options(seed);
      o.cpu.irdy_wait_percent = w == 0 ? 0 : 35;
      o.cpu.max_irdy_wait = 4;
      DeviceBench b(o);
      b.enumerate();
      uint64_t master_waits = 0;
      b.observe = [&](const Signals& s, const sim::PciDeviceOut&) {
        if (s.driver[kDevsel] == b.card_id && !s.devsel_n && s.irdy_n && !s.frame_n) ++master_waits;
      };
      uint32_t k = 0;
      const int u = int(seed % 2);
      b.vu.results[u].push_back(sample_result(seed * 100 + k));
      uint64_t pops = 0;
      for (int start = 0; start < 8; ++start) {
        for (int len = 1; start + len <= 8; ++len) {
          const size_t id = mem_read(b, card::offset(card::result(u), uint32_t(start)), size_t(len));
          b.wait(id);
          const auto& t = b.cpu.txn(id);
          ASSERT_EQ(t.status, HostCpu::Status::kOk);
          got[w].push_back(t.data);
          const auto want = sample_result(seed * 100 + k);
          for (int i = 0; i < len; ++i)
            EXPECT_EQ(t.data[size_t(i)], want[size_t(start + i)])
                << "seed " << seed << " words " << start << ".." << start + len - 1 << " word " << start + i;
          b.run(4);
          if (start + len == 8) {
            ++pops;
            b.vu.results[u].push_back(sample_result(seed * 100 + ++k));
            b.run(2);
          }
          EXPECT_EQ(b.vu.pops[u], pops) << "seed " << seed << " words " << start << ".." << start + len - 1;
        }
      }
      EXPECT_EQ(b.vu.bad_pops, 0u);
      EXPECT_EQ(b.vu.ld_faults, 0u);
      EXPECT_MONITOR_CLEAN(b);
      waits[w] += master_waits;
    }
  }
  EXPECT_EQ(waits[0], 0u);
  EXPECT_GT(waits[1], 50u) << "the host did insert wait states";
  EXPECT_EQ(got[0], got[1]) << "the same words with and without master wait states";
}

// The bus clocks a ray costs the host on the board (as RtlPciTarget.
// BusClocksPerRay measures the k+1 card's unit): slow DEVSEL# adds a clock
// before the first data phase of every burst, and the result read's words
// stream one a clock from A+4 (StreamResults).
TEST(RtlPciDevice, BusClocksPerRay) {
  DeviceBench b(default_options(9));
  b.enumerate();
  const int rays = 16;
  for (int rmax : {3, 7}) {
    const uint64_t before = b.mon.stats().agent[size_t(b.cpu_id)].owned_clocks;
    size_t last = 0;
    for (int k = 0; k < rays; ++k) {
      b.vu.results[k % 2].push_back(sample_result(uint32_t(k)));
      b.driver.send_ray(k % 2, sample_ray(uint32_t(k)), uint32_t(k), rmax);
      last = b.driver.read_result(k % 2, 1);  // words 1..7
    }
    b.wait(last);
    const double per_ray = double(b.mon.stats().agent[size_t(b.cpu_id)].owned_clocks - before) / rays;
    std::printf("board device, rmax %d: %.1f bus clocks a ray (write %u + read 7 data phases)\n", rmax, per_ray,
                card::ray_words(rmax));
    // Write: address, two clocks to DEVSEL# and TRDY#, the data phases, the
    // turnaround; read: address, three clocks to the first TRDY#, the seven
    // words one a clock, the turnaround.
    EXPECT_EQ(per_ray, double((card::ray_words(rmax) + 4) + (1 + 3 + 7 + 1)));
  }
  EXPECT_EQ(b.vu.ld_faults, 0u);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciDevice, StatusShowsTheCacheAndVuPins) {
  DeviceBench b(default_options(8));
  b.enumerate();
  const uint32_t st_off = card::offset(card::kControl, card::kWordStatus);
  EXPECT_EQ(b.driver.read32(st_off) >> card::kStTopShift, 0x80u) << "two VUs, no error";
  b.cache_status = 1;  // valid sweep running
  b.run(3);
  EXPECT_EQ(b.driver.read32(st_off) >> card::kStTopShift, 0x84u);
  b.cache_status = 2;  // fill error
  b.run(3);
  EXPECT_EQ(b.driver.read32(st_off) >> card::kStTopShift, 0x81u);
  b.cache_status = 4;  // parity error
  b.vu_err = true;
  b.run(3);
  EXPECT_EQ(b.driver.read32(st_off) >> card::kStTopShift, 0x8Au);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciDevice, ResetLeavesEveryBusAlone) {
  for (uint32_t seed : {31u, 32u, 33u}) {
    sim::RtlPciDevice d(sim::RtlPciDevice::Options{seed, "", true});
    const sim::PciDeviceOut o = d.out();
    EXPECT_EQ(o.bus.oe, 0) << "seed " << seed;
    EXPECT_TRUE(o.req_n);
    EXPECT_FALSE(o.ld_oe || o.cd_oe || o.cwr_valid || o.fill_valid || o.fill_done || o.fill_err || o.inta);
    EXPECT_EQ(o.wr_valid, 0);
    EXPECT_EQ(o.res_rd, 0);
    EXPECT_EQ(o.res_pop, 0);
  }
}

}  // namespace
}  // namespace rbcvr::test::pci_dev
