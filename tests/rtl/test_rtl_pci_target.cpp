// The PCI unit as a target: enumeration through configuration space, burst
// writes onto the VU register port (per VU and broadcast), the compact ray
// window, Retry while a VU's shadow registers are busy, result bursts that
// pop, disconnects at window ends, write parity and PERR#, and what a ray
// costs on the bus. The monitor watches every clock of every test.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "sim/reg_driver.hpp"
#include "tests/rtl/test_rtl_pci_harness.hpp"

namespace rbcvr::test::pci_tb {
namespace {

BenchOptions default_options(uint32_t seed = 1) {
  BenchOptions o;
  o.seed = seed;
  o.image = pattern_image(4096, seed);
  o.mem.base = 0x00100000u;
  o.cpu.seed = seed;
  o.arb.seed = seed;
  return o;
}

#define EXPECT_MONITOR_CLEAN(b) EXPECT_TRUE((b).mon.clean()) << (b).mon.report()

// A ray with distinct values in every field, so a misplaced word shows.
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

// The register values a ray must leave in a VU: sim::ray_writes' words for
// the scalars and the SRAM entries 0..rmax (the others are never read).
std::map<uint8_t, uint32_t> expected_ray_registers(const RayParams& r, uint32_t tag, int rmax) {
  sim::RegWrite w[sim::kRayWrites];
  sim::ray_writes(r, tag, w);
  std::map<uint8_t, uint32_t> m;
  for (const sim::RegWrite& x : w) {
    const bool sram = x.addr >= 32;
    if (sram && (x.addr - 32) / 8 > rmax) continue;
    if (x.addr != kRegStart) m[x.addr] = x.data;  // START carries no value
  }
  return m;
}

TEST(RtlPciTarget, EnumeratesLikeACard) {
  PciBench b(default_options());
  const CardDriver::Enumeration e = b.enumerate(64);
  ASSERT_TRUE(e.found);
  EXPECT_EQ(e.vendor, card::kVendorId);
  EXPECT_EQ(e.device, card::kDeviceId);
  EXPECT_EQ(e.class_revision, card::kClassRevision);
  EXPECT_EQ(e.bar_size, card::kBarBytes);
  EXPECT_EQ(e.bar, PciBench::kBar);
  const uint32_t cmd = b.driver.config_read(card::kCfgCommand);
  EXPECT_EQ(cmd & 0xFFFFu, card::kCmdMemory | card::kCmdBusMaster | card::kCmdParityResponse);
  EXPECT_EQ(cmd & (3u << 25), card::kStDevselMedium);
  EXPECT_EQ(b.driver.config_read(card::kCfgMisc), 64u << 8);  // latency timer, header type 0
  EXPECT_EQ(b.driver.config_read(card::kCfgInterrupt) >> 8 & 0xFFu, card::kInterruptPinInta);  // interrupt pin: INTA#
  EXPECT_EQ(b.driver.config_read(5), 0u);  // BAR1: not implemented
  EXPECT_EQ(b.driver.config_read(20), 0u);
  // The byte enables count: a write of byte 0 only leaves the BAR's upper bits.
  b.driver.config_write(card::kCfgBar0, 0x12345678u, 0xE);
  EXPECT_EQ(b.driver.config_read(card::kCfgBar0), PciBench::kBar);
  // Function 1 and another device's IDSEL: nobody answers (master abort).
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kConfigRead;
  t.addr = config_address(0, 1, card::kCfgId);
  const size_t f1 = b.cpu.submit(t);
  t.addr = config_address(3, 0, card::kCfgId);
  const size_t d3 = b.cpu.submit(t);
  b.wait(d3);
  EXPECT_EQ(b.cpu.txn(f1).status, HostCpu::Status::kMasterAbort);
  EXPECT_EQ(b.cpu.txn(f1).data[0], 0xFFFFFFFFu);
  EXPECT_EQ(b.cpu.txn(d3).status, HostCpu::Status::kMasterAbort);
  // The memory space answers only once enabled.
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordId)), card::kIdWord);
  b.driver.config_write(card::kCfgCommand, 0, 0xC);
  HostCpu::Txn r;
  r.kind = HostCpu::Kind::kMemRead;
  r.addr = PciBench::kBar;
  const size_t off = b.cpu.submit(r);
  b.wait(off);
  EXPECT_EQ(b.cpu.txn(off).status, HostCpu::Status::kMasterAbort);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciTarget, BurstWritesReachTheRegisterPortInOrder) {
  PciBench b(default_options(2));
  b.enumerate();
  const std::vector<uint32_t> words = {0x11111111u, 0x22222222u, 0x33333333u, 0x44444444u, 0x55555555u};
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kMemWrite;
  t.addr = PciBench::kBar + card::offset(card::kRaw1, 0);
  t.data = words;
  b.wait(b.cpu.submit(t));
  t.addr = PciBench::kBar + card::offset(card::kBroadcast, 0);
  t.data = {0xA0u, 0xA1u, 0xA2u};
  b.wait(b.cpu.submit(t));
  b.run(8);
  const auto w0 = b.vu.writes_to(0), w1 = b.vu.writes_to(1);
  ASSERT_EQ(w1.size(), 8u);
  for (size_t i = 0; i < words.size(); ++i) {
    EXPECT_EQ(w1[i].addr, i);
    EXPECT_EQ(w1[i].data, words[i]);
    if (i) {
      EXPECT_EQ(w1[i].clock, w1[i - 1].clock + 1) << "one write a clock, as the burst came";
    }
  }
  ASSERT_EQ(w0.size(), 3u);  // the broadcast reached VU0 too, and nothing else did
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(w0[i].addr, i);
    EXPECT_EQ(w0[i].data, 0xA0u + i);
    EXPECT_EQ(w1[5 + i].addr, i);
    EXPECT_EQ(w1[5 + i].clock, w0[i].clock);
  }
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciTarget, ARayIsOneBurstAndLeavesTheRegistersOfRayWrites) {
  for (int rmax : {0, 3, 7}) {
    PciBench b(default_options(3 + uint32_t(rmax)));
    b.enumerate();
    const RayParams r = sample_ray(uint32_t(rmax));
    const size_t id = b.driver.send_ray(1, r, 77, rmax);
    b.wait(id);
    b.run(8);
    const HostCpu::Txn& t = b.cpu.txn(id);
    EXPECT_EQ(t.bus_transactions, 1);
    EXPECT_EQ(t.words(), size_t(5 * rmax + 9));
    const auto w = b.vu.writes_to(1);
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w.back().addr, kRegStart) << "START is the last write";
    std::map<uint8_t, uint32_t> got;
    for (const auto& x : w) {
      EXPECT_FALSE(got.count(x.addr)) << "register " << int(x.addr) << " written twice";
      got[x.addr] = x.data;
    }
    got.erase(uint8_t(kRegStart));
    EXPECT_EQ(got, expected_ray_registers(r, 77, rmax)) << "rmax " << rmax;
    EXPECT_TRUE(b.vu.writes_to(0).empty());
    EXPECT_MONITOR_CLEAN(b);
  }
}

