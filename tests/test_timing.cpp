// The transaction-level timing model (timing_model.hpp): the paper's own
// Table 1 counts, hand-made traces with known schedules, and the relations
// between one VU, two VUs and the PCI bound on a traced frame.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sw/perf/cache_model.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/perf/table1.hpp"
#include "host_sw/perf/timing_model.hpp"
#include "tables/weight_table.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

FrameTrace hand_trace(const std::vector<std::vector<uint32_t>>& rays) {
  FrameTrace t;
  for (const auto& r : rays) {
    t.ray_begin.push_back(uint32_t(t.points.size()));
    t.points.insert(t.points.end(), r.begin(), r.end());
  }
  t.ray_begin.push_back(uint32_t(t.points.size()));
  return t;
}

uint32_t pt(uint32_t x, uint32_t y, uint32_t z, RaypointClass c) { return pack_point({x, y, z}, c); }

}  // namespace

// The paper's own counts (table1.hpp kPaperTable1), non-empty raypoints at 360 ns.
static FrameCounts paper_counts(const PaperRow& row) {
  FrameCounts c;
  c.raypoints = row.raypoints;
  c.empty = row.empty;
  c.below = row.raypoints - row.empty;
  c.misses = row.misses;
  c.hits = row.hits;
  return c;
}

TEST(TimingModel, PaperTable1CountsGiveDesignTimes) {
  // docs/design.md section 10: 575 ms and 331 ms against the paper's 568 and 332.
  const FrameCounts a = paper_counts(kPaperTable1[0]);
  ASSERT_EQ(a.raypoints, 1058672u);
  ASSERT_EQ(a.hits + a.misses, a.raypoints);
  EXPECT_EQ(std::lround(one_vu_ns(a) / 1e6), 575);
  EXPECT_NEAR(a.hit_ratio(), 0.452, 0.0005);

  const FrameCounts b = paper_counts(kPaperTable1[1]);
  ASSERT_EQ(b.raypoints, 775312u);
  ASSERT_EQ(b.hits + b.misses, b.raypoints);
  EXPECT_EQ(std::lround(one_vu_ns(b) / 1e6), 331);
  EXPECT_NEAR(b.hit_ratio(), 0.819, 0.0005);
  EXPECT_NEAR(pci_bound_ns(b), 140417 * 450.0, 1e-6);
}

TEST(TimingModel, PacksPoints) {
  const uint32_t p = pt(127, 3, 99, RaypointClass::kBelow);
  EXPECT_EQ(point_block(p).x, 127u);
  EXPECT_EQ(point_block(p).y, 3u);
  EXPECT_EQ(point_block(p).z, 99u);
  EXPECT_EQ(point_class(p), RaypointClass::kBelow);
}

TEST(TimingModel, OneVuAddsMemoryAndProcessing) {
  // Ray 0: miss+empty, hit+full; ray 1: miss+below, hit+discarded.
  const FrameTrace t = hand_trace({{pt(1, 1, 1, RaypointClass::kEmpty), pt(1, 1, 1, RaypointClass::kFull)},
                                   {pt(2, 1, 1, RaypointClass::kBelow), pt(2, 1, 1, RaypointClass::kDiscarded)}});
  auto cache = make_cache(CacheKind::kManhattan);
  const FrameTiming r = simulate_frame(t, *cache, 1);
  EXPECT_EQ(r.counts.hits, 2u);
  EXPECT_EQ(r.counts.misses, 2u);
  EXPECT_EQ(r.counts.raypoints, 4u);
  EXPECT_DOUBLE_EQ(r.ns, (450 + 240) + (60 + 480) + (450 + 360) + (60 + 240));
  EXPECT_DOUBLE_EQ(r.ns, one_vu_ns(r.counts));
  EXPECT_DOUBLE_EQ(r.pci_bound_ns, 900);
  EXPECT_DOUBLE_EQ(r.cycles(), r.ns / 30);
}

