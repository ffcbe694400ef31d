// Clocks of the whole RTL card against the clocked system model
// (sim/hls/system_model.hpp) on the same frames. docs/rtl.md explains the
// relation asserted here:
//  - what both model the same way is equal: with one VU the request stream
//    is the unit's own, so fetches, hits and misses are equal exactly; a hit
//    is 2 clocks after acceptance in both, and a fill on an idle bus parked
//    on the card is 15 clocks in both;
//  - what only the RTL has is the host on the bus: rays and results go over
//    PCI (the model feeds the units' register ports directly) and share the
//    bus with the fills. So the RTL is never faster, and slower by no more
//    than the host's bus clocks plus two clocks of re-arbitration for each
//    host transaction; with two VUs for both cache controllers, the simple
//    one and hit-under-miss, each against the model's same kind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "host_sw/formats/vector_files.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "sim/hls/system_model.hpp"
#include "tables/weight_table.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

struct Compared {
  sim::SystemStats model;
  sim::RtlSystemStats rtl;
  uint64_t host_bus() const { return rtl.bus.ray_writes + rtl.bus.result_reads + rtl.bus.polls + rtl.bus.other; }
};

Compared compare(const std::string& name, int vus, bool hum) {
  const std::string dir = test::vectors_dir(name);
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  Compared c;
  auto cache = make_cache(CacheKind::kManhattan);
  sim::SystemConfig cfg;
  cfg.vus = vus;
  cfg.hit_under_miss = hum;
  std::vector<RayResult> model_results, rtl_results;
  c.model = sim::run_system(img, weight_table().data(), tv.frame, tv.rays, *cache, cfg, &model_results);
  sim::RtlSystemOptions opt;
  opt.card = sim::RtlCard::kK1;  // the model of the k+1 card (hls::Vu)
  opt.vus = vus;
  opt.hit_under_miss = hum;
  sim::RtlSystem sys(opt);
  sys.load_volume(img);
  c.rtl = sys.run_frame(weight_table().data(), tv.frame, tv.rays, rtl_results);
  EXPECT_EQ(rtl_results, model_results) << name;
  const sim::BusCycles& b = c.rtl.bus;
  std::printf("%-8s %d VU%s%s: model %7llu clocks, rtl %7llu (+%5.1f%%); fetches %llu/%llu hits %llu/%llu misses "
              "%llu/%llu; rtl bus: fills %llu rays %llu results %llu polls %llu other %llu idle %llu, %llu host txns; "
              "fill waits %llu, VU idle %llu %llu\n",
              name.c_str(), vus, vus > 1 ? "s" : " ", vus > 1 ? (hum ? " hum" : " simple") : "", static_cast<unsigned long long>(c.model.clocks),
              static_cast<unsigned long long>(c.rtl.clocks),
              100.0 * (double(c.rtl.clocks) / double(c.model.clocks) - 1.0),
              static_cast<unsigned long long>(c.model.fetches), static_cast<unsigned long long>(c.rtl.fetches),
              static_cast<unsigned long long>(c.model.hits), static_cast<unsigned long long>(c.rtl.hits),
              static_cast<unsigned long long>(c.model.misses), static_cast<unsigned long long>(c.rtl.misses),
              static_cast<unsigned long long>(b.fills), static_cast<unsigned long long>(b.ray_writes),
              static_cast<unsigned long long>(b.result_reads), static_cast<unsigned long long>(b.polls),
              static_cast<unsigned long long>(b.other), static_cast<unsigned long long>(b.idle),
              static_cast<unsigned long long>(c.rtl.host_transactions),
              static_cast<unsigned long long>(c.rtl.fill_wait_clocks),
              static_cast<unsigned long long>(c.rtl.vu_idle_clocks[0]),
              static_cast<unsigned long long>(c.rtl.vu_idle_clocks[1]));
  return c;
}

class RtlSystemTiming : public ::testing::TestWithParam<std::string> {};