// Each VU's register writes split into rays at START: the registers each ray
// left, in order.
std::vector<std::map<uint8_t, uint32_t>> rays_seen(const VuStandIn& vu, int u) {
  std::vector<std::map<uint8_t, uint32_t>> rays(1);
  for (const auto& w : vu.writes_to(u)) {
    if (w.addr == kRegStart) rays.emplace_back();
    else rays.back()[w.addr] = w.data;
  }
  rays.pop_back();  // after the last START
  return rays;
}

// Seeds 1..3 send the rays to the two VUs in turn (with master wait states
// for seed 3); seeds 4 and 5 send them all to one VU while the other one is
// free, so a Retry has to look at the addressed VU only.
TEST(RtlPciTarget, RetryWhileTheShadowIsBusyLosesAndRepeatsNothing) {
  for (uint32_t seed : {1u, 2u, 3u, 4u, 5u}) {
    BenchOptions o = default_options(seed);
    o.cpu.irdy_wait_percent = seed == 3 ? 30 : 0;
    o.cpu.max_irdy_wait = 3;
    PciBench b(o);
    b.enumerate();
    b.vu.busy_clocks = 60 + int(seed) * 7;  // the running ray keeps the shadow set busy
    const int rmax = 3, rays = 8;
    const int only = seed == 4 ? 0 : (seed == 5 ? 1 : -1);
    auto vu_of = [&](int k) { return only >= 0 ? only : k % 2; };
    std::vector<size_t> ids;
    for (int k = 0; k < rays; ++k) ids.push_back(b.driver.send_ray(vu_of(k), sample_ray(uint32_t(k)), uint32_t(k), rmax));
    b.wait(ids.back());
    b.run(8);
    int retries = 0;
    for (size_t id : ids) {
      EXPECT_EQ(b.cpu.txn(id).status, HostCpu::Status::kOk);
      retries += b.cpu.txn(id).retries;
    }
    EXPECT_GT(retries, 0) << "the test must make the unit retry";
    EXPECT_EQ(b.vu.lost_writes, 0u);
    EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordStatus)) & card::kStPortOverrun, 0u);
    for (int u = 0; u < 2; ++u) {
      std::vector<int> mine;
      for (int k = 0; k < rays; ++k)
        if (vu_of(k) == u) mine.push_back(k);
      const auto seen = rays_seen(b.vu, u);
      ASSERT_EQ(seen.size(), mine.size()) << "seed " << seed << " VU " << u;
      for (size_t j = 0; j < mine.size(); ++j) {
        const int k = mine[j];
        EXPECT_EQ(seen[j], expected_ray_registers(sample_ray(uint32_t(k)), uint32_t(k), rmax)) << "ray " << k;
      }
      // No register written twice within a ray: nothing repeated.
      size_t per_ray = 0;
      for (const auto& w : b.vu.writes_to(u)) per_ray += w.addr != kRegStart;
      EXPECT_EQ(per_ray, mine.size() * size_t(5 * (rmax + 1) + 6));
    }
    EXPECT_MONITOR_CLEAN(b);
  }
}

