// render --path FILE (docs/rendering.md, "render --path"): one frame per
// camera of a path file into DIR/frame_%04d.png, as --orbit writes them; a
// camera equal to the plain render's gives its frame byte for byte; a bad
// file is refused naming the file, line and field, and nothing is written.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "host_sw/common/file_io.hpp"
#include "host_sw/render/camera.hpp"
#include "tests/support.hpp"

using namespace rbcvr;
namespace fs = std::filesystem;

namespace {
const std::string kCli = RBCVR_CLI;
int cli(const std::string& args, std::string* log = nullptr) { return test::run_command(kCli + " " + args, log); }
void write_text(const std::string& path, const std::string& text) { write_file_atomic(path, text); }
const std::string kScene = "synthetic:spheres:32 --size 40";
}  // namespace

TEST(RenderPath, FramesFollowThePathAndTheRendersOwnCameraGivesThePlainFrame) {
  const std::string d = test::temp_dir("path_frames");
  const Camera c = default_camera(32, 32, 32);
  char own[256];
  std::snprintf(own, sizeof own, "%.17g,%.17g,%.17g %.17g,%.17g,%.17g %.17g,%.17g,%.17g %.17g\n", c.eye.x, c.eye.y,
                c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z, c.fov_deg);
  write_text(d + "/walk.txt",
             "# eye target up fov: a walk towards the centre\n"
             + std::string(own) +
             "\n"
             "15.5,60,20 - - -     # nearer and higher, the same target\n"
             "15.5,20,15.5 15.5,0,15.5 0,0,1 60   # inside the outer sphere, looking out\n"
             "- - - -\n");
  std::string log;
  ASSERT_EQ(cli("render " + kScene + " -o " + d + "/plain.png", &log), 0) << log;
  ASSERT_EQ(cli("render " + kScene + " --path " + d + "/walk.txt -o " + d + "/walk", &log), 0) << log;
  EXPECT_NE(log.find("rendered 4 path frames -> " + d + "/walk/frame_0000.png"), std::string::npos) << log;
  for (int k = 0; k < 4; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/walk/frame_%04d.png", k);
    EXPECT_TRUE(fs::exists(d + name)) << name;
  }
  EXPECT_FALSE(fs::exists(d + "/walk/frame_0004.png"));
  const auto plain = read_file(d + "/plain.png");
  EXPECT_EQ(read_file(d + "/walk/frame_0000.png"), plain);  // the camera written out
  EXPECT_EQ(read_file(d + "/walk/frame_0003.png"), plain);  // "- - - -"
  EXPECT_NE(read_file(d + "/walk/frame_0001.png"), plain);
  EXPECT_NE(read_file(d + "/walk/frame_0002.png"), read_file(d + "/walk/frame_0001.png"));
  // The render's flags are the base the "-" fields take.
  ASSERT_EQ(cli("render " + kScene + " --eye 15.5,60,20 -o " + d + "/near.png", &log), 0) << log;
  EXPECT_EQ(read_file(d + "/walk/frame_0001.png"), read_file(d + "/near.png"));
  // rbcvr view shows the sequence as its walk-through.
  ASSERT_EQ(cli("view " + d + "/plain.png --walk " + d + "/walk --no-area -o " + d + "/page", &log), 0) << log;
  for (int k = 0; k < 4; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/page/walk/frame_%04d.png", k);
    EXPECT_TRUE(fs::exists(d + name)) << name;
  }
  const auto js = read_file(d + "/page/data/data.js");
  EXPECT_NE(std::string(js.begin(), js.end()).find("frame_0003.png"), std::string::npos);
}

