// rbcvr plan: the cheapest point meeting the target (hardware, then time),
// only what the card runs unless asked, none when none does; the search over
// the sweep engine and its commands.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/study/hardware.hpp"
#include "tests/support.hpp"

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

std::map<std::string, DeviceArea> board_area() { return read_area(std::string(RBCVR_SOURCE_DIR) + "/docs/area_baseline.json"); }

// A hand-built grid whose answer is known: the board's CLBs decide first
// (one VU, the smaller cache), then time; 768 lines do not fit the XC4013.
TEST(Plan, HandBuiltGridCheapestHardwareThenTime) {
  std::vector<PointResult> pts;
  int n = 0;
  for (int vus : {1, 2})
    for (int lines : {96, 384, 768})
      for (double psnr : {36.0, 41.0}) {
        const std::string key = std::string("p") + char('a' + n++);
        PointResult r = point("a", key, psnr, 4e6 / vus / (lines / 96.0) + (psnr > 40 ? 1e6 : 0));
        r.config.vus = vus;
        r.config.lines = lines;
        pts.push_back(r);
      }
  PlanFilter f;
  f.area = board_area();
  Plan p = make_plan(pts, "a", 40, f);
  ASSERT_TRUE(p.chosen);
  EXPECT_EQ(p.chosen->point.config.vus, 1);
  EXPECT_EQ(p.chosen->point.config.lines, 96);
  EXPECT_EQ(p.chosen->point.psnr, 41.0);
  // pci 364 + cache 460 - 288 lines x 22/32 + vu0 457
  EXPECT_EQ(p.chosen->hw.clbs, 364 + 460 - 198 + 457);
  EXPECT_EQ(p.chosen->hw.prom_bits, uint64_t(1) << 23);
  EXPECT_EQ(p.chosen->hw.sram_bits, uint64_t(96) * 4 * 32);
  // Least time instead: two VUs and the largest cache that fits (384: 768 lines overflow the cache device's part).
  f.minimise = Objective::kTime;
  p = make_plan(pts, "a", 40, f);
  ASSERT_TRUE(p.chosen);
  EXPECT_EQ(p.chosen->point.config.vus, 2);
  EXPECT_EQ(p.chosen->point.config.lines, 384);
  EXPECT_FALSE(hardware_of(pts.back().config, f.area).fits);
  // A time limit only the faster hardware meets.
  f.minimise = Objective::kClbs;
  f.max_ns = 1.9e6;
  p = make_plan(pts, "a", 40, f);
  ASSERT_TRUE(p.chosen);
  EXPECT_LE(p.chosen->ns, 1.9e6);
  EXPECT_EQ(p.chosen->point.config.lines, 384);
  EXPECT_EQ(p.chosen->point.config.vus, 2);
  // The front: no point on it is beaten on PSNR, time and CLBs at once.
  for (const Candidate& c : p.front)
    for (const Candidate& d : p.front)
      EXPECT_FALSE(d.point.psnr >= c.point.psnr && d.ns <= c.ns && d.hw.clbs <= c.hw.clbs &&
                   (d.point.psnr > c.point.psnr || d.ns < c.ns || d.hw.clbs < c.hw.clbs));
}

TEST(Plan, StudyOnlyPointIsNeverChosenWithoutStudy) {
  std::vector<PointResult> pts = {point("a", "card", 40, 2e6), point("a", "prom3", 40, 2e6)};
  pts[1].config.offset_bits = 3;  // a PROM 8x smaller, modelled on the ref side only
  Plan p = make_plan(pts, "a", 38);
  ASSERT_TRUE(p.chosen);
  EXPECT_EQ(p.chosen->point.key, "card");
  EXPECT_EQ(p.excluded_study, 1u);
  EXPECT_NE(describe_plan(p, "a", 38).find("1 study-only points left out"), std::string::npos);
  PlanFilter f;
  f.study = true;
  f.area = board_area();
  p = make_plan(pts, "a", 38, f);
  ASSERT_TRUE(p.chosen);
  EXPECT_EQ(p.chosen->point.key, "prom3");  // the same CLBs and time, fewer PROM bits
  const std::string text = describe_plan(p, "a", 38);
  EXPECT_NE(text.find("chosen: [study-only]"), std::string::npos) << text;
}

