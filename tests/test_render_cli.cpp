// rbcvr render and rbcvr compose as a user runs them: outputs, statistics,
// exported vectors that re-run to the same results, compose re-blending to
// the same image, and bad input refused with a clear message and no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "host_sw/golden/golden_backend.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/image_io.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/render/render.hpp"
#include "tests/support.hpp"
#include "host_sw/formats/vector_files.hpp"

using namespace rbcvr;
namespace fs = std::filesystem;

namespace {
const std::string kCli = RBCVR_CLI;
std::string scene_rbc() { return test::data_path("vectors/scene.rbc"); }

int cli(const std::string& args, std::string* log = nullptr) { return test::run_command(kCli + " " + args, log); }

// Re-runs exported rays over the exported .rbc and compares with results.bin.
void expect_vectors_rerun(const std::string& dir) {
  const TestVectors tv = read_vectors(dir);
  ASSERT_FALSE(tv.rays.empty());
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  auto backend = make_golden_backend(2);
  EXPECT_EQ(pack_results(run_rays(img, tv.frame, tv.rays, *backend)), read_file(dir + "/results.bin"));
}
}  // namespace

TEST(RenderCli, WritesImageStatsFramesAndVectors) {
  const std::string d = test::temp_dir("cli_render");
  std::string log;
  ASSERT_EQ(cli("render " + scene_rbc() + " --mode mip --size 64 -o " + d + "/a.png --stats " + d + "/s.json --save-frames " +
                    d + "/f.rbcf --export-vectors " + d + "/vec",
                &log),
            0)
      << log;
  const Image8 png = read_png(d + "/a.png");
  EXPECT_EQ(png.width, 128);  // 64 rays, upscaled 2x
  EXPECT_EQ(png.height, 128);
  const auto s = nlohmann::json::parse(read_file(d + "/s.json"));
  for (const char* k : {"visited", "empty", "discarded", "below_threshold", "full"})
    EXPECT_TRUE(s["raypoints"].contains(k)) << k;
  EXPECT_GT(s["rays"].get<int>(), 0);
  EXPECT_GT(s["raypoints"]["visited"].get<long>(), 0);
  EXPECT_TRUE(s.contains("seconds_render"));
  EXPECT_TRUE(s.contains("raypoints_per_second"));
  expect_vectors_rerun(d + "/vec");
  // The exported frame carries what was asked for.
  const TestVectors tv = read_vectors(d + "/vec");
  EXPECT_EQ(tv.frame.landing_run, 4095);
  EXPECT_EQ(tv.frame.width, 64);
  EXPECT_EQ(size_t(s["rays"].get<int>()), tv.rays.size());
}

// --repeat N renders N frames of the same request: the image is that of a
// single render, the statistics give the warm median and the cold first frame.
TEST(RenderCli, RepeatTimesWarmFramesAndKeepsTheImage) {
  const std::string d = test::temp_dir("cli_repeat");
  std::string log;
  ASSERT_EQ(cli("render " + scene_rbc() + " --size 64 -o " + d + "/one.png", &log), 0) << log;
  ASSERT_EQ(cli("render " + scene_rbc() + " --size 64 --repeat 4 -o " + d + "/four.png --stats " + d + "/s.json", &log), 0)
      << log;
  EXPECT_NE(log.find("median of 3 warm frames"), std::string::npos) << log;
  EXPECT_EQ(read_file(d + "/one.png"), read_file(d + "/four.png"));
  const auto s = nlohmann::json::parse(read_file(d + "/s.json"));
  EXPECT_EQ(s["frames_timed"].get<int>(), 4);
  EXPECT_GT(s["cold_first_frame"]["seconds_render"].get<double>(), 0.0);
  EXPECT_GT(s["seconds_render"].get<double>(), 0.0);
  EXPECT_GT(s["seconds_setup"].get<double>(), 0.0);
  // Out of range: refused, nothing written.
  EXPECT_NE(cli("render " + scene_rbc() + " --size 64 --repeat 0 -o " + d + "/zero.png", &log), 0);
  EXPECT_NE(log.find("--repeat"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d + "/zero.png"));
}

