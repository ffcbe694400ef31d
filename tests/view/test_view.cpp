// host_sw/view and `render --orbit`: what the page is built from, checked
// without a browser (the browser test is run_view_test.sh).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/image_io.hpp"
#include "host_sw/view/view_page.hpp"
#include "tests/support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace rbcvr {
namespace {

using test::data_path;
using test::run_command;
using test::temp_dir;

const std::string kCli = RBCVR_CLI;

std::string read_text(const std::string& p) {
  const auto b = read_file(p);
  return std::string(b.begin(), b.end());
}

void write_text(const std::string& p, const std::string& s) {
  std::ofstream(p) << s;
}

TEST(View, Base64KnownAnswers) {  // RFC 4648, section 10
  auto b = [](const std::string& s) { return base64(std::vector<uint8_t>(s.begin(), s.end())); };
  EXPECT_EQ(b(""), "");
  EXPECT_EQ(b("f"), "Zg==");
  EXPECT_EQ(b("fo"), "Zm8=");
  EXPECT_EQ(b("foo"), "Zm9v");
  EXPECT_EQ(b("foob"), "Zm9vYg==");
  EXPECT_EQ(b("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64({0xff, 0xfe, 0x00}), "//4A");
}

TEST(View, TimelineSampleIsAccepted) {
  const json t = json::parse(read_timeline(data_path("timeline_small.json")));
  EXPECT_EQ(t["format"], "rbcvr-timeline-1");
  EXPECT_EQ(t["vus"], 2);
  EXPECT_EQ(t["bus"]["fill"].size(), t["vu"][1]["idle"].size());
}

// Each broken copy of the sample is refused naming the field.
TEST(View, TimelineBadFieldsAreNamed) {
  const std::string dir = temp_dir("view_timeline");
  const json good = json::parse(read_text(data_path("timeline_small.json")));
  struct Case {
    std::function<void(json&)> breakit;
    std::string field;
  };
  const std::vector<Case> cases = {
      {[](json& j) { j["format"] = "rbcvr-timeline-2"; }, "'format'"},
      {[](json& j) { j.erase("clock_ns"); }, "'clock_ns'"},
      {[](json& j) { j["bucket_clocks"] = 0; }, "'bucket_clocks'"},
      {[](json& j) { j["vus"] = 3; }, "'vus'"},
      {[](json& j) { j["bus"].erase("status"); }, "'bus.status'"},
      {[](json& j) { j["bus"]["ray"].push_back(1); }, "'bus.ray'"},
      {[](json& j) { j["bus"]["fill"][2] = -1; }, "'bus.fill' bucket 2"},
      {[](json& j) { j["bus"]["idle"][0] = 5000; }, "'bus.idle' bucket 0"},
      {[](json& j) { j["vu"][1].erase("wait"); }, "'vu[1].wait'"},
      {[](json& j) { j["vu"].erase(1); }, "'vu'"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    json j = good;
    cases[i].breakit(j);
    const std::string p = dir + "/t" + std::to_string(i) + ".json";
    write_text(p, j.dump());
    try {
      read_timeline(p);
      ADD_FAILURE() << "case " << i << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(cases[i].field), std::string::npos) << e.what();
    }
  }
  write_text(dir + "/notjson.json", "{\"format\":");
  EXPECT_THROW(read_timeline(dir + "/notjson.json"), Error);
}

TEST(View, RunsAreFoundByName) {
  const std::string dir = temp_dir("view_runs");
  for (const char* f : {"a.png", "a.ref.png", "a.diff.png", "a.json", "a.frames", "b.png", "c.png", "c.frames"})
    write_text(dir + "/" + f, "x");
  const auto runs = runs_in_dir(dir);  // b.png has neither frames nor ref: not a render of --compare-ref/--save-frames
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].name, "a");
  EXPECT_EQ(runs[0].ref_png, dir + "/a.ref.png");
  EXPECT_EQ(runs[0].diff_png, dir + "/a.diff.png");
  EXPECT_EQ(runs[0].stats, dir + "/a.json");
  EXPECT_EQ(runs[0].frames, dir + "/a.frames");
  EXPECT_EQ(runs[1].name, "c");
  EXPECT_EQ(runs[1].ref_png, "");
  EXPECT_THROW(run_from_png(dir + "/missing.png"), Error);
  fs::create_directories(dir + "/empty");
  EXPECT_THROW(runs_in_dir(dir + "/empty"), Error);
}

// The page's sources: a directory without its libraries is refused with what to
// run; one without index.html is not taken; the source tree's web/ is found.
TEST(View, WebDirIsCheckedForItsLibraries) {
  const std::string dir = temp_dir("view_web");
  for (const char* f : {"index.html", "view.js", "view.css"}) write_text(dir + "/" + f, "x");
  try {
    find_web_dir(dir, "");
    ADD_FAILURE() << "a web dir without node_modules accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("uplot"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scripts/setup.sh"), std::string::npos) << e.what();
  }
  EXPECT_THROW(find_web_dir(dir + "/nothing", ""), Error);
  EXPECT_EQ(fs::weakly_canonical(find_web_dir("", "")), fs::weakly_canonical(std::string(RBCVR_SOURCE_DIR) + "/web"));
}