TEST(Plan, AnotherPictureIsNeverChosenWithoutAllow) {
  std::vector<PointResult> pts = {point("a", "same", 38.5, 3e6), point("a", "smoother", 41, 2e6),
                                  point("a", "smaller", 45, 1e6)};
  pts[1].config.smooth = 10;
  pts[1].config.ambient = 20;
  pts[2].config.size = 64;
  Plan p = make_plan(pts, "a", 38);
  ASSERT_TRUE(p.chosen);
  EXPECT_EQ(p.chosen->point.key, "same");
  EXPECT_EQ(p.excluded_picture, 2u);
  PlanFilter f;
  f.allow = {"smooth"};  // ambient changes too: still not allowed
  EXPECT_EQ(make_plan(pts, "a", 38, f).chosen->point.key, "same");
  f.allow = {"smooth", "ambient"};
  p = make_plan(pts, "a", 38, f);
  EXPECT_EQ(p.chosen->point.key, "smoother");
  const std::string text = describe_plan(p, "a", 38);
  EXPECT_NE(text.find("another picture (allowed): smooth 10 (default 6)"), std::string::npos) << text;
  EXPECT_NE(text.find("another picture (allowed): ambient 0.2 (default 0.15)"), std::string::npos) << text;
  f.allow.insert("size");
  EXPECT_EQ(make_plan(pts, "a", 38, f).chosen->point.key, "smaller");
}

TEST(Plan, NoPointMeetsTheTargetNamesTheNearestAndTheCause) {
  std::vector<PointResult> pts = {point("a", "x", 30, 1e6), point("a", "y", 33, 2e6)};
  pts[1].config.step = 0.5;  // L 4 x 0.5 = 2 voxels of depth
  const Plan p = make_plan(pts, "a", 35);
  ASSERT_FALSE(p.chosen);
  ASSERT_TRUE(p.nearest);
  EXPECT_EQ(p.nearest->point.key, "y");
  const std::string text = describe_plan(p, "a", 35);
  EXPECT_NE(text.find("it misses by 2.00 dB short of 35.00"), std::string::npos) << text;
  EXPECT_NE(text.find("cause: the threshold T 40 sits on the shading's ambient floor (ambient 0.15 x 255 = 38.2"),
            std::string::npos) << text;
  EXPECT_NE(text.find("cause: the landing run covers too little depth at that step: L 4 x step 0.5 = 2.00"),
            std::string::npos) << text;
  EXPECT_EQ(ambient_floor_warning(0.2, 40), "");
  EXPECT_EQ(ambient_floor_warning(0.15, 30), "");
}