TEST(RtlPciTarget, ResultBurstsReadAndPop) {
  PciBench b(default_options(4));
  b.enumerate();
  RayResult r0;
  r0.acc[0] = 0xFFFFF;
  r0.acc[2] = 12345;
  r0.opaque = 200;
  r0.landed = 1;
  r0.count = {4095, 17, 3, 2, 1};
  RayResult r1 = r0;
  r1.acc[1] = 777;
  r1.opaque = 9;
  r1.landed = 0;
  b.vu.results[0].push_back(result_words(r0, 0xAAAA0001u));
  b.vu.results[1].push_back(result_words(r1, 0xBBBB0002u));
  b.vu.results[1].push_back(result_words(r0, 0xBBBB0003u));
  b.run(2);
  const size_t a = b.driver.read_result(0);
  const size_t c = b.driver.read_result(1);
  const size_t d = b.driver.read_result(1, 5);  // O, landed and counters only: pops too
  b.wait(d);
  RayResult want0 = r0, want1 = r1;
  want0.id = 0xAAAA0001u;
  want1.id = 0xBBBB0002u;
  EXPECT_EQ(b.driver.result(a), want0);
  EXPECT_EQ(b.driver.result(c), want1);
  EXPECT_EQ(b.cpu.txn(a).bus_transactions, 1);
  EXPECT_EQ(b.driver.result(d).opaque, r0.opaque);
  EXPECT_EQ(b.driver.result(d).count, r0.count);
  b.run(4);
  EXPECT_EQ(b.vu.pops[0], 1u);
  EXPECT_EQ(b.vu.pops[1], 2u);
  EXPECT_EQ(b.vu.bad_pops, 0u);
  // With no result there is nothing to read: Retry until one comes.
  const size_t e = b.driver.read_result(0);
  b.run(300);
  EXPECT_FALSE(b.cpu.txn(e).done());
  EXPECT_GT(b.cpu.txn(e).retries, 0);
  b.vu.results[0].push_back(result_words(r1, 5));
  b.wait(e);
  EXPECT_EQ(b.driver.result(e).acc[1], 777u);
  b.run(4);
  EXPECT_EQ(b.vu.pops[0], 2u);
  // A read that stops before word 7 does not pop, not even one ending on
  // word 6; word 7 alone does.
  b.vu.results[0].push_back(result_words(r0, 6));
  b.run(2);
  EXPECT_EQ(b.driver.read32(card::offset(card::kResult0, 0)), 6u);
  HostCpu::Txn upto6;
  upto6.kind = HostCpu::Kind::kMemRead;
  upto6.addr = PciBench::kBar + card::offset(card::kResult0, 0);
  upto6.count = 7;
  const size_t g = b.cpu.submit(upto6);
  b.wait(g);
  EXPECT_EQ(b.cpu.txn(g).data[6], result_words(r0, 6)[6]);
  b.run(4);
  EXPECT_EQ(b.vu.pops[0], 2u);
  EXPECT_EQ(b.vu.results[0].size(), 1u);
  EXPECT_EQ(b.driver.read32(card::offset(card::kResult0, 7)), result_words(r0, 6)[7]);
  b.run(4);
  EXPECT_EQ(b.vu.pops[0], 3u);
  EXPECT_TRUE(b.vu.results[0].empty());
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciTarget, StatusAndControl) {
  PciBench b(default_options(5));
  b.enumerate();
  b.top_status = 0x5A;
  b.vu.idle = 2;
  b.run(2);
  uint32_t st = b.driver.read32(card::offset(card::kControl, card::kWordStatus));
  EXPECT_EQ(st & 3u, 2u);
  EXPECT_EQ(st & (card::st_shadow_free(0) | card::st_shadow_free(1)), card::st_shadow_free(0) | card::st_shadow_free(1));
  EXPECT_EQ(st & (card::st_result_valid(0) | card::st_result_valid(1)), 0u);
  EXPECT_EQ(st >> card::kStTopShift, 0x5Au);
  b.vu.results[1].push_back({});
  b.vu.busy_clocks = 1000;
  b.wait(b.driver.send_ray(0, sample_ray(1), 1, 3));
  st = b.driver.read32(card::offset(card::kControl, card::kWordStatus));
  EXPECT_EQ(st & card::st_result_valid(1), card::st_result_valid(1));
  EXPECT_EQ(st & card::st_shadow_free(0), 0u) << "VU0's shadow set is busy after its START";
  // MDRP and the cache invalidate pulse.
  int pulses = 0, clears = 0;
  uint32_t mdrp = 0;
  b.observe = [&](const Signals&, const sim::PciUnitOut& o) {
    pulses += o.cache_invalidate;
    clears += o.err_clear;
    mdrp = o.mdrp;
  };
  b.driver.write32(card::offset(card::kControl, card::kWordMdrp), 0x1FFFFFu | 0xFF000000u);
  b.driver.write32(card::offset(card::kControl, card::kWordControl), card::kCtlInvalidate);
  b.run(3);
  EXPECT_EQ(pulses, 1);
  EXPECT_EQ(clears, 0) << "bit 0 alone does not clear the sticky bits";
  b.driver.write32(card::offset(card::kControl, card::kWordControl), card::kCtlClearErrors);
  b.run(3);
  EXPECT_EQ(pulses, 1);
  EXPECT_EQ(clears, 1) << "bit 1: one err_clear pulse for the cache controller";
  EXPECT_EQ(mdrp, 0x1FFFFFu);
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordMdrp)), 0x1FFFFFu);
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordId)), card::kIdWord);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciTarget, BurstsDisconnectAtWindowEnds) {
  PciBench b(default_options(6));
  b.enumerate();
  // A burst over the whole ray window and beyond: disconnected at its last
  // word, the host goes on in a new transaction; words past the window do
  // not reach a VU.
  std::vector<uint32_t> words(50);
  for (size_t i = 0; i < words.size(); ++i) words[i] = uint32_t(i) * 3 + 1;
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kMemWrite;
  t.addr = PciBench::kBar + card::offset(card::kRay0, 0);
  t.data = words;
  const size_t id = b.cpu.submit(t);
  b.wait(id);
  EXPECT_EQ(b.cpu.txn(id).status, HostCpu::Status::kOk);
  EXPECT_EQ(b.cpu.txn(id).disconnects, 1);
  EXPECT_EQ(b.cpu.txn(id).bus_transactions, 2);
  b.run(8);
  EXPECT_EQ(b.vu.writes_to(0).size(), size_t(card::kRayWords) + 3) << "44 words, the tail's 3 more";
  // Per-frame registers 0..7 and per-ray 8.. are separate windows in a raw
  // region: a burst across them is split, so the retry check sees the second part.
  t.addr = PciBench::kBar + card::offset(card::kRaw1, 5);
  t.data = {1, 2, 3, 4, 5};
  const size_t id2 = b.cpu.submit(t);
  b.wait(id2);
  EXPECT_EQ(b.cpu.txn(id2).bus_transactions, 2);
  // A result window read past word 7 is split too (and pops once).
  b.vu.results[0].push_back({10, 11, 12, 13, 14, 15, 16, 17});
  b.run(2);
  HostCpu::Txn r;
  r.kind = HostCpu::Kind::kMemRead;
  r.addr = PciBench::kBar + card::offset(card::kResult0, 6);
  r.count = 4;
  const size_t id3 = b.cpu.submit(r);
  b.wait(id3);
  EXPECT_EQ(b.cpu.txn(id3).data[0], 16u);
  EXPECT_EQ(b.cpu.txn(id3).data[1], 17u);
  EXPECT_EQ(b.cpu.txn(id3).data[2], 0u);
  EXPECT_EQ(b.cpu.txn(id3).bus_transactions, 2);
  b.run(4);
  EXPECT_EQ(b.vu.pops[0], 1u);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciTarget, WriteParityErrorsAssertPerr) {
  for (bool per : {true, false}) {
    PciBench b(default_options(7));
    b.enumerate();
    if (!per) b.driver.config_write(card::kCfgCommand, card::kCmdMemory | card::kCmdBusMaster, 0xC);
    HostCpu::Txn t;
    t.kind = HostCpu::Kind::kMemWrite;
    t.addr = PciBench::kBar + card::offset(card::kRaw0, 0);
    t.data = {1, 2, 3, 4, 5};
    t.bad_parity_phase = 2;
    uint64_t perr_clock = 0, bad_phase_clock = 0;
    int phases = 0;
    b.observe = [&](const Signals& s, const sim::PciUnitOut& o) {
      if (!s.irdy_n && !s.trdy_n && s.driver[kFrame] != b.card_id && ++phases == 3) bad_phase_clock = b.clock;
      if (o.bus.drives(kPerr) && !o.bus.perr_n) perr_clock = b.clock;
    };
    const size_t id = b.cpu.submit(t);
    b.wait(id);
    b.run(6);
    b.observe = nullptr;
    if (per) {
      EXPECT_EQ(perr_clock, bad_phase_clock + 2) << "PERR# two clocks after the data phase";
      EXPECT_GT(b.cpu.txn(id).perr_seen, 0);
    } else {
      EXPECT_EQ(perr_clock, 0u) << "no PERR# without Parity Error Response";
    }
    ASSERT_EQ(b.mon.violations().size(), 1u) << b.mon.report();
    EXPECT_EQ(b.mon.violations()[0].rule, Monitor::Rule::kParity);
    const uint32_t st = b.driver.config_read(card::kCfgCommand);
    EXPECT_TRUE(st & card::kStDetectedParity);
    EXPECT_FALSE(st & card::kStMasterDataParity);
    EXPECT_TRUE(b.driver.read32(card::offset(card::kControl, card::kWordStatus)) & card::kStParity);
    // RW1C.
    b.driver.config_write(card::kCfgCommand, card::kStDetectedParity, 0x3);
    EXPECT_FALSE(b.driver.config_read(card::kCfgCommand) & card::kStDetectedParity);
    // The data still went in (PCI: the target completes the write).
    EXPECT_EQ(b.vu.writes_to(0).size(), 5u);
    // The unit's own read data carries good parity (the host checks it).
    b.vu.results[0].push_back({1, 2, 3, 4, 5, 6, 7, 8});
    b.run(2);
    const size_t rd = b.driver.read_result(0);
    b.wait(rd);
    EXPECT_EQ(b.cpu.txn(rd).parity_errors, 0);
    EXPECT_EQ(b.mon.violations().size(), 1u);
  }
}