// render --orbit N: N frames; frame 0 is the plain render byte for byte, the
// others differ from it, and frame k of N is frame 2k of 2N (the same eyes).
TEST(View, OrbitFrames) {
  const std::string dir = temp_dir("view_orbit");
  const std::string scene = "synthetic:spheres:32 --size 32";
  ASSERT_EQ(run_command(kCli + " render " + scene + " -o " + dir + "/plain.png"), 0);
  std::string log;
  ASSERT_EQ(run_command(kCli + " render " + scene + " --orbit 4 -o " + dir + "/o4", &log), 0) << log;
  ASSERT_EQ(run_command(kCli + " render " + scene + " --orbit 8 -o " + dir + "/o8", &log), 0) << log;
  for (int k = 0; k < 4; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04d.png", k);
    ASSERT_TRUE(fs::exists(dir + "/o4" + name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir + "/o4/frame_0004.png"));
  EXPECT_EQ(read_file(dir + "/o4/frame_0000.png"), read_file(dir + "/plain.png"));
  const Image8 f0 = read_png(dir + "/o4/frame_0000.png"), f1 = read_png(dir + "/o4/frame_0001.png");
  EXPECT_NE(f0.data, f1.data);
  EXPECT_EQ(read_png(dir + "/o4/frame_0002.png"), read_png(dir + "/o8/frame_0004.png"));
  // One-frame outputs are refused with --orbit, and nothing is written.
  EXPECT_NE(run_command(kCli + " render " + scene + " --orbit 2 --stats " + dir + "/s.json -o " + dir + "/bad", &log),
            0);
  EXPECT_NE(log.find("--orbit"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir + "/bad"));
}

TEST(View, WritesThePage) {
  const std::string dir = temp_dir("view_page");
  std::string log;
  ASSERT_EQ(run_command(kCli + " render synthetic:spheres:32 --size 32 --compare-ref --save-frames " + dir +
                            "/r.frames --stats " + dir + "/r.json -o " + dir + "/r.png",
                        &log),
            0)
      << log;
  ASSERT_EQ(run_command(kCli + " view " + dir + " -o " + dir + "/view --timeline " + data_path("timeline_small.json"),
                        &log),
            0)
      << log;
  for (const char* f : {"index.html", "view.js", "view.css", "lib/uPlot.iife.min.js", "lib/uPlot.min.css",
                        "data/data.js", "data/frames.js", "runs/0/frame.png", "runs/0/ref.png", "runs/0/diff.png"})
    EXPECT_TRUE(fs::exists(dir + "/view/" + f)) << f;
  const std::string js = read_text(dir + "/view/data/data.js");
  const std::string prefix = "window.RBCVR_DATA = ";
  const size_t at = js.find(prefix);
  ASSERT_NE(at, std::string::npos);
  const json d = json::parse(js.substr(at + prefix.size(), js.rfind(';') - at - prefix.size()));
  ASSERT_EQ(d["runs"].size(), 1u);
  EXPECT_EQ(d["runs"][0]["name"], "r");
  EXPECT_GT(d["runs"][0]["metrics"]["ssim"].get<double>(), 0.5);
  EXPECT_EQ(d["runs"][0]["frames_size"][0], 32);
  EXPECT_EQ(d["timeline"]["vus"], 2);
  EXPECT_GT(d["area"]["devices"].size(), 3u);  // docs/area_baseline.json by default
  // The frames ride whole in frames.js: base64 of the result file.
  const std::string fj = read_text(dir + "/view/data/frames.js");
  EXPECT_NE(fj.find(base64(read_file(dir + "/r.frames"))), std::string::npos);
  // Bad input: a broken timeline fails the run and leaves no page behind.
  write_text(dir + "/bad.json", "{\"format\":\"other\"}");
  EXPECT_NE(run_command(kCli + " view " + dir + " -o " + dir + "/view2 --timeline " + dir + "/bad.json", &log), 0);
  EXPECT_NE(log.find("'format'"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir + "/view2"));
  EXPECT_NE(run_command(kCli + " view " + dir + " -o " + dir + "/view3 --plan ml-far", &log), 0);
  EXPECT_NE(log.find("--results"), std::string::npos) << log;
}

}  // namespace
}  // namespace rbcvr