// The area figures: a file of another shape is refused naming the file and the field.
TEST(Plan, AreaFileErrorsNameTheFileAndTheField) {
  const std::string dir = test::temp_dir("plan_area");
  const auto bad = [&](const std::string& text, const std::string& message) {
    const std::string path = dir + "/a.json";
    std::ofstream(path) << text;
    try {
      read_area(path);
      ADD_FAILURE() << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  bad("{}", "no \"devices\" object");
  bad(R"({"devices": {"pci": {"clb": 1, "io": 2}, "cache": {"clb": 1}}})", "device cache");
  bad(R"({"devices": {"pci": {"clb": 1, "io": 2}, "cache": {"clb": 1, "io": 2}}})", "no device \"vu0\"");
  bad("not json", "area");
  const auto a = board_area();
  EXPECT_EQ(a.at("cache").part, "XC4013");
  SweepConfig c;
  EXPECT_EQ(hardware_of(c, a).clbs, a.at("pci").clb + a.at("cache").clb + a.at("vu0").clb);
  c.vus = 2;
  EXPECT_EQ(hardware_of(c, a).clbs, a.at("pci").clb + a.at("cache").clb + a.at("vu0").clb + a.at("vu1").clb);
  EXPECT_EQ(hardware_of(c, a).devices.size(), 4u);
}

SceneSpec tiny_spheres() {
  SceneSpec s;
  s.name = "sph";
  s.source = "synthetic:spheres:24";
  return s;
}

// The search against the whole grid over the same axes: it lands on the
// grid's cheapest point, having run fewer points.
TEST(PlanSearch, FindsTheCheapestPointOfTheFullGrid) {
  SearchOptions o;
  o.filter.size = 16;
  o.filter.area = board_area();
  o.filter.max_ns = 0;
  o.target_psnr = 38;
  o.axes = {{"--encoder", {"btc", "interp"}, false},
            {"--rmax", {"0", "1", "2", "3", "4", "5", "6", "7"}, true},
            {"--lines", {"96", "192", "384", "768"}, true},
            {"--vus", {"1", "2"}, true}};
  auto golden = make_backend("golden", BackendOptions{.threads = 1});
  o.threads = 1;
  for (const Objective m : {Objective::kClbs, Objective::kTime}) {
    o.filter.minimise = m;
    PreparedScene scene(tiny_spheres(), 1);
    const SearchResult s = search_plan(scene, o, *golden);
    ASSERT_TRUE(s.plan.chosen);
    EXPECT_EQ(s.full_grid, 128u);
    EXPECT_LT(s.ran, s.full_grid);
    std::vector<PointResult> all;
    for (const SweepConfig& c : sweep_grid({{"--encoder", "btc,interp"}, {"--rmax", "0,1,2,3,4,5,6,7"},
                                            {"--lines", "96,192,384,768"}, {"--vus", "1,2"}, {"--size", "16"}}))
      all.push_back(run_point(scene, c, *golden, 1));
    const Plan full = make_plan(all, "sph", 38, o.filter);
    ASSERT_TRUE(full.chosen);
    EXPECT_EQ(s.plan.chosen->point.key, full.chosen->point.key) << "minimise " << int(m);
  }
}

// The search's axes: the study-only and picture axes only when asked for,
// the board's cache only under the clocked models; with --study a smaller
// PROM model wins a tie and every line naming it says study-only.
TEST(PlanSearch, AxesFollowTheRulesAndStudyPointsAreLabelled) {
  const auto flags = [](const SearchOptions& o) {
    std::set<std::string> f;
    for (const SearchAxis& a : search_axes(o, tiny_spheres())) f.insert(a.flag);
    return f;
  };
  SearchOptions o;
  std::set<std::string> f = flags(o);
  EXPECT_TRUE(f.count("--cache") && f.count("--lines") && f.count("--encoder") && f.count("--clip"));
  for (const char* no : {"--offset-bits", "--weight-bits", "--smooth", "--ambient", "--threshold", "--ramp", "--size"})
    EXPECT_FALSE(f.count(no)) << no;
  o.filter.study = true;
  o.filter.allow = {"smooth", "threshold"};
  o.clocked = true;
  f = flags(o);
  EXPECT_TRUE(f.count("--offset-bits") && f.count("--smooth") && f.count("--threshold"));
  EXPECT_FALSE(f.count("--ambient") || f.count("--cache") || f.count("--lines"));

  SearchOptions s;
  s.filter.size = 16;
  s.filter.study = true;
  s.filter.area = board_area();
  s.target_psnr = 20;
  s.threads = 1;
  s.axes = {{"--offset-bits", {"0", "3"}, false}};
  auto golden = make_backend("golden", BackendOptions{.threads = 1});
  PreparedScene scene(tiny_spheres(), 1);
  const SearchResult r = search_plan(scene, s, *golden);
  ASSERT_TRUE(r.plan.chosen);
  EXPECT_EQ(r.plan.chosen->point.config.offset_bits, 3);
  EXPECT_EQ(r.plan.chosen->hw.prom_bits, uint64_t(1) << 20);  // 2^17 entries of 8 bits
  const std::string text = describe_plan(r.plan, "sph", 20);
  size_t at = 0;
  int lines = 0;
  while ((at = text.find("ref at 3 offset bits", at)) != std::string::npos) {
    const size_t start = text.rfind('\n', at) + 1;
    EXPECT_NE(text.substr(start, at - start).find("[study-only]"), std::string::npos) << text;
    ++lines;
    ++at;
  }
  EXPECT_GE(lines, 1) << text;
}

std::string cli() { return RBCVR_CLI; }

double psnr_of(const std::string& log) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex("ref composed +PSNR +([0-9.]+) dB"))) return -1;
  return std::stod(m[1]);
}