// The bus clocks a ray costs the host: its write burst and its result read,
// each from the address phase to the turnaround clock after it.
TEST(RtlPciTarget, BusClocksPerRay) {
  PciBench b(default_options(8));
  b.enumerate();
  FrameParams f;
  f.base = 0x00100000u;
  b.wait(b.driver.send_frame(f));
  const int rays = 16;
  for (int rmax : {3, 7}) {
    const uint64_t before = b.mon.stats().agent[size_t(b.cpu_id)].owned_clocks;
    const uint64_t clock0 = b.clock;
    size_t last = 0;
    for (int k = 0; k < rays; ++k) {
      b.vu.results[k % 2].push_back(result_words(RayResult{}, uint32_t(k)));
      b.driver.send_ray(k % 2, sample_ray(uint32_t(k)), uint32_t(k), rmax);
      last = b.driver.read_result(k % 2, 1);  // A[0..3], O, landed, counters: words 1..7
    }
    b.wait(last);
    const double per_ray = double(b.mon.stats().agent[size_t(b.cpu_id)].owned_clocks - before) / rays;
    const double wall = double(b.clock - clock0) / rays;
    std::printf("rmax %d: %.1f bus clocks a ray (write %u + read 7 data phases), %.1f clocks a ray wall\n", rmax,
                per_ray, card::ray_words(rmax), wall);
    // Each burst: address phase, its data phases, the turnaround clock; the
    // unit's medium DEVSEL# adds one clock before the first data phase.
    EXPECT_EQ(per_ray, double(card::ray_words(rmax) + 3 + 7 + 3));
  }
  EXPECT_MONITOR_CLEAN(b);
}

