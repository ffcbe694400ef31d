// rbcvr table1 --clocked: the board's clocked system model's frame clocks
// beside the transaction-level model, and with --rtl the board co-simulated
// beside both, through the CLI on a small synthetic scene.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "tests/support.hpp"

using namespace rbcvr;

TEST(Table1Clocked, PrintsClockedRowsForOneAndTwoVus) {
  std::string log;
  const int rc = test::run_command(std::string(RBCVR_CLI) +
                                       " table1 synthetic:spheres:40 --size 48 --sweep 2 --clocked --threads 2",
                                   &log);
  ASSERT_EQ(rc, 0) << log;
  ASSERT_NE(log.find("The board: clocked system model"), std::string::npos) << log;
  // | view | VUs | clocks | clocked ms | Hz | hit % | model ms | model Hz |
  const std::regex row(R"(\| (far|magnified)[^|]*\| ([12]) \| (\d+) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+)% \| ([0-9.]+) \|)");
  std::istringstream in(log);
  std::string line;
  int rows = 0;
  unsigned long long clocks[2][2] = {{0, 0}, {0, 0}};
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const int view = m[1] == "far" ? 0 : 1, vus = std::stoi(m[2]);
    clocks[view][vus - 1] = std::stoull(m[3]);
    EXPECT_GT(std::stod(m[7]), 0.0) << line;  // the model's time is there too
    ++rows;
  }
  EXPECT_EQ(rows, 4) << log;
  for (int v = 0; v < 2; ++v) {
    EXPECT_GT(clocks[v][0], 0u);
    // A second unit overlaps processing with the other's fills: never slower.
    EXPECT_LE(clocks[v][1], clocks[v][0]) << "view " << v;
  }
}

// --rtl adds the board's co-simulated time to every row, and the ratio of the
// model to it, which is the model's error on that view.
TEST(Table1Clocked, RtlColumnsAreTheBoardsCoSimulatedFrame) {
  std::string log;
  const int rc = test::run_command(std::string(RBCVR_CLI) + " table1 synthetic:spheres:32 --size 32 --sweep 2 --rtl", &log);
  if (rc != 0 && log.find("built without the Verilator models") != std::string::npos)
    GTEST_SKIP() << "no RTL in this build";
  ASSERT_EQ(rc, 0) << log;
  // ... | model ms | model Hz | rtl ms | rtl Hz | clocked / rtl |
  const std::regex row(
      R"(\| (far|magnified)[^|]*\| ([12]) \| \d+ \| ([0-9.]+) \|[^|]*\|[^|]*\|[^|]*\|[^|]*\| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \|)");
  std::istringstream in(log);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const double clocked = std::stod(m[3]), rtl = std::stod(m[4]), ratio = std::stod(m[6]);
    EXPECT_GT(rtl, 0.0) << line;
    EXPECT_NEAR(ratio, clocked / rtl, 0.06) << line;  // the printed ratio is of the printed times (0.1 ms rounding)
    // The model tracks the board it models (docs/timing.md): within a quarter on every row.
    EXPECT_NEAR(ratio, 1.0, 0.25) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4) << log;
}
