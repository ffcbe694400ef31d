// The Table 1 driver (table1.hpp) on a small synthetic head-like scene: the
// structure of the result, the relations the model must keep between cache
// organisations, VU counts and views, and the JSON / Markdown outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iterator>

#include <nlohmann/json.hpp>

#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "tests/support.hpp"
#include "host_sw/perf/table1.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "host_sw/perf/timing_model.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

// A shell (skin) around a ball (brain), as a thresholded surface sees a head.
RbcImage shell_scene(int n) {
  ShadedScene s{Volume8(n, n, n), Volume8(n, n, n)};
  test::for_each_voxel_radius(n, (n - 1) / 2.0, [&](int x, int y, int z, double r) {
    if (r < 0.42 * n && r > 0.36 * n) s.intensity(x, y, z) = uint8_t(120 + (x * 7 + y * 3) % 100);
    if (r < 0.25 * n) {
      s.intensity(x, y, z) = 90;
      s.material(x, y, z) = 1;
    }
  });
  return encode_rbc(s, 3);
}

Table1Settings small_settings() {
  Table1Settings s;
  s.rays.width = s.rays.height = 64;
  s.sweep_steps = 4;
  s.threads = 2;
  return s;
}

}  // namespace

TEST(Table1, ViewsAndRelations) {
  const RbcImage img = shell_scene(48);
  const Table1Result t = run_table1(img, weight_table().data(), "synthetic shell", small_settings());
  ASSERT_EQ(t.rows.size(), 2u);
  ASSERT_EQ(t.sweep.size(), 4u);
  for (const auto* list : {&t.rows, &t.sweep})
    for (const ViewResult& v : *list) {
      ASSERT_EQ(v.caches.size(), std::size(kAllCacheKinds)) << v.name;
      EXPECT_GT(v.rays, 0u) << v.name;
      EXPECT_GT(v.counts.raypoints, v.rays / 2) << v.name;
      EXPECT_EQ(v.counts.raypoints, v.counts.empty + v.counts.discarded + v.counts.below + v.counts.full);
      for (const CacheResult& c : v.caches) {
        // The raypoints are the golden model's; only memory times differ.
        EXPECT_EQ(c.one_vu.counts.raypoints, v.counts.raypoints);
        EXPECT_EQ(c.one_vu.counts.hits + c.one_vu.counts.misses, v.counts.raypoints);
        EXPECT_DOUBLE_EQ(c.one_vu.ns, one_vu_ns(c.one_vu.counts));
        EXPECT_LT(c.two_vu.ns, c.one_vu.ns) << v.name << " " << cache_kind_name(c.kind);
        EXPECT_GE(c.two_vu.ns, c.two_vu.pci_bound_ns);
        EXPECT_GE(c.warm_hit_ratio, c.one_vu.counts.hit_ratio() - 1e-12);
      }
      EXPECT_EQ(v.cache(CacheKind::kNone).one_vu.counts.hits, 0u);
      EXPECT_GT(v.cache(CacheKind::kManhattan).one_vu.counts.hit_ratio(), 0.1) << v.name;
    }
  for (const ViewResult& v : t.rows) EXPECT_GT(v.cache(CacheKind::kManhattan).one_vu.counts.hit_ratio(), 0.4);
  // Magnifying packs rays closer per block: the Manhattan cache hits more.
  EXPECT_GT(t.rows[1].cache(CacheKind::kManhattan).one_vu.counts.hit_ratio(),
            t.rows[0].cache(CacheKind::kManhattan).one_vu.counts.hit_ratio());
  // The walk-through end of the sweep hits more than its far end.
  EXPECT_GT(t.sweep.back().cache(CacheKind::kManhattan).one_vu.counts.hit_ratio(),
            t.sweep.front().cache(CacheKind::kManhattan).one_vu.counts.hit_ratio());
}

// The issue order changes no ray, only which blocks the cache still holds:
// along a Hilbert curve every ray's successor is its neighbour, so the
// Manhattan cache (one block per distance) hits more, with one VU and with two
// taking rays in turn (docs/rtl.md: the figure 14a frame's 2x).
TEST(Table1, HilbertOrderHitsMoreThanScreenBlocks) {
  const RbcImage img = shell_scene(48);
  RaySettings rs;
  rs.width = rs.height = 64;
  FrameRays blocks = setup_rays(far_view(48, 48, 48), 48, 48, 48, rs);
  rs.order = RayOrder::kHilbert;
  FrameRays hilbert = setup_rays(far_view(48, 48, 48), 48, 48, 48, rs);
  for (FrameRays* f : {&blocks, &hilbert}) {
    f->frame.threshold = kSurfaceThreshold;
    f->frame.landing_run = kSurfaceLandingRun;
    for (auto& m : f->frame.materials) m = kOpaque;
  }
  const FrameTrace tb = trace_frame(img, weight_table().data(), blocks.frame, blocks.rays, 1);
  const FrameTrace th = trace_frame(img, weight_table().data(), hilbert.frame, hilbert.rays, 1);
  for (const int vus : {1, 2}) {
    auto cb = make_cache(CacheKind::kManhattan), ch = make_cache(CacheKind::kManhattan);
    const FrameTiming b = simulate_frame(tb, *cb, vus), h = simulate_frame(th, *ch, vus);
    EXPECT_EQ(h.counts.raypoints, b.counts.raypoints);
    EXPECT_GT(h.counts.hit_ratio(), b.counts.hit_ratio() + 0.02) << vus << " VUs";
    EXPECT_LT(h.ns, b.ns) << vus << " VUs";
  }
}