// `rbcvr plan SOURCE`: the printed commands reproduce the planned PSNR, a
// second plan over the same points file runs nothing and says the same, an
// unmeetable target ends with the nearest and exit status 2, and -i alone
// still chooses among a sweep's points.
TEST(PlanCli, CommandsReproduceItsPsnrAndASecondPlanResumes) {
  const std::string dir = test::temp_dir("plan_cli");
  const std::string area = std::string(RBCVR_SOURCE_DIR) + "/docs/area_baseline.json";
  const std::string plan = cli() + " plan synthetic:spheres:24 --eye 40,-20,30 --fov 35 --target-psnr 38 --size 16 "
                           "--threads 1 --budget " + area +
                           " --points " + dir + "/points.jsonl -o " + dir + "/plan.json";
  std::string first, second;
  ASSERT_EQ(test::run_command(plan, &first), 0) << first;
  EXPECT_NE(first.find("chosen: encoder"), std::string::npos) << first;
  EXPECT_NE(first.find("frame times by the transaction-level model"), std::string::npos) << first;
  EXPECT_NE(first.find("--eye 40,-20,30 --target 11.5,11.5,11.5"), std::string::npos) << first;  // the view's target kept
  EXPECT_NE(first.find("--fov 35 "), std::string::npos) << first;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(first, m, std::regex("chosen: .* -> ([0-9.]+) dB")));
  const double planned = std::stod(m[1]);
  ASSERT_TRUE(std::regex_search(first, m, std::regex("render: +rbcvr render ([^\n]*) -o plan.png")));
  std::string render = cli() + " render " + m[1].str() + " -o " + dir + "/plan.png";
  std::string log;
  ASSERT_EQ(test::run_command(render, &log), 0) << render << "\n" << log;
  EXPECT_NEAR(psnr_of(log), planned, 0.01) << log;
  ASSERT_TRUE(std::regex_search(first, m, std::regex("encode: +rbcvr encode ([^\n]*) -o plan.rbc")));
  ASSERT_EQ(test::run_command(cli() + " encode " + m[1].str() + " -o " + dir + "/plan.rbc", &log), 0) << log;
  EXPECT_TRUE(std::filesystem::exists(dir + "/plan.rbc"));
  // Resuming: nothing run, the same plan.
  ASSERT_EQ(test::run_command(plan, &second), 0) << second;
  EXPECT_NE(second.find("search: 0 points run"), std::string::npos) << second;
  const auto chosen_line = [](const std::string& t) { return t.substr(t.find("chosen:"), t.find('\n', t.find("chosen:")) - t.find("chosen:")); };
  EXPECT_EQ(chosen_line(first), chosen_line(second));
  // An unmeetable target: the nearest, by how much, exit status 2.
  const int rc = test::run_command(cli() + " plan synthetic:spheres:24 --target-psnr 90 --size 16 --threads 1 --budget " +
                                       area + " --points " + dir + "/points.jsonl", &log);
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("no measured configuration meets the target"), std::string::npos) << log;
  EXPECT_NE(log.find("nearest: "), std::string::npos) << log;
  EXPECT_NE(log.find("dB short of 90.00"), std::string::npos) << log;
  // The ambient floor suspected, then measured: the nearest run again with the floor moved off T.
  EXPECT_NE(log.find(" --ambient 0.2"), std::string::npos) << log;
  EXPECT_TRUE(std::regex_search(log, std::regex("cause: (the threshold T 40 sits on the shading's ambient floor|not the "
                                                "ambient floor).*gives [0-9.]+ dB \\([-+][0-9.]+ dB\\)")))
      << log;
  // -i alone: the sweep's points, nothing run.
  {
    std::ofstream f(dir + "/suite.json");
    f << R"({"scenes": [{"name": "sph", "source": "synthetic:spheres:24"}]})";
  }
  ASSERT_EQ(test::run_command(cli() + " sweep --suite " + dir + "/suite.json --rmax 0,7 --vus 1,2 --size 16 --threads 1 -o " +
                                  dir + "/sweep.jsonl", &log), 0) << log;
  ASSERT_EQ(test::run_command(cli() + " plan sph --target-psnr 30 --size 16 --budget " + area + " -i " + dir +
                                  "/sweep.jsonl --points " + dir + "/none.jsonl -o " + dir + "/measured.json", &log), 0)
      << log;
  EXPECT_NE(log.find("4 measured points, 4 meet the target"), std::string::npos) << log;
  EXPECT_NE(log.find("chosen: encoder btc, rmax 7"), std::string::npos) << log;  // one VU, then the fewer raypoints
  EXPECT_NE(log.find("1 VU"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir + "/none.jsonl"));
  const std::vector<uint8_t> j = read_file(dir + "/measured.json");
  const std::string measured(j.begin(), j.end());
  EXPECT_NE(measured.find("\"points_run\": 0"), std::string::npos) << measured;
  EXPECT_NE(measured.find("\"chosen\""), std::string::npos) << measured;
}