TEST(RenderPath, MalformedFileRefusedNamingFileLineAndFieldNothingWritten) {
  const std::string d = test::temp_dir("path_bad");
  struct Case { std::string text, expect; };
  const Case cases[] = {
      {"- - - -\n1,2 - - -\n", "p.txt:2: field eye '1,2' is not X,Y,Z"},
      {"- - - -\n\n- 1,2,x - -\n", "p.txt:3: field target '1,2,x' is not X,Y,Z"},
      {"- - 0,0,nan -\n", "p.txt:1: field up '0,0,nan' is not X,Y,Z"},
      {"- - - 30deg\n", "p.txt:1: field fov '30deg' is not a number"},
      {"- - -\n", "p.txt:1: 3 fields, expected 4: eye target up fov"},
      {"- - - - -\n", "p.txt:1: 5 fields, expected 4"},
      {"1,2,3, - - -\n", "p.txt:1: field eye '1,2,3,' is not X,Y,Z"},
      {"# only a comment\n\n", "p.txt: no camera in the path"},
      {"- - - -\n15.5,15.5,15.5 15.5,15.5,15.5 - -\n", "p.txt:2: camera: eye (15.5, 15.5, 15.5) equals target"},
      {"- - - 200\n", "p.txt:1: camera: fov 200 degrees must be over 0.01"},
      {"- - 0,-1,0 -\n", "p.txt:1: camera: up (0, -1, 0) is parallel to the view direction"},
  };
  for (const Case& c : cases) {
    write_text(d + "/p.txt", c.text);
    std::string log;
    EXPECT_NE(cli("render " + kScene + " --path " + d + "/p.txt -o " + d + "/out", &log), 0) << c.text;
    EXPECT_NE(log.find(d + "/" + c.expect), std::string::npos) << c.text << "\n" << log;
    EXPECT_FALSE(fs::exists(d + "/out")) << c.text;
  }
  std::string log;
  EXPECT_NE(cli("render " + kScene + " --path " + d + "/missing.txt -o " + d + "/out", &log), 0);
  EXPECT_NE(log.find(d + "/missing.txt: cannot open the camera path"), std::string::npos) << log;
  write_text(d + "/ok.txt", "- - - -\n");
  for (const std::string& extra : {"--stats " + d + "/s.json", std::string("--compare-ref"), "--save-frames " + d + "/f",
                                   std::string("--repeat 2"), "--export-vectors " + d + "/v"}) {
    EXPECT_NE(cli("render " + kScene + " --path " + d + "/ok.txt " + extra + " -o " + d + "/out", &log), 0) << extra;
    EXPECT_NE(log.find("--path " + d + "/ok.txt writes only the frames"), std::string::npos) << log;
  }
  EXPECT_NE(cli("render " + kScene + " --path " + d + "/ok.txt --orbit 3 -o " + d + "/out", &log), 0);
  EXPECT_NE(log.find("give one of them"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d + "/out"));
  EXPECT_FALSE(fs::exists(d + "/s.json"));
}

// render --stats with --compare-ref carries golden against ref at frame
// resolution: the numbers render prints, which rbcvr view shows as the render's.
TEST(RenderStats, CompareRefMetricsAreInTheStatsRecord) {
  const std::string d = test::temp_dir("stats_ref");
  std::string log;
  ASSERT_EQ(cli("render synthetic:spheres:32 --size 40 --mode translucent --compare-ref --stats " + d + "/s.json -o " + d +
                    "/a.png",
                &log),
            0)
      << log;
  const auto text = read_file(d + "/s.json");
  const auto s = nlohmann::json::parse(std::string(text.begin(), text.end()));
  ASSERT_TRUE(s.contains("compare_ref")) << s.dump();
  EXPECT_EQ(s["compare_ref"]["width"].get<int>(), 40);  // the frame, not the 80x80 PNG
  EXPECT_EQ(s["compare_ref"]["height"].get<int>(), 40);
  int lines = 0;
  for (const auto& [frame, m] : s["compare_ref"]["metrics"].items()) {
    char want[160];
    std::snprintf(want, sizeof want, "ref %-9s PSNR %6.2f dB  SSIM %.4f\n", frame.c_str(), m["psnr"].get<double>(),
                  m["ssim"].get<double>());
    EXPECT_NE(log.find(want), std::string::npos) << want << log;
    ++lines;
  }
  EXPECT_GE(lines, 2);  // composed and at least one frame
  EXPECT_TRUE(s["compare_ref"]["metrics"].contains("composed"));
  // Without --compare-ref the record is as before.
  ASSERT_EQ(cli("render synthetic:spheres:32 --size 40 --stats " + d + "/t.json -o " + d + "/b.png", &log), 0) << log;
  const auto t = read_file(d + "/t.json");
  EXPECT_FALSE(nlohmann::json::parse(std::string(t.begin(), t.end())).contains("compare_ref"));
}
