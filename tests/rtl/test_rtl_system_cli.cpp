// The RTL from the command line: `rbcvr cosim` on a known-answer directory
// (the whole card with one and two VUs, with faults, --lockstep, -o written
// atomically and byte for byte, the statistics printed), its one-line errors
// (missing directory, missing or short files, a results.bin that does not
// match), and `rbcvr render --backend rtl` giving golden's image byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "host_sw/common/file_io.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

const std::string kCli = RBCVR_CLI;

int cli(const std::string& args, std::string* log) { return test::run_command(kCli + " " + args + " 2>&1", log); }

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

TEST(RtlSystemCli, CosimMatchesTheKnownAnswersAndGolden) {
  const std::string dir = test::vectors_dir("surface");
  const std::string out = test::temp_dir("cosim_cli") + "/results.bin";
  for (const std::string& flags : {std::string("--vus 1"), std::string("--vus 2 --seed 3"),
                                   std::string("--vus 2 --seed 4 --faults")}) {
    std::string log;
    ASSERT_EQ(cli("cosim " + dir + " " + flags + " -q -o " + out, &log), 0) << log;
    EXPECT_NE(log.find(" rays byte for byte"), std::string::npos) << log;
    EXPECT_NE(log.find(" rays equal"), std::string::npos) << log;
    EXPECT_NE(log.find("hit ratio"), std::string::npos) << log;
    EXPECT_NE(log.find("ms at 33 MHz"), std::string::npos) << log;
    EXPECT_NE(log.find("line fills"), std::string::npos) << log;
    EXPECT_NE(log.find("ray writes"), std::string::npos) << log;
    EXPECT_NE(log.find("idle"), std::string::npos) << log;
    if (flags.find("--faults") != std::string::npos) {
      EXPECT_NE(log.find("faults: host memory retries"), std::string::npos) << log;
    }
    EXPECT_EQ(read_file(out), read_file(dir + "/results.bin")) << flags;
  }
  // No leftovers of the atomic write beside the output.
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(out).parent_path()))
    EXPECT_EQ(e.path().filename(), "results.bin") << e.path();
}

TEST(RtlSystemCli, CosimLockstep) {
  std::string log;
  ASSERT_EQ(cli("cosim " + test::vectors_dir("mixed") + " --lockstep", &log), 0) << log;
  EXPECT_NE(log.find("lockstep: no difference in "), std::string::npos) << log;
  EXPECT_NE(log.find(" rays byte for byte"), std::string::npos) << log;
}

uint64_t clocks_of(const std::string& log) {
  const size_t at = log.find("\nclocks ");
  return at == std::string::npos ? 0 : std::stoull(log.substr(at + 8));
}

// A short host latency timer cuts the host's ray bursts for a waiting line
// fill: the same answers in fewer clocks (the mip frame: 118,320 against
// 125,812), and a timer of 0 is refused by name.
TEST(RtlSystemCli, CosimHostLatencyTimer) {
  const std::string dir = test::vectors_dir("mip");
  std::string full, short_lt;
  ASSERT_EQ(cli("cosim " + dir + " -q", &full), 0) << full;
  ASSERT_EQ(cli("cosim " + dir + " -q --host-latency-timer 4", &short_lt), 0) << short_lt;
  EXPECT_NE(short_lt.find("latency timer 4"), std::string::npos) << short_lt;
  EXPECT_NE(short_lt.find(" rays byte for byte"), std::string::npos) << short_lt;
  EXPECT_NE(short_lt.find(" rays equal"), std::string::npos) << short_lt;
  ASSERT_GT(clocks_of(full), 0u) << full;
  EXPECT_LT(clocks_of(short_lt), clocks_of(full)) << short_lt;
  std::string log;
  EXPECT_EQ(cli("cosim " + dir + " -q --host-latency-timer 0", &log), 1);
  EXPECT_NE(log.find("--host-latency-timer"), std::string::npos) << log;
  EXPECT_EQ(lines(log), 1) << log;
}

TEST(RtlSystemCli, CosimProgressGoesToStderr) {
  std::string log;
  ASSERT_EQ(test::run_command(kCli + " cosim " + test::vectors_dir("mip") + " 2>&1 >/dev/null", &log), 0) << log;
  // mip is about 100k clocks: at most one progress line, and nothing else on stderr.
  EXPECT_LE(lines(log), 1) << log;
}