TEST(RenderCli, HelpListsTheOptions) {
  std::string log;
  EXPECT_NE(test::run_command(kCli + " render --help", &log), 1) << log;
  EXPECT_NE(log.find("--materials"), std::string::npos);
}

TEST(RenderCli, ComposeReblendsToTheSameImage) {
  const std::string d = test::temp_dir("cli_compose");
  std::string log;
  ASSERT_EQ(cli("render " + scene_rbc() + " --size 48 --properties opaque,translucent,translucent,invalid --weights 1,0,0.5,1,0 -o " +
                    d + "/r.png --save-frames " + d + "/f.rbcf",
                &log),
            0)
      << log;
  ASSERT_EQ(cli("compose " + d + "/f.rbcf --weights 1,0,0.5,1,0 -o " + d + "/c.png", &log), 0) << log;
  EXPECT_EQ(read_file(d + "/r.png"), read_file(d + "/c.png"));
  ASSERT_EQ(cli("compose " + d + "/f.rbcf --weights 0,0,1,0,0 -o " + d + "/c2.png", &log), 0) << log;
  EXPECT_NE(read_file(d + "/r.png"), read_file(d + "/c2.png"));
}

TEST(RenderCli, ThreadCountDoesNotChangeTheImage) {
  const std::string d = test::temp_dir("cli_threads");
  ASSERT_EQ(cli("render " + scene_rbc() + " --size 40 --threads 1 -o " + d + "/1.png"), 0);
  ASSERT_EQ(cli("render " + scene_rbc() + " --size 40 --threads 2 -o " + d + "/2.png"), 0);
  EXPECT_EQ(read_file(d + "/1.png"), read_file(d + "/2.png"));
}

TEST(RenderCli, RayOrderDoesNotChangeTheImage) {
  const std::string d = test::temp_dir("cli_order");
  ASSERT_EQ(cli("render " + scene_rbc() + " --size 40 -o " + d + "/blocks.png --export-vectors " + d + "/vb"), 0);
  std::string log;
  ASSERT_EQ(cli("render " + scene_rbc() + " --size 40 --order hilbert -o " + d + "/h.png --export-vectors " + d + "/vh",
                &log), 0) << log;
  EXPECT_EQ(read_file(d + "/blocks.png"), read_file(d + "/h.png"));
  // The same rays in another order.
  const TestVectors vb = read_vectors(d + "/vb"), vh = read_vectors(d + "/vh");
  ASSERT_EQ(vb.rays.size(), vh.rays.size());
  EXPECT_NE(read_file(d + "/vb/rays.bin"), read_file(d + "/vh/rays.bin"));
  expect_vectors_rerun(d + "/vh");
  // The clocked card takes the rays in the other order: the same image.
  ASSERT_EQ(cli("render " + scene_rbc() + " --size 40 --order hilbert --backend hls-system -o " + d + "/hs.png", &log),
            0) << log;
  EXPECT_EQ(read_file(d + "/blocks.png"), read_file(d + "/hs.png"));
}

TEST(RenderCli, ShadingAndEncoderOptionsReachTheEncoding) {
  // The shading and the encoder of an on-the-fly encoding are encode's options.
  const std::string d = test::temp_dir("cli_shading");
  const std::string src = "synthetic:marschner-lobb:32 --size 32 --export-vectors ";
  std::string log;
  ASSERT_EQ(cli("render " + src + d + "/a -o " + d + "/a.png", &log), 0) << log;
  ASSERT_EQ(cli("render " + src + d + "/b --smooth 14 --ambient 0.2 -o " + d + "/b.png", &log), 0) << log;
  ASSERT_EQ(cli("render " + src + d + "/c --encoder interp -o " + d + "/c.png", &log), 0) << log;
  ASSERT_EQ(cli("encode synthetic:marschner-lobb:32 --smooth 14 --ambient 0.2 -o " + d + "/b.rbc", &log), 0) << log;
  EXPECT_NE(read_file(d + "/a.png"), read_file(d + "/b.png"));
  EXPECT_EQ(read_file(d + "/b/scene.rbc"), read_file(d + "/b.rbc"));  // render's encoding is encode's
  EXPECT_NE(read_file(d + "/a/scene.rbc"), read_file(d + "/c/scene.rbc"));
  expect_vectors_rerun(d + "/c");
}