// encode and render warn when T sits on the ambient floor, naming both.
TEST(PlanCli, EncodeAndRenderWarnOfTheAmbientFloor) {
  const std::string dir = test::temp_dir("plan_floor");
  std::string log;
  ASSERT_EQ(test::run_command(cli() + " render synthetic:spheres:16 --size 16 -o " + dir + "/a.png", &log), 0) << log;
  EXPECT_NE(log.find("warning: render: the threshold T 40 sits on the shading's ambient floor (ambient 0.15 x 255 = 38.2"),
            std::string::npos) << log;
  ASSERT_EQ(test::run_command(cli() + " render synthetic:spheres:16 --size 16 --ambient 0.2 -o " + dir + "/b.png", &log), 0);
  EXPECT_EQ(log.find("ambient floor"), std::string::npos) << log;
  ASSERT_EQ(test::run_command(cli() + " render synthetic:spheres:16 --size 16 --threshold 30 -o " + dir + "/c.png", &log), 0);
  EXPECT_EQ(log.find("ambient floor"), std::string::npos) << log;
  ASSERT_EQ(test::run_command(cli() + " encode synthetic:spheres:16 -o " + dir + "/a.rbc", &log), 0) << log;
  EXPECT_NE(log.find("warning: encode: the threshold T 40"), std::string::npos) << log;
  ASSERT_EQ(test::run_command(cli() + " encode synthetic:spheres:16 --ambient 0.3 -o " + dir + "/b.rbc", &log), 0);
  EXPECT_EQ(log.find("ambient floor"), std::string::npos) << log;
}

// render --clip on: the frame the plan's clipped point measured, fewer raypoints.
TEST(PlanCli, RenderClipKeepsTheFrameWithFewerRaypoints) {
  const std::string dir = test::temp_dir("plan_clip");
  std::string plain, clipped;
  const std::string r = cli() + " render synthetic:spheres:24 --size 24 --rmax 0 --upscale 1 --compare-ref";
  ASSERT_EQ(test::run_command(r + " -o " + dir + "/p.png", &plain), 0) << plain;
  ASSERT_EQ(test::run_command(r + " --clip on -o " + dir + "/c.png", &clipped), 0) << clipped;
  EXPECT_EQ(read_file(dir + "/p.png"), read_file(dir + "/c.png"));
  std::smatch a, b;
  const std::regex rp("rendered [0-9]+ rays, ([0-9]+) raypoints");
  ASSERT_TRUE(std::regex_search(plain, a, rp));
  ASSERT_TRUE(std::regex_search(clipped, b, rp));
  EXPECT_LT(std::stoul(b[1]), std::stoul(a[1]));
  EXPECT_NE(test::run_command(cli() + " render synthetic:spheres:16 --clip maybe -o " + dir + "/x.png", &plain), 0);
}

}  // namespace
}  // namespace rbcvr