TEST(Table1, SweepMovesFromFarToInside) {
  const auto views = sweep_views(40, 50, 30, 5);
  ASSERT_EQ(views.size(), 5u);
  const Camera far = far_view(40, 50, 30);
  EXPECT_GT(views.front().eye.y, far.eye.y);  // starts beyond the far view
  const glm::dvec3 c = far.target;
  EXPECT_NEAR(views.back().eye.y, c.y, 1e-9);  // ends at the centre, looking the same way
  for (size_t i = 1; i < views.size(); ++i) EXPECT_LT(views[i].eye.y, views[i - 1].eye.y);
  EXPECT_LT(magnified_view(40, 50, 30).fov_deg, far.fov_deg);
  EXPECT_THROW(sweep_views(40, 50, 30, 1), Error);
}

TEST(Table1, WritesJsonAndMarkdown) {
  const RbcImage img = shell_scene(24);
  Table1Settings s = small_settings();
  s.rays.width = s.rays.height = 32;
  s.sweep_steps = 2;
  const Table1Result t = run_table1(img, weight_table().data(), "synthetic shell", s);
  const auto j = nlohmann::json::parse(table1_json(t));
  ASSERT_EQ(j["paper"].size(), 2u);
  EXPECT_EQ(j["paper"][0]["misses"], 580276);
  EXPECT_EQ(j["paper"][1]["raypoints"], 775312);
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][0]["raypoints"], t.rows[0].counts.raypoints);
  EXPECT_EQ(j["rows"][1]["caches"]["manhattan"]["one_vu"]["misses"],
            t.rows[1].cache(CacheKind::kManhattan).one_vu.counts.misses);
  EXPECT_EQ(j["sweep"].size(), 2u);
  EXPECT_EQ(j["settings"]["step"], 0.95);
  const std::string md = table1_markdown(t);
  EXPECT_NE(md.find("paper Figure 14a"), std::string::npos);
  EXPECT_NE(md.find("1,058,672"), std::string::npos);
  EXPECT_NE(md.find("| far (Figure 14a) | manhattan |"), std::string::npos);
  EXPECT_NE(md.find("walk-through"), std::string::npos);
}

TEST(Table1, Ch2ManhattanBeatsAddressMapping) {
  // The paper's claim for its cache on a real head: at the far and the
  // magnified view the Manhattan index hits far more often than the address
  // index of the same capacity, and magnifying raises the hit ratio.
  const std::string ch2 = test::ch2_path();
  if (ch2.empty()) GTEST_SKIP() << "mricron's ch2.nii.gz is not installed";
  PreprocessOptions po;
  po.threads = 2;
  const RbcImage img = encode_rbc(preprocess(ch2, po).scene, 3);
  Table1Settings s;
  s.threads = 2;  // the paper's 256x256 rays: hit ratios depend on the ray density
  for (int row = 0; row < 2; ++row) {
    const Camera cam = row == 0 ? far_view(img.nx, img.ny, img.nz) : magnified_view(img.nx, img.ny, img.nz);
    const ViewResult v = measure_view(img, weight_table().data(), "ch2", cam, s);
    const double m = v.cache(CacheKind::kManhattan).one_vu.counts.hit_ratio();
    const double a = v.cache(CacheKind::kDirectAddress).one_vu.counts.hit_ratio();
    EXPECT_GT(m, a + 0.1) << (row ? "magnified" : "far");
    EXPECT_GT(m, row == 0 ? 0.4 : 0.7);
    EXPECT_GE(v.cache(CacheKind::kLru).one_vu.counts.hit_ratio(), m);
    // Most of a thresholded head's raypoints are in empty space (the paper: 76% and 53%).
    EXPECT_GT(double(v.counts.empty), 0.4 * double(v.counts.raypoints));
  }
}

TEST(Table1, CommandWritesJsonAndMarkdown) {
  const std::string dir = test::temp_dir("table1_cli");
  const std::string prefix = dir + "/t1";
  std::string log;
  ASSERT_EQ(test::run_command(std::string(RBCVR_CLI) + " table1 " + test::data_path("vectors/scene.rbc") +
                                  " --size 32 --sweep 2 --threads 2 -o " + prefix,
                              &log),
            0)
      << log;
  EXPECT_NE(log.find("| paper Figure 14b |"), std::string::npos) << log;
  const auto j = nlohmann::json::parse(read_file(prefix + ".json"));
  EXPECT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["settings"]["width"], 32);
  EXPECT_FALSE(read_file(prefix + ".md").empty());
  // A bad option fails before any work, naming itself, and writes nothing.
  ASSERT_EQ(test::run_command(std::string(RBCVR_CLI) + " table1 " + test::data_path("vectors/scene.rbc") +
                                  " --threshold 300 -o " + dir + "/bad",
                              &log),
            1);
  EXPECT_NE(log.find("--threshold: Value 300 not in range 0 to 255"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.json"));
}