TEST(RenderCli, SyntheticSourceExportsItsRbcBesideTheVectors) {
  const std::string d = test::temp_dir("cli_synth");
  std::string log;
  ASSERT_EQ(cli("render synthetic:spheres:32 --size 32 -o " + d + "/s.png --export-vectors " + d + "/vec", &log), 0)
      << log;
  EXPECT_TRUE(fs::exists(d + "/vec/scene.rbc"));
  EXPECT_EQ(read_vectors(d + "/vec").rbc_path, "scene.rbc");
  expect_vectors_rerun(d + "/vec");
}

TEST(RenderCli, BadInputIsRefusedWithoutOutput) {
  const std::string d = test::temp_dir("cli_bad");
  const std::string out = d + "/out.png";
  struct Case {
    std::string args, message;
  } cases[] = {
      {"render " + d + "/missing.rbc -o " + out, "missing.rbc"},
      {"render " + scene_rbc() + " --eye nan,1,2 -o " + out, "eye"},
      {"render " + scene_rbc() + " --eye 1,2 -o " + out, "--eye"},
      {"render " + scene_rbc() + " --eye 5,5,5 --target 5,5,5 -o " + out, "equals target"},
      {"render " + scene_rbc() + " --fov 0 -o " + out, "fov 0"},
      {"render " + scene_rbc() + " --up 0,0,0 -o " + out, "up"},
      {"render " + scene_rbc() + " --properties opaque,glass,invalid,invalid -o " + out, "glass"},
      {"render " + scene_rbc() + " --mode xray -o " + out, "xray"},
      {"render " + scene_rbc() + " --weights 1,2 -o " + out, "weights"},
      {"render " + scene_rbc() + " --backend nosuch -o " + out, "nosuch"},
      {"render " + scene_rbc() + " --step 0 -o " + out, "step"},
      {"render " + scene_rbc() + " --order zigzag -o " + out, "'zigzag'"},
      {"render " + scene_rbc() + " --ambient 0.2 -o " + out, "already encoded"},
      {"render synthetic:spheres:16 --smooth 3 -o " + out, "smoothing order 3"},
      {"render synthetic:spheres:16 --encoder jpeg -o " + out, "jpeg"},
      {"render " + scene_rbc() + " -o " + d + "/no/such/dir/out.png", "out.png"},
      {"compose " + d + "/missing.rbcf -o " + out, "missing.rbcf"},
      {"compose " + scene_rbc() + " -o " + out, "not an rbcvr result file"},
  };
  for (const auto& c : cases) {
    std::string log;
    EXPECT_NE(cli(c.args, &log), 0) << c.args;
    EXPECT_NE(log.find(c.message), std::string::npos) << c.args << "\n" << log;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  // Nothing left behind: no temporaries either.
  for (const auto& entry : fs::recursive_directory_iterator(d)) ADD_FAILURE() << "left behind: " << entry.path();
}

TEST(RenderCli, Ch2DefaultViewShowsTheHead) {
  if (test::ch2_path().empty()) GTEST_SKIP() << "mricron ch2 not installed";
  const std::string d = test::temp_dir("cli_ch2");
  std::string log;
  ASSERT_EQ(cli("render " + test::ch2_path() + " --size 128 -o " + d + "/ch2.png --stats " + d + "/s.json", &log), 0)
      << log;
  const Image8 img = read_png(d + "/ch2.png");
  ASSERT_EQ(img.width, 256);
  // Background in the corners, a bright head in the middle; the skull's top
  // (upper half) is wider than the face's chin region at the bottom edge.
  EXPECT_EQ(img.at(2, 2), 0);
  EXPECT_EQ(img.at(253, 2), 0);
  EXPECT_GT(img.at(128, 100), 60);
  auto row_width = [&](int y) {
    int n = 0;
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) > 20;
    return n;
  };
  EXPECT_GT(row_width(60), 60) << "the top of the head";
  EXPECT_EQ(row_width(10), 0) << "margin above the head";
}