// Rays back to back to the two VUs: the second burst's first data phase
// comes while the first ray's tail is still on the register port, and
// needs no wait state for it.
TEST(RtlPciTarget, BackToBackRaysNeedNoWaitState) {
  BenchOptions o = default_options(9);
  o.arb.park = true;  // the host keeps the bus: bursts follow each other at once
  o.arb.park_agent = 0;
  PciBench b(o);
  b.enumerate();
  b.run(4);
  const uint64_t before = b.mon.stats().agent[size_t(b.cpu_id)].owned_clocks;
  int waits = 0;
  b.observe = [&](const Signals& s, const sim::PciUnitOut&) {
    if (!s.devsel_n && s.trdy_n && s.stop_n && !s.irdy_n) ++waits;  // the unit holding TRDY# back
  };
  size_t last = 0;
  for (int k = 0; k < 6; ++k) last = b.driver.send_ray(k % 2, sample_ray(uint32_t(k)), uint32_t(k), 3);
  b.wait(last);
  b.run(8);
  EXPECT_EQ(waits, 0);
  EXPECT_EQ(b.mon.stats().agent[size_t(b.cpu_id)].owned_clocks - before, 6u * (card::ray_words(3) + 3));
  EXPECT_EQ(b.vu.starts[0] + b.vu.starts[1], 6u);
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordStatus)) & card::kStPortOverrun, 0u);
  EXPECT_MONITOR_CLEAN(b);
}

