// The sweep engine (host_sw/study/sweep.hpp): a point's figures must move the
// way the model says they do, records must round-trip, and `rbcvr sweep`
// must resume (a second run adds nothing) and record one reproducing command.
#include <gtest/gtest.h>

#include <filesystem>

#include <fstream>
#include <tuple>

#include "host_sw/common/error.hpp"
#include "host_sw/study/sweep.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "tests/support.hpp"

namespace rbcvr {
namespace {
using test::run_command;
using test::temp_dir;

SceneSpec spheres() {
  SceneSpec s;
  s.name = "spheres-tiny";
  s.source = "synthetic:spheres:32";
  return s;
}

struct SweepFixture : ::testing::Test {
  PreparedScene scene{spheres(), 1};
  std::unique_ptr<VuBackend> golden = make_backend("golden", BackendOptions{});
  PointResult run(const SweepConfig& c) { return run_point(scene, c, *golden, 1); }
  static SweepConfig tiny() {
    SweepConfig c;
    c.size = 32;
    return c;
  }
};

TEST_F(SweepFixture, SkipsSaveRaypointsWithoutChangingTheFrame) {
  SweepConfig c = tiny();
  c.rmax = 0;
  const PointResult none = run(c);
  c.rmax = 7;
  const PointResult far = run(c);
  EXPECT_EQ(none.psnr, far.psnr);
  EXPECT_EQ(none.ssim, far.ssim);
  EXPECT_LT(far.raypoints, none.raypoints);
  EXPECT_LT(far.modeled_ns, none.modeled_ns);
  EXPECT_GT(none.psnr, 30);
  EXPECT_LT(none.psnr, kPsnrCap);  // a compressed frame is not identical to ref
}

TEST_F(SweepFixture, TimingFollowsCacheStepAndUnits) {
  SweepConfig c = tiny();
  const PointResult base = run(c);
  c.cache = "none";
  const PointResult nocache = run(c);
  EXPECT_EQ(nocache.hits, 0u);
  EXPECT_GT(nocache.modeled_ns, base.modeled_ns);
  EXPECT_GT(base.hit_ratio, 0.3);
  c = tiny();
  c.vus = 2;
  EXPECT_LT(run(c).modeled_ns, base.modeled_ns);
  // Without skips (which advance by distance, not by raypoints) half the
  // step visits about twice the raypoints.
  c = tiny();
  c.rmax = 0;
  const PointResult coarse = run(c);
  c.step = 0.475;
  EXPECT_GT(run(c).raypoints, coarse.raypoints * 3 / 2);
}

TEST_F(SweepFixture, RecordsRoundTripAndKeysDiffer) {
  SweepConfig c = tiny();
  PointResult r = run(c);
  r.command = point_command("suite.json", r.scene, c);
  const PointResult back = point_from_json(point_json(r));
  EXPECT_EQ(back.key, r.key);
  EXPECT_EQ(back.command, r.command);
  EXPECT_DOUBLE_EQ(back.psnr, r.psnr);
  EXPECT_EQ(back.raypoints, r.raypoints);
  EXPECT_EQ(back.config.encoder, "btc");
  c.encoder = "interp";
  EXPECT_NE(point_key(r.scene, c), r.key);
  EXPECT_THROW(point_from_json("{\"key\": 1}"), std::exception);
  // The issue order: a key and a flag of its own, the same picture, more hits.
  c = tiny();
  c.order = "hilbert";
  const PointResult h = run(c);
  EXPECT_NE(h.key, r.key);
  EXPECT_NE(point_command("suite.json", h.scene, c).find("--order hilbert"), std::string::npos);
  EXPECT_EQ(point_from_json(point_json(h)).config.order, "hilbert");
  EXPECT_DOUBLE_EQ(h.psnr, r.psnr);
  EXPECT_EQ(h.raypoints, r.raypoints);
  EXPECT_GT(h.hit_ratio, r.hit_ratio);
}

TEST_F(SweepFixture, OffsetBitsModelCostsLessWithMoreBits) {
  // Study-only PROM model: ref at b offset bits against exact ref; golden itself never changes.
  SweepConfig c = tiny();
  const PointResult exact = run(c);
  EXPECT_EQ(exact.quant_psnr, 0);
  double last = 0;
  for (int b : {3, 4, 5}) {
    c.offset_bits = b;
    const PointResult p = run(c);
    EXPECT_EQ(p.raypoints, exact.raypoints);
    EXPECT_GT(p.quant_psnr, last) << b << " bits";
    last = p.quant_psnr;
  }
  c.offset_bits = 0;
  c.weight_bits = 4;
  const PointResult w4 = run(c);
  c.weight_bits = 8;
  EXPECT_GT(run(c).quant_psnr, w4.quant_psnr);
  c.offset_bits = 9;
  EXPECT_THROW(run(c), Error);
}

TEST_F(SweepFixture, ClippingToTheDataBoxKeepsTheFrameAndSavesRaypoints) {
  SweepConfig c = tiny();
  c.rmax = 0;
  const PointResult plain = run(c);
  c.clip = true;
  const PointResult clipped = run(c);
  EXPECT_EQ(clipped.psnr, plain.psnr);
  EXPECT_EQ(clipped.ssim, plain.ssim);
  EXPECT_EQ(clipped.raypoints_unclipped, plain.raypoints);
  EXPECT_LT(clipped.raypoints, plain.raypoints);
  EXPECT_LT(clipped.modeled_ns, plain.modeled_ns);
}

TEST_F(SweepFixture, ClockedSystemModelGivesASecondTimeAndTheSameResults) {
  SweepConfig c = tiny();
  c.size = 16;
  c.clocked = true;
  for (int vus : {1, 2}) {
    c.vus = vus;
    const PointResult p = run(c);
    EXPECT_TRUE(p.clocked.same) << vus << " VUs";
    EXPECT_GT(p.clocked.ns, 0) << vus << " VUs";
    EXPECT_GT(p.clocked.hit_ratio, 0);
  }
}

TEST(SweepTruth, AnalyticTruthOnTheSameGridAgreesWithRefAndFinerDiffers) {
  SceneSpec s;
  s.name = "ml";
  s.source = "synthetic:marschner-lobb:24";
  s.truth = "analytic";
  auto golden = make_backend("golden", BackendOptions{});
  SweepConfig c;
  c.size = 32;
  c.truth = true;
  s.truth_scale = 1;  // the same grid: only Gaussian-vs-binomial smoothing and 8-bit density differ
  PreparedScene same(s, 1);
  const PointResult one = run_point(same, c, *golden, 1);
  EXPECT_GT(one.truth_psnr_ref, 35);
  s.truth_scale = 3;
  PreparedScene fine(s, 1);
  const PointResult three = run_point(fine, c, *golden, 1);
  EXPECT_LT(three.truth_psnr_ref, one.truth_psnr_ref);
  EXPECT_GT(three.truth_psnr_golden, 10);
  s.source = "synthetic:spheres:16";
  PreparedScene none(s, 1);
  EXPECT_THROW(run_point(none, c, *golden, 1), Error);
}

TEST(SweepVariants, RampAndSmoothingRepreprocessTheScene) {
  SceneSpec s;
  s.name = "ml";
  s.source = "synthetic:marschner-lobb:24";
  PreparedScene p(s, 1);
  const ShadedScene& base = p.scene();
  const ShadedScene& sharp = p.scene(0, 0);
  const ShadedScene& smooth = p.scene(-1, 14);
  EXPECT_NE(base.intensity.data, sharp.intensity.data);
  EXPECT_NE(base.intensity.data, smooth.intensity.data);
  const ShadedScene& lifted = p.scene(-1, 0, 40);  // ambient 40%: no shaded surface voxel below 0.4 * 255 * alpha
  EXPECT_NE(base.intensity.data, lifted.intensity.data);
  EXPECT_EQ(&base, &p.scene(-1, 0));  // cached
  EXPECT_THROW(p.scene(-1, 3), Error);  // odd order
}

// The axis table spells a point exactly as the hand-written key, command and
// record did before it (strings written by the code the table replaced), and
// the grid is the same product in the same order.
TEST(SweepAxes, KeysCommandsAndGridAreThoseOfBefore) {
  SceneSpec ml;
  ml.name = "ml";
  const std::vector<SweepConfig> g = sweep_grid({{"--encoder", "interp"}, {"--rmax", "0"}, {"--cue", "off"},
                                                 {"--lines", "96"}, {"--vus", "2"}, {"--size", "16"},
                                                 {"--order", "hilbert"}, {"--landing-run", "scaled"},
                                                 {"--threshold", "30"}, {"--offset-bits", "3"}, {"--ramp", "20"},
                                                 {"--smooth", "10"}, {"--ambient", "0.2"}, {"--clip", "on"}});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(point_key(ml, g[0]), "ml|interp|r0|s0.95|cue0|manhattan96|b8|v2|n16|L-2|q0|T30|ob3|ramp20|sm10|ka20|clip|hilbert");
  EXPECT_EQ(point_command("suite.json", ml, g[0]),
            "rbcvr sweep --suite suite.json --scenes ml --encoder interp --rmax 0 --step 0.95 --cue off --cache "
            "manhattan --lines 96 --block 8 --vus 2 --size 16 --order hilbert --landing-run scaled --threshold 30 "
            "--offset-bits 3 --ramp 20 --smooth 10 --ambient 0.2 --clip on -o point.jsonl");
  SceneSpec sph;
  sph.name = "sph";
  const std::vector<SweepConfig> q =
      sweep_grid({{"--block", "4"}, {"--size", "16"}, {"--offset-bits", "4"}, {"--ref-cue-8bit", "1"}});
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(point_key(sph, q[0]), "sph|btc|r3|s0.95|cue1|manhattan384|b4|v1|n16|L-1|q1|ob4");
  EXPECT_EQ(point_command("suite.json", sph, q[0]),
            "rbcvr sweep --suite suite.json --scenes sph --encoder btc --rmax 3 --step 0.95 --cue on --cache manhattan "
            "--lines 384 --block 4 --vus 1 --size 16 --ref-cue-8bit --offset-bits 4 -o point.jsonl");
  const std::vector<SweepConfig> m = sweep_grid({{"--size", "16"}, {"--clocked", "1"}, {"--rtl", "1"}});
  EXPECT_EQ(point_key(sph, m[0]), "sph|btc|r3|s0.95|cue1|manhattan384|b8|v1|n16|L-1|q0|clocked|rtl");
  // The product: the first axis outermost, the order of the values kept.
  const std::vector<SweepConfig> p = sweep_grid({{"--encoder", "btc,mse"}, {"--rmax", "0,2"}, {"--threshold", "mode,30"}});
  ASSERT_EQ(p.size(), 8u);
  EXPECT_EQ(p[0].encoder, "btc");
  EXPECT_EQ(p[1].threshold, 30);
  EXPECT_EQ(p[2].rmax, 2);
  EXPECT_EQ(p[4].encoder, "mse");
  EXPECT_EQ(p[7].rmax, 2);
  EXPECT_EQ(p[7].threshold, 30);
  // Every axis's value text goes back through its apply unchanged.
  for (const SweepAxis& ax : sweep_axes()) {
    SweepConfig c = g[0];
    ax.apply(c, ax.value(g[0]));
    EXPECT_EQ(point_key(ml, c), point_key(ml, g[0])) << ax.flag;
  }
  for (const auto& [flag, value, message] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"--rmax", "8", "--rmax 8 out of range 0..7"}, {"--cue", "maybe", "--cue 'maybe' is not on or off"},
           {"--smooth", "3", "--smooth 3 is not 0"}, {"--nope", "1", "no axis --nope"}}) {
    try {
      sweep_grid({{flag, value}});
      ADD_FAILURE() << flag << " " << value;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// The clocked model and the board run the board's cache only: another
// organisation or line count is refused by name, not run as Manhattan-384.
TEST_F(SweepFixture, ClockedModelsRefuseACacheTheyDoNotRun) {
  SweepConfig c = tiny();
  c.size = 16;
  c.clocked = true;
  c.cache = "lru";
  try {
    run(c);
    ADD_FAILURE() << "lru ran under --clocked";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--clocked runs the board's Manhattan cache only, not --cache lru"),
              std::string::npos) << e.what();
  }
  c.cache = "manhattan";
  c.lines = 96;
  c.clocked = false;
  c.rtl = true;
  try {
    run(c);
    ADD_FAILURE() << "96 lines ran under --rtl";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--rtl runs the board's 384-line cache only, not --lines 96"),
              std::string::npos) << e.what();
  }
}

TEST(SweepCli, ResumesAndRecordsTheCommandOfEachPoint) {
  const std::string dir = temp_dir("sweep_cli");
  {
    std::ofstream f(dir + "/suite.json");
    f << R"({"scenes": [{"name": "sph", "source": "synthetic:spheres:24"}]})";
  }
  const std::string out = dir + "/out.jsonl";
  const std::string cmd = std::string(RBCVR_CLI) + " sweep --suite " + dir + "/suite.json --encoder btc,mse --rmax 0,2 "
                          "--size 24 --threads 1 -o " + out;
  std::string log;
  ASSERT_EQ(run_command(cmd, &log), 0) << log;
  ASSERT_EQ(read_points(out).size(), 4u);
  ASSERT_EQ(run_command(cmd, &log), 0) << log;
  EXPECT_NE(log.find("4 already"), std::string::npos) << log;
  const auto points = read_points(out);
  ASSERT_EQ(points.size(), 4u);
  // One point's command alone reproduces it (into a fresh file).
  std::string one = points[3].command;
  one.replace(0, 5, RBCVR_CLI);  // "rbcvr" -> the built tool
  one.replace(one.find("point.jsonl"), 11, dir + "/one.jsonl");
  ASSERT_EQ(run_command(one + " --threads 1", &log), 0) << log;
  const auto again = read_points(dir + "/one.jsonl");
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].key, points[3].key);
  EXPECT_DOUBLE_EQ(again[0].psnr, points[3].psnr);
  EXPECT_EQ(again[0].raypoints, points[3].raypoints);
  EXPECT_NE(run_command(std::string(RBCVR_CLI) + " sweep --suite " + dir + "/suite.json --encoder jpeg -o " + out, &log), 0);
  // --ambient is 0..1 as encode and render take it, kept in whole percent.
  for (const auto& [value, message] : {std::pair<std::string, std::string>{"20", "out of range 0..1"},
                                       {"0.205", "not a whole percent"}, {"x", "not a number"}}) {
    EXPECT_NE(run_command(std::string(RBCVR_CLI) + " sweep --suite " + dir + "/suite.json --ambient " + value +
                              " -o " + dir + "/bad.jsonl", &log), 0) << value;
    EXPECT_NE(log.find(message), std::string::npos) << value << ": " << log;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.jsonl"));
  EXPECT_NE(run_command(std::string(RBCVR_CLI) + " sweep --suite " + dir + "/suite.json --clocked --cache manhattan,hash -o " +
                            dir + "/bad.jsonl", &log), 0);
  EXPECT_NE(log.find("not --cache hash"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.jsonl"));
  // --rtl: the Verilog board (registered by the CLI) gives a third time, near
  // the clocked model of the board (docs/rtl.md measures it at +5 to +10 %
  // on the figure 14a frame; this 16x16 frame is further off).
  for (const int vus : {1, 2}) {
    const std::string rtl_out = dir + "/rtl" + std::to_string(vus) + ".jsonl";
    ASSERT_EQ(run_command(std::string(RBCVR_CLI) + " sweep --suite " + dir + "/suite.json --clocked --rtl --vus " +
                              std::to_string(vus) + " --size 16 --threads 1 -o " + rtl_out, &log), 0) << log;
    const auto rtl = read_points(rtl_out);
    ASSERT_EQ(rtl.size(), 1u);
    EXPECT_TRUE(rtl[0].rtl.same);
    EXPECT_TRUE(rtl[0].config.rtl);
    EXPECT_GT(rtl[0].clocked.ns, 0);
    EXPECT_NEAR(rtl[0].clocked.ns / rtl[0].rtl.ns, 1.0, 0.25) << vus << " VUs";
    EXPECT_NE(rtl[0].command.find("--rtl"), std::string::npos);
  }
}

}  // namespace
}  // namespace rbcvr
