// The frame's lower bounds (host_sw/perf/frame_bounds.hpp) on hand-built
// traces with known answers, and on a rendered frame against the timing
// models, which must never beat them.
#include <gtest/gtest.h>

#include "host_sw/common/error.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "host_sw/perf/frame_bounds.hpp"
#include "host_sw/perf/timing_model.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "tables/weight_table.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {
FrameTrace trace_of(const std::vector<std::vector<BlockCoord>>& rays) {
  FrameTrace t;
  t.ray_begin.push_back(0);
  for (const auto& r : rays) {
    for (const BlockCoord& b : r) t.points.push_back(pack_point(b, RaypointClass::kFull));
    t.ray_begin.push_back(uint32_t(t.points.size()));
  }
  return t;
}
}  // namespace

TEST(FrameBounds, CountsDistinctLinesAndRaypoints) {
  const BlockCoord a{1, 2, 3}, b{4, 5, 6}, c{1, 2, 4};
  // Three rays, five raypoints, three distinct lines (a twice, b twice).
  const FrameTrace t = trace_of({{a, b}, {a, c}, {b}});
  BoundsParams p;
  p.vus = 2;
  p.clocks_per_raypoint = 9;
  p.fill_bus_clocks = 13;
  const FrameBounds fb = frame_bounds(t, p);
  EXPECT_EQ(fb.rays, 3u);
  EXPECT_EQ(fb.raypoints, 5u);
  EXPECT_EQ(fb.distinct_lines, 3u);
  EXPECT_DOUBLE_EQ(fb.compulsory_fill_ns, 3 * 13 * 30.0);
  EXPECT_DOUBLE_EQ(fb.vu_ns, 5 * 9 * 30.0 / 2);
  EXPECT_DOUBLE_EQ(fb.bound_ns(), fb.compulsory_fill_ns);
  p.vus = 1;
  p.clocks_per_raypoint = 100;  // a slow unit: the VU bound is the limit
  EXPECT_DOUBLE_EQ(frame_bounds(t, p).bound_ns(), 5 * 100 * 30.0);
}

TEST(FrameBounds, EmptyFrameIsFree) {
  const FrameBounds fb = frame_bounds(trace_of({}), BoundsParams{});
  EXPECT_EQ(fb.distinct_lines, 0u);
  EXPECT_EQ(fb.bound_ns(), 0.0);
}

TEST(FrameBounds, RejectsParametersOutOfRange) {
  const FrameTrace t = trace_of({{BlockCoord{0, 0, 0}}});
  BoundsParams p;
  p.vus = 3;
  EXPECT_THROW(frame_bounds(t, p), Error);
  p = BoundsParams{};
  p.clocks_per_raypoint = 0;
  EXPECT_THROW(frame_bounds(t, p), Error);
  p = BoundsParams{};
  p.fill_bus_clocks = 0;
  EXPECT_THROW(frame_bounds(t, p), Error);
}

// On a rendered frame (a ball, oblique rays), no cache organisation misses
// less than the compulsory misses (each from a cold cache), and the model's
// fill time on the bus is never below the compulsory fills at the same fill.
TEST(FrameBounds, NoCacheBeatsTheCompulsoryMisses) {
  const test::BallFrame ball = test::ball_frame();
  const RbcImage& img = ball.img;
  const FrameParams& f = ball.frame;
  const std::vector<RayParams>& rays = ball.rays;
  const FrameTrace t = trace_frame(img, weight_table().data(), f, rays, 1);
  BoundsParams p;
  p.fill_bus_clocks = 15;  // the transaction model's 450 ns fill
  const FrameBounds fb = frame_bounds(t, p);
  ASSERT_GT(fb.distinct_lines, 10u);
  EXPECT_LT(fb.distinct_lines, fb.raypoints);  // rays share lines: the bound is not the trivial one
  for (CacheKind k : {CacheKind::kNone, CacheKind::kManhattan, CacheKind::kDirectAddress, CacheKind::kLru}) {
    auto cache = make_cache(k);
    const FrameTiming ft = simulate_frame(t, *cache, 1);
    EXPECT_GE(ft.counts.misses, fb.distinct_lines) << int(k);
    EXPECT_GE(ft.bus_busy_ns + 1e-6, fb.compulsory_fill_ns * kNsLineFill / (15 * kPciClockNs)) << int(k);
  }
}