TEST(RtlSystemCli, CosimErrorsAreOneLine) {
  const std::string tmp = test::temp_dir("cosim_cli_errors");
  std::string log;
  EXPECT_EQ(cli("cosim " + tmp + "/nowhere", &log), 1);
  EXPECT_NE(log.find("rbcvr: error:"), std::string::npos) << log;
  EXPECT_EQ(lines(log), 1) << log;

  // A directory without rays.bin.
  const std::string src = test::vectors_dir("blend");
  const std::string d1 = tmp + "/no_rays";
  std::filesystem::create_directories(d1);
  std::filesystem::copy_file(src + "/frame.json", d1 + "/frame.json");
  EXPECT_EQ(cli("cosim " + d1 + " --scene " + test::data_path("vectors/scene.rbc"), &log), 1);
  EXPECT_NE(log.find("rays.bin"), std::string::npos) << log;
  EXPECT_EQ(lines(log), 1) << log;

  // results.bin of another frame: a count mismatch, one line.
  const std::string d2 = tmp + "/mismatch";
  std::filesystem::create_directories(d2);
  std::filesystem::copy_file(src + "/frame.json", d2 + "/frame.json");
  std::filesystem::copy_file(src + "/rays.bin", d2 + "/rays.bin");
  auto res = read_file(test::vectors_dir("surface") + "/results.bin");
  res.resize(res.size() / 2);
  write_file_atomic(d2 + "/results.bin", res);
  EXPECT_EQ(cli("cosim " + d2 + " --scene " + test::data_path("vectors/scene.rbc"), &log), 1);
  EXPECT_NE(log.find("results.bin"), std::string::npos) << log;
  EXPECT_EQ(lines(log), 1) << log;

  // A results.bin with the right count and one wrong ray: the run says
  // where, and exits 1 with the error as its last line.
  auto wrong = read_file(src + "/results.bin");
  wrong[32 * 10 + 20] ^= 1;  // ray 10's O
  write_file_atomic(d2 + "/results.bin", wrong);
  EXPECT_EQ(cli("cosim -q " + d2 + " --scene " + test::data_path("vectors/scene.rbc"), &log), 1);
  EXPECT_NE(log.find("results.bin: 1 of "), std::string::npos) << log;
  EXPECT_NE(log.find("first ray 10"), std::string::npos) << log;
  EXPECT_NE(log.find("golden: "), std::string::npos) << log;
  EXPECT_NE(log.find("rbcvr: error: cosim: the RTL's results differ from results.bin"), std::string::npos) << log;
}

TEST(RtlSystemCli, RenderWithTheRtlBackendGivesGoldensImage) {
  const std::string tmp = test::temp_dir("render_rtl");
  const std::string scene = test::data_path("vectors/scene.rbc");
  std::string log;
  ASSERT_EQ(cli("render " + scene + " --size 32 -o " + tmp + "/golden.png", &log), 0) << log;
  ASSERT_EQ(cli("render " + scene + " --size 32 --backend rtl --vus 2 -o " + tmp + "/rtl.png", &log), 0) << log;
  EXPECT_NE(log.find("modeled rtl:"), std::string::npos) << log;
  EXPECT_NE(log.find("hit ratio"), std::string::npos) << log;
  EXPECT_EQ(read_file(tmp + "/rtl.png"), read_file(tmp + "/golden.png"));
  ASSERT_EQ(cli("render " + scene + " --size 32 --mode mip --backend rtl --vus 1 -o " + tmp + "/rtl_mip.png", &log), 0)
      << log;
  ASSERT_EQ(cli("render " + scene + " --size 32 --mode mip -o " + tmp + "/golden_mip.png", &log), 0) << log;
  EXPECT_EQ(read_file(tmp + "/rtl_mip.png"), read_file(tmp + "/golden_mip.png"));
  ASSERT_EQ(cli("render " + scene + " --size 32 --backend rtl-vu -o " + tmp + "/rtl_vu.png", &log), 0) << log;
  EXPECT_EQ(read_file(tmp + "/rtl_vu.png"), read_file(tmp + "/golden.png"));
}

}  // namespace