TEST(RtlPciTarget, ResetLeavesTheBusAlone) {
  for (uint32_t seed : {11u, 12u, 13u}) {
    sim::RtlPciUnit u(sim::RtlPciUnit::Options{seed, "", true});
    const sim::PciUnitOut o = u.out();
    EXPECT_EQ(o.bus.oe, 0) << "seed " << seed;
    EXPECT_TRUE(o.req_n);
    EXPECT_EQ(o.vu_wr_valid, 0);
    EXPECT_EQ(o.vu_res_pop, 0);
    EXPECT_FALSE(o.fill_valid || o.fill_done || o.fill_err || o.cache_invalidate);
  }
  // Without reset the random power-up state shows (the randomization is real).
  int differ = 0;
  for (uint32_t seed : {21u, 22u, 23u, 24u}) {
    sim::RtlPciUnit u(sim::RtlPciUnit::Options{seed, "", false});
    differ += u.out().mdrp != 0;
  }
  EXPECT_GT(differ, 0);
}

// INTA#: the header says INTA#, INTMASK selects the conditions, the level
// follows them a clock later, command bit 10 masks the pin but not status
// bit 3.
TEST(RtlPciTarget, InterruptFollowsTheMaskedConditions) {
  PciBench b(default_options(9));
  const auto e = b.enumerate();
  EXPECT_EQ(e.interrupt_pin, card::kInterruptPinInta);
  bool inta = false;
  b.observe = [&](const Signals&, const sim::PciUnitOut& o) { inta = o.inta; };
  b.run(4);
  EXPECT_FALSE(inta) << "INTMASK is 0 after reset: no interrupt although both shadow sets are free";
  EXPECT_EQ(b.driver.read32(card::offset(card::kControl, card::kWordIntMask)), 0u);

  // A free shadow set interrupts once its bit is set; a ray makes it busy.
  b.vu.busy_clocks = 400;
  b.wait(b.driver.set_interrupt_mask(card::int_shadow_free(0)));
  b.run(3);
  EXPECT_TRUE(inta);
  EXPECT_TRUE(b.driver.config_read(card::kCfgCommand) & card::kStInterrupt);
  b.wait(b.driver.send_ray(0, sample_ray(1), 1, 3));
  b.run(3);
  EXPECT_FALSE(inta) << "VU0's shadow set is busy after its START";

  // A result interrupts until the host's read pops it.
  b.wait(b.driver.set_interrupt_mask(card::int_result(1)));
  b.run(3);
  EXPECT_FALSE(inta);
  b.vu.results[1].push_back({1, 2, 3, 4, 5, 6, 7, 8});
  b.run(3);
  EXPECT_TRUE(inta);
  const size_t r = b.driver.read_result(1, 0);
  b.wait(r);
  b.run(3);
  EXPECT_FALSE(inta) << "the pop ends the condition";
  EXPECT_EQ(b.driver.result(r).id, 1u);

  // Interrupt disable (command bit 10) releases the pin; status bit 3 still says it.
  b.vu.results[1].push_back({9, 2, 3, 4, 5, 6, 7, 8});
  b.run(3);
  EXPECT_TRUE(inta);
  const uint32_t cmd = card::kCmdMemory | card::kCmdBusMaster | card::kCmdParityResponse;
  b.driver.config_write(card::kCfgCommand, cmd | card::kCmdInterruptDisable, 0xC);
  b.run(2);
  EXPECT_FALSE(inta);
  EXPECT_TRUE(b.driver.config_read(card::kCfgCommand) & card::kStInterrupt);
  b.driver.config_write(card::kCfgCommand, cmd, 0xC);
  b.run(2);
  EXPECT_TRUE(inta);
  b.wait(b.driver.read_result(1, 0));

  // An error outside the unit interrupts with bit 4 only.
  b.top_error = true;
  b.run(3);
  EXPECT_FALSE(inta);
  b.wait(b.driver.set_interrupt_mask(card::kIntError));
  b.run(3);
  EXPECT_TRUE(inta);
  b.top_error = false;
  b.run(3);
  EXPECT_FALSE(inta);
  EXPECT_MONITOR_CLEAN(b);
}

}  // namespace
}  // namespace rbcvr::test::pci_tb