TEST_P(RtlSystemTiming, OneVuAgainstTheSystemModel) {
  const Compared c = compare(GetParam(), 1, true);
  EXPECT_EQ(c.rtl.fetches, c.model.fetches);
  EXPECT_EQ(c.rtl.hits, c.model.hits);
  EXPECT_EQ(c.rtl.misses, c.model.misses);
  EXPECT_GE(c.rtl.clocks, c.model.clocks);
  EXPECT_LE(c.rtl.clocks, c.model.clocks + c.host_bus() + 2 * c.rtl.host_transactions);
}

TEST_P(RtlSystemTiming, TwoVusAgainstTheSystemModel) {
  for (bool hum : {false, true}) {
    const Compared c = compare(GetParam(), 2, hum);
    EXPECT_GE(c.rtl.clocks, c.model.clocks) << (hum ? "hit-under-miss" : "simple");
    EXPECT_LE(c.rtl.clocks, c.model.clocks + c.host_bus() + 2 * c.rtl.host_transactions)
        << (hum ? "hit-under-miss" : "simple");
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, RtlSystemTiming, ::testing::Values("surface", "mip", "mixed", "blend"));

}  // namespace

namespace {

// Clock for clock where both model the same thing: one VU's lookups follow
// each other by the answer's latency plus the clock the unit needs for its
// next request, 2 + 1 after a hit (the model's hit_clocks) and 15 + 1 after
// a miss on an idle bus parked on the card (the model's PciTiming, 450 ns).
TEST(RtlSystemTiming, HitAndMissLatenciesAreTheModels) {
  const std::string dir = test::vectors_dir("mip");
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  sim::RtlSystemOptions opt;
  opt.card = sim::RtlCard::kK1;  // the k+1 card's clocks, which the k1 system model has
  opt.vus = 1;
  opt.record_lookups = true;
  sim::RtlSystem sys(opt);
  sys.load_volume(img);
  std::vector<RayResult> got;
  sys.run_frame(weight_table().data(), tv.frame, tv.rays, got);
  const auto& l = sys.lookups();
  ASSERT_GT(l.size(), 10000u);
  const sim::SystemConfig model;
  const uint64_t after_hit = uint64_t(model.hit_clocks) + 1, after_miss = uint64_t(model.pci.fill_clocks()) + 1;
  std::map<uint64_t, size_t> hit_gaps, miss_gaps;
  for (size_t i = 0; i + 1 < l.size(); ++i) (l[i].hit ? hit_gaps : miss_gaps)[l[i + 1].clock - l[i].clock]++;
  auto mode = [](const std::map<uint64_t, size_t>& h) {
    return std::max_element(h.begin(), h.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
  };
  EXPECT_EQ(hit_gaps.begin()->first, after_hit) << "never faster than the model";
  EXPECT_EQ(mode(hit_gaps), after_hit);
  EXPECT_EQ(miss_gaps.begin()->first, after_miss);
  EXPECT_EQ(mode(miss_gaps), after_miss);
  size_t hits = 0, exact = 0, misses = 0, exact_misses = 0;
  for (auto& [gap, n] : hit_gaps) hits += n, exact += gap == after_hit ? n : 0;
  for (auto& [gap, n] : miss_gaps) misses += n, exact_misses += gap == after_miss ? n : 0;
  std::printf("after a hit: %zu of %zu lookups %llu clocks later; after a miss: %zu of %zu %llu clocks later\n", exact,
              hits, static_cast<unsigned long long>(after_hit), exact_misses, misses,
              static_cast<unsigned long long>(after_miss));
  std::printf("gaps after a miss (clocks: lookups):");
  for (auto& [gap, n] : miss_gaps)
    if (n * 50 > misses) std::printf(" %llu: %zu", static_cast<unsigned long long>(gap), n);
  std::printf("\n");
  // Longer gaps are a ray's end (the next ray's first request) or a fill
  // that waited for the bus: behind a host transaction, or for the grant
  // when the bus was not parked on the card (2 clocks more, REQ# to GNT#).
  EXPECT_GT(exact, hits * 8 / 10);
  EXPECT_GT(exact_misses, misses / 4);
}

}  // namespace
