// rbcvr plan: the cheapest point meeting the target, and none when none does.
#include <gtest/gtest.h>

#include "host_sw/render/render.hpp"
#include "host_sw/study/clip.hpp"
#include "host_sw/study/plan.hpp"
#include "host_sw/study/sweep.hpp"

namespace rbcvr {
namespace {

PointResult point(const std::string& scene, const std::string& key, double psnr, double ns) {
  PointResult r;
  r.scene.name = scene;
  r.key = key;
  r.psnr = psnr;
  r.modeled_ns = ns;
  return r;
}

TEST(Plan, PicksTheCheapestPointThatMeetsTheTarget) {
  const std::vector<PointResult> pts = {point("a", "fast-bad", 30, 1e6), point("a", "mid-ok", 39, 2e6),
                                        point("a", "slow-best", 45, 9e6), point("b", "other", 50, 1)};
  const Plan p = make_plan(pts, "a", 38);
  ASSERT_TRUE(p.chosen);
  EXPECT_EQ(p.chosen->point.key, "mid-ok");
  EXPECT_EQ(p.fastest->key, "fast-bad");
  EXPECT_EQ(p.considered, 3u);
  EXPECT_EQ(p.meeting, 2u);
  EXPECT_NE(describe_plan(p, "a", 38).find("too inaccurate"), std::string::npos);
  EXPECT_EQ(make_plan(pts, "a", 44).chosen->point.key, "slow-best");
}

TEST(Plan, SaysWhichRayOrderItChose) {
  std::vector<PointResult> pts = {point("a", "blocks", 40, 3e6), point("a", "hilbert", 40, 2e6)};
  pts[1].config.order = "hilbert";
  const Plan p = make_plan(pts, "a", 38);
  ASSERT_TRUE(p.chosen);
  EXPECT_EQ(p.chosen->point.key, "hilbert");
  const std::string text = describe_plan(p, "a", 38);
  EXPECT_NE(text.find("chosen: encoder btc"), std::string::npos) << text;
  EXPECT_NE(text.find("hilbert order"), std::string::npos) << text;
  EXPECT_EQ(describe_plan(make_plan({pts[0]}, "a", 38), "a", 38).find("hilbert"), std::string::npos);
}

// With the board's co-simulated times on every point, the plan ranks by them,
// though the transaction-level model orders the points the other way; one
// point without them and it falls back to the best model all points have.
TEST(Plan, RanksByTheBestModelEveryPointHas) {
  std::vector<PointResult> pts = {point("a", "two-vus", 40, 3e6), point("a", "one-vu", 40, 2e6)};
  pts[0].rtl.ns = 1e6;
  pts[1].rtl.ns = 1.5e6;
  pts[0].clocked.ns = 2.5e6;
  pts[1].clocked.ns = 1.8e6;
  Plan p = make_plan(pts, "a", 38);
  EXPECT_EQ(p.ranked_by, RankModel::kRtl);
  EXPECT_EQ(p.chosen->point.key, "two-vus");
  const std::string text = describe_plan(p, "a", 38);
  EXPECT_NE(text.find("co-simulated board"), std::string::npos) << text;
  EXPECT_NE(text.find("(1.00 ms)"), std::string::npos) << text;  // the board's time, not the model's 3 ms
  pts[1].rtl.ns = 0;  // one point lacks the RTL: the clocked model ranks
  p = make_plan(pts, "a", 38);
  EXPECT_EQ(p.ranked_by, RankModel::kClocked);
  EXPECT_EQ(p.chosen->point.key, "one-vu");
  pts[1].clocked.ns = 0;
  EXPECT_EQ(make_plan(pts, "a", 38).ranked_by, RankModel::kTransaction);
}

TEST(Plan, NoPointMeetsAnImpossibleTarget) {
  const std::vector<PointResult> pts = {point("a", "x", 30, 1), point("a", "y", 31, 2)};
  const Plan p = make_plan(pts, "a", 60);
  EXPECT_FALSE(p.chosen);
  EXPECT_EQ(p.best_psnr->key, "y");
  EXPECT_NE(describe_plan(p, "a", 60).find("no measured configuration"), std::string::npos);
  EXPECT_FALSE(make_plan(pts, "missing", 1).chosen);
}

// Clipping moves each ray's start by whole raypoints: every model returns the
// same opaque value, accumulators and landing for every ray, skips or not.
TEST(Clip, RaysClippedToTheDataBoxReturnTheSameResultsForFewerRaypoints) {
  ShadedScene s;
  s.intensity = Volume8(40, 40, 40, 0);
  s.material = Volume8(40, 40, 40, 0);
  for (int z = 12; z < 30; ++z)
    for (int y = 9; y < 25; ++y)
      for (int x = 15; x < 33; ++x) s.intensity(x, y, z) = uint8_t(60 + 7 * ((x + y + z) % 25));
  const DataBox box = data_box(s.intensity);
  EXPECT_EQ(box.lo[0], 15);
  EXPECT_EQ(box.hi[2], 29);
  SceneSpec spec;
  spec.name = "box";
  spec.source = "memory";
  PreparedScene p(spec, s);
  auto golden = make_backend("golden", BackendOptions{.threads = 1});
  for (int rmax : {0, 7})
    for (const char* view : {"far", "corner", "walk"}) {
      const RbcImage& img = p.image("btc", rmax, kSurfaceThreshold);
      FrameRays fr = setup_rays(suite_camera(view, 40, 40, 40), 40, 40, 40, RaySettings{.width = 48, .height = 48});
      fr.frame.threshold = kSurfaceThreshold;
      fr.frame.landing_run = kSurfaceLandingRun;
      const std::vector<RayParams> clipped = clip_rays(fr.rays, box);
      ASSERT_LE(clipped.size(), fr.rays.size()) << view;  // from inside the box (walk) every ray sees it
      const auto all = run_rays(img, fr.frame, fr.rays, *golden);
      const auto some = run_rays(img, fr.frame, clipped, *golden);
      uint64_t before = 0, after = 0;
      size_t j = 0;
      for (size_t i = 0; i < fr.rays.size(); ++i) {
        before += all[i].count.visited;
        if (j < clipped.size() && clipped[j].id == fr.rays[i].id) {
          EXPECT_EQ(some[j].opaque, all[i].opaque) << view << " ray " << i;
          EXPECT_EQ(some[j].landed, all[i].landed) << view << " ray " << i;
          after += some[j++].count.visited;
        } else {
          EXPECT_EQ(all[i].landed, 0) << view << ": a dropped ray " << i << " had landed";
        }
      }
      EXPECT_EQ(j, clipped.size());
      EXPECT_LT(after, before) << view << " rmax " << rmax;
    }
  EXPECT_TRUE(clip_rays({RayParams{}}, data_box(Volume8(4, 4, 4, 0))).empty());  // nothing to see: no rays
}

TEST(Plan, ClippedRaysWinWhenCheaperAndThePlanSaysWhatTheySaved) {
  PointResult plain = point("a", "plain", 40, 2e6), clipped = point("a", "clipped", 40, 1.5e6);
  plain.raypoints = plain.raypoints_unclipped = 1000;
  clipped.config.clip = true;
  clipped.raypoints = 600;
  clipped.raypoints_unclipped = 1000;
  const std::vector<PointResult> pts = {plain, clipped};
  const Plan p = make_plan(pts, "a", 38);
  ASSERT_TRUE(p.chosen);
  EXPECT_EQ(p.chosen->point.key, "clipped");
  const std::string why = describe_plan(p, "a", 38);
  EXPECT_NE(why.find("600 of 1000 raypoints (40.0% saved)"), std::string::npos) << why;
  EXPECT_EQ(make_plan(pts, "a", 38, PlanFilter{"", "off"}).chosen->point.key, "plain");
}

}  // namespace
}  // namespace rbcvr
