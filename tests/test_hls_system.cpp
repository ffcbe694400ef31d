// The clocked system (hls/vu_system): one or two units behind the arbiter, the
// cache controller and the PCI line fill. Results stay bit-exact with golden
// whatever the timing; clock counts follow the documented latencies.
#include <gtest/gtest.h>

#include "host_sw/perf/cache_model.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "tests/support.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "sim/hls/system_model.hpp"
#include "sim/reg_driver.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

// Trivial caches for timing checks (not the project's cache organisations).
class AlwaysHit : public BlockCache {
 public:
  bool access(const BlockCoord&) override { return true; }
  void invalidate() override {}
  void begin_frame(const FrameParams&) override {}
  std::string name() const override { return "always-hit"; }
};
class AlwaysMiss : public AlwaysHit {
 public:
  bool access(const BlockCoord&) override { return false; }
};

struct Loaded {
  TestVectors tv;
  RbcImage img;
};
Loaded load(const std::string& frame) {
  Loaded l;
  const std::string dir = test::vectors_dir(frame);
  l.tv = read_vectors(dir);
  l.img = read_rbc(resolve_rbc_path(dir, l.tv));
  return l;
}

TEST(HlsSystem, ResultsMatchGoldenForEveryConfiguration) {
  for (const std::string frame : {"surface", "mip", "mixed", "blend"}) {
    const Loaded l = load(frame);
    for (int vus = 1; vus <= 2; ++vus) {
      for (bool hum : {false, true}) {
        auto cache = make_cache(CacheKind::kManhattan);
        cache->invalidate();
        sim::SystemConfig cfg;
        cfg.vus = vus;
        cfg.hit_under_miss = hum;
        std::vector<RayResult> got;
        const sim::SystemStats st = sim::run_system(l.img, weight_table().data(), l.tv.frame, l.tv.rays, *cache, cfg, &got);
        EXPECT_FALSE(st.errors);
        EXPECT_EQ(pack_results(got), read_file(test::vectors_dir(frame) + "/results.bin")) << frame << " vus " << vus;
        uint64_t visited = 0;
        for (size_t i = 0; i < got.size(); ++i) {
          const RayResult want = golden_ray(l.img, weight_table().data(), l.tv.frame, l.tv.rays[i]);
          EXPECT_EQ(got[i], want) << frame << " ray " << i;
          visited += want.count.visited;
        }
        EXPECT_EQ(st.raypoints, visited);
        EXPECT_EQ(st.hits + st.misses, st.fetches);
        EXPECT_GE(st.fetches, visited);  // plus fetches squashed past a landing run
        EXPECT_EQ(st.bus_clocks, st.misses * uint64_t(cfg.pci.fill_clocks()));
      }
    }
  }
}

TEST(HlsSystem, OneUnitPaysLatencyPlusOnePerRaypoint) {
  const Loaded l = load("mip");
  sim::SystemConfig cfg;
  cfg.vus = 1;
  AlwaysHit hit;
  AlwaysMiss miss;
  const sim::SystemStats h = sim::run_system(l.img, weight_table().data(), l.tv.frame, l.tv.rays, hit, cfg);
  const sim::SystemStats m = sim::run_system(l.img, weight_table().data(), l.tv.frame, l.tv.rays, miss, cfg);
  EXPECT_EQ(cfg.pci.fill_clocks(), 15);  // 450 ns
  ASSERT_EQ(h.fetches, m.fetches);
  const uint64_t rays = l.tv.rays.size();
  // Per fetch: the latency and one clock to present the next request; per ray
  // at most the 47 register writes of its setup (overlapped with the previous
  // ray, so they only show on rays shorter than their setup) and the drain.
  const uint64_t per_ray = sim::kRayWrites + 10;
  EXPECT_GE(h.clocks, h.fetches * 3);
  EXPECT_LE(h.clocks, h.fetches * 3 + rays * per_ray);
  EXPECT_GE(m.clocks, m.fetches * 16);
  EXPECT_LE(m.clocks, m.fetches * 16 + rays * per_ray);
  EXPECT_EQ(m.hits, 0u);
  EXPECT_EQ(h.misses, 0u);
}

TEST(HlsSystem, TwoUnitsAreFasterThanOne) {
  for (const std::string frame : {"surface", "mip", "mixed", "blend"}) {
    const Loaded l = load(frame);
    uint64_t clocks[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      auto cache = make_cache(CacheKind::kManhattan);
      cache->invalidate();
      sim::SystemConfig cfg;
      cfg.vus = k == 0 ? 1 : 2;
      cfg.hit_under_miss = k == 2;
      clocks[k] = sim::run_system(l.img, weight_table().data(), l.tv.frame, l.tv.rays, *cache, cfg).clocks;
    }
    EXPECT_LT(clocks[1], clocks[0]) << frame;
    EXPECT_LE(clocks[2], clocks[1]) << frame;
  }
}

}  // namespace