TEST(TimingModel, TwoVusSerialiseLineFills) {
  // Two one-point rays that both miss at t = 0: VU 0 fills 0..450, VU 1 waits
  // for the bus and fills 450..900; processing (240) overlaps.
  const FrameTrace t = hand_trace({{pt(1, 0, 0, RaypointClass::kEmpty)}, {pt(5, 0, 0, RaypointClass::kEmpty)}});
  auto c1 = make_cache(CacheKind::kNone), c2 = make_cache(CacheKind::kNone);
  EXPECT_DOUBLE_EQ(simulate_frame(t, *c1, 1).ns, 2 * (450 + 240));
  const FrameTiming two = simulate_frame(t, *c2, 2);
  EXPECT_DOUBLE_EQ(two.ns, 900 + 240);
  EXPECT_DOUBLE_EQ(two.bus_busy_ns, 900);
}

TEST(TimingModel, TwoVusOverlapProcessing) {
  // After one fill, all hits: the two VUs run side by side. Ray 2 goes to the
  // VU that frees first (VU 1, whose ray is shorter).
  const uint32_t h = pt(0, 0, 0, RaypointClass::kFull);
  const FrameTrace t = hand_trace({{h, h, h}, {h}, {h}});
  auto c = make_cache(CacheKind::kLru);
  const FrameTiming r = simulate_frame(t, *c, 2);
  // VU0: miss 0..450, +480 -> 930, hit +60 +480 -> 1470, hit -> 2010.
  // VU1: its request at 0 hits the tag written by VU0's miss but waits for the
  // burst to end at 450: +480 -> 930; then ray 2: hit -> 1470.
  EXPECT_EQ(r.counts.misses, 1u);
  EXPECT_EQ(r.counts.hits, 4u);
  EXPECT_DOUBLE_EQ(r.ns, 2010);
  // With a one-point first ray the wait shows in the frame time: VU1 finishes
  // its only ray at 450 + 480, not at 60 + 480.
  const FrameTrace u = hand_trace({{h}, {h}});
  auto c2 = make_cache(CacheKind::kLru);
  EXPECT_DOUBLE_EQ(simulate_frame(u, *c2, 2).ns, 930);
}

TEST(TimingModel, RejectsBadVuCount) {
  auto c = make_cache(CacheKind::kNone);
  EXPECT_THROW(simulate_frame(hand_trace({}), *c, 0), Error);
}

TEST(TimingModel, TracedFrameRelations) {
  // A ball scene and oblique rays: one VU equals the additive formula; two VUs
  // are faster than one, never faster than the bus alone, and the cache state
  // carries over frames (the second frame hits at least as often).
  const test::BallFrame ball = test::ball_frame();
  const RbcImage& img = ball.img;
  const FrameParams& f = ball.frame;
  const std::vector<RayParams>& rays = ball.rays;
  const FrameTrace t = trace_frame(img, weight_table().data(), f, rays, 2);
  const FrameTrace t1 = trace_frame(img, weight_table().data(), f, rays, 1);
  EXPECT_EQ(t.points, t1.points);
  EXPECT_EQ(t.ray_begin, t1.ray_begin);
  ASSERT_EQ(t.rays(), rays.size());
  for (CacheKind k : kAllCacheKinds) {
    auto c1 = make_cache(k), c2 = make_cache(k);
    const FrameTiming one = simulate_frame(t, *c1, 1);
    const FrameTiming two = simulate_frame(t, *c2, 2);
    EXPECT_DOUBLE_EQ(one.ns, one_vu_ns(one.counts)) << cache_kind_name(k);
    EXPECT_EQ(one.counts.raypoints, t.points.size());
    EXPECT_EQ(one.counts.full + one.counts.below + one.counts.empty + one.counts.discarded, t.points.size());
    EXPECT_LT(two.ns, one.ns) << cache_kind_name(k);
    EXPECT_GE(two.ns, two.pci_bound_ns) << cache_kind_name(k);
    const FrameTiming again = simulate_frame(t, *c1, 1);
    EXPECT_GE(again.counts.hits, one.counts.hits) << cache_kind_name(k);
  }
}
