// The frame over time (RtlSystemOptions::timeline_bucket, `rbcvr cosim
// --timeline`): every bucket's bus kinds and each VU's states sum to the
// bucket's clocks, the sums over the buckets are the frame's counters (bus
// cycles by kind, VU idle and wait clocks, clocks), recording changes no
// result and no clock, the JSON carries exactly the recorded numbers, and
// the command line's file agrees with the totals it prints.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numeric>
#include <regex>

#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "tables/weight_table.hpp"
#include "tests/rtl/card_configs.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

uint64_t sum(const std::vector<uint32_t>& v) { return std::accumulate(v.begin(), v.end(), uint64_t(0)); }

struct FrameRun {
  sim::RtlSystemStats st;
  std::vector<RayResult> results;
};

FrameRun run(const std::string& frame, int config, uint64_t bucket, bool faults = false) {
  const std::string dir = test::vectors_dir(frame);
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  sim::RtlSystemOptions opt = test::card_options(config);
  opt.timeline_bucket = bucket;
  opt.faults = faults;
  opt.seed = faults ? 5 : 0;
  sim::RtlSystem sys(opt);
  sys.load_volume(img);
  FrameRun r;
  r.st = sys.run_frame(weight_table().data(), tv.frame, tv.rays, r.results);
  return r;
}

void expect_consistent(const sim::RtlSystemStats& st, uint64_t bucket, int vus, const std::string& what) {
  const sim::RtlTimeline& t = st.timeline;
  ASSERT_EQ(t.bucket_clocks, bucket) << what;
  EXPECT_EQ(t.clocks, st.clocks) << what;
  EXPECT_EQ(t.vus, vus) << what;
  const size_t n = t.buckets();
  ASSERT_EQ(n, (st.clocks + bucket - 1) / bucket) << what;
  for (const auto& v : t.bus) ASSERT_EQ(v.size(), n) << what;
  for (int u = 0; u < vus; ++u)
    for (const auto& v : t.vu[u]) ASSERT_EQ(v.size(), n) << what;
  uint64_t all = 0;
  for (size_t i = 0; i < n; ++i) {
    uint64_t b = 0;
    for (const auto& v : t.bus) b += v[i];
    const uint64_t want = i + 1 < n ? bucket : st.clocks - bucket * (n - 1);
    ASSERT_EQ(b, want) << what << " bucket " << i;
    for (int u = 0; u < vus; ++u) {
      uint64_t s = 0;
      for (const auto& v : t.vu[u]) s += v[i];
      ASSERT_EQ(s, want) << what << " VU " << u << " bucket " << i;
    }
    all += b;
  }
  EXPECT_EQ(all, st.clocks) << what;
  using K = sim::BusKind;
  EXPECT_EQ(sum(t.bus[int(K::kFill)]), st.bus.fills) << what;
  EXPECT_EQ(sum(t.bus[int(K::kRay)]), st.bus.ray_writes) << what;
  EXPECT_EQ(sum(t.bus[int(K::kResult)]), st.bus.result_reads) << what;
  EXPECT_EQ(sum(t.bus[int(K::kStatus)]), st.bus.polls) << what;
  EXPECT_EQ(sum(t.bus[int(K::kOther)]), st.bus.other) << what;
  EXPECT_EQ(sum(t.bus[int(K::kIdle)]), st.bus.idle) << what;
  for (int u = 0; u < vus; ++u) {
    EXPECT_EQ(sum(t.vu[u][int(sim::VuState::kIdle)]), st.vu_idle_clocks[u]) << what << " VU " << u;
    EXPECT_EQ(sum(t.vu[u][int(sim::VuState::kWait)]), st.vu_wait_clocks[u]) << what << " VU " << u;
  }
}

// Every board configuration, with a bucket that does not divide the frame
// (a short last bucket) and with bus faults; the same results and clocks as
// without the timeline.
TEST(RtlTimeline, BucketsSumToTheFrameCounters) {
  for (const int config : {1, 2, 4}) {
    for (const bool faults : {false, true}) {
      const std::string what = std::string(test::card_config_name(config)) + (faults ? " faults" : "");
      const FrameRun plain = run("mixed", config, 0, faults);
      const FrameRun tl = run("mixed", config, 997, faults);
      EXPECT_EQ(plain.st.timeline.buckets(), 0u) << what << ": recorded without timeline_bucket";
      EXPECT_EQ(pack_results(tl.results), pack_results(plain.results)) << what;
      EXPECT_EQ(tl.st.clocks, plain.st.clocks) << what;
      EXPECT_EQ(tl.st.bus.fills, plain.st.bus.fills) << what;
      EXPECT_EQ(tl.st.vu_wait_clocks[0], plain.st.vu_wait_clocks[0]) << what;
      expect_consistent(tl.st, 997, config == 1 ? 1 : 2, what);
      // Misses make the VUs wait; both kinds of host traffic are there.
      EXPECT_GT(tl.st.vu_wait_clocks[0], 0u) << what;
      EXPECT_GT(tl.st.bus.fills, 0u) << what;
      EXPECT_GT(tl.st.bus.ray_writes, 0u) << what;
      EXPECT_GT(tl.st.bus.result_reads, 0u) << what;
    }
  }
}

// A VU waits for an element only beyond an uncontended hit's round trip
// (kVuHitRoundTrip: every hit of a lone VU takes exactly that many clocks at
// the cache device's pins; a miss 20 or more, 21 without a bus wait). So on
// one VU without bus faults each miss waits 14 clocks at least, and no more
// than its fill's bus clocks, its wait for the bus and a few cache-side
// clocks: counting a hit's clocks as waiting would add 10,000 clocks here.
TEST(RtlTimeline, OneVuWaitsForItsMisses) {
  const FrameRun r = run("mixed", 1, 4096);
  ASSERT_GT(r.st.misses, 1000u);
  ASSERT_GT(r.st.hits, 10000u);
  const uint64_t wait = r.st.vu_wait_clocks[0];
  EXPECT_GE(wait, 14 * r.st.misses);
  EXPECT_LE(wait, r.st.bus.fills + r.st.fill_wait_clocks + 8 * r.st.misses);
}

TEST(RtlTimeline, JsonCarriesTheTimeline) {
  const FrameRun r = run("mixed", 2, 1000);
  const nlohmann::json j = nlohmann::json::parse(sim::timeline_json(r.st.timeline));
  EXPECT_EQ(j["format"], "rbcvr-timeline-1");
  EXPECT_EQ(j["clock_ns"], 30);
  EXPECT_EQ(j["bucket_clocks"], 1000);
  EXPECT_EQ(j["clocks"], r.st.clocks);
  EXPECT_EQ(j["vus"], 2);
  const char* const bus[] = {"fill", "ray", "result", "status", "other", "idle"};
  ASSERT_EQ(j["bus"].size(), 6u);
  for (int k = 0; k < sim::kBusKinds; ++k)
    EXPECT_EQ(j["bus"][bus[k]].get<std::vector<uint32_t>>(), r.st.timeline.bus[k]) << bus[k];
  const char* const vu[] = {"busy", "wait", "idle"};
  ASSERT_EQ(j["vu"].size(), 2u);
  for (int u = 0; u < 2; ++u) {
    ASSERT_EQ(j["vu"][u].size(), 3u);
    for (int k = 0; k < sim::kVuStates; ++k)
      EXPECT_EQ(j["vu"][u][vu[k]].get<std::vector<uint32_t>>(), r.st.timeline.vu[u][k]) << "VU " << u << " " << vu[k];
  }
}

uint64_t printed(const std::string& log, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex(pattern))) return ~uint64_t(0);
  return std::stoull(m[1].str());
}

// `rbcvr cosim --timeline`: the file's totals are the counters the run prints.
TEST(RtlTimeline, CosimWritesTheTimeline) {
  const std::string path = test::temp_dir("cosim_timeline") + "/timeline.json";
  std::string log;
  ASSERT_EQ(test::run_command(std::string(RBCVR_CLI) + " cosim " + test::vectors_dir("mip") + " -q --timeline " +
                                  path + " --timeline-bucket 2048 2>&1",
                              &log),
            0)
      << log;
  const nlohmann::json j = nlohmann::json::parse(read_file(path));
  EXPECT_EQ(j["bucket_clocks"], 2048);
  auto total = [&](const nlohmann::json& a) {
    uint64_t s = 0;
    for (const auto& v : a) s += v.get<uint64_t>();
    return s;
  };
  EXPECT_EQ(j["clocks"].get<uint64_t>(), printed(log, "\nclocks ([0-9]+)")) << log;
  EXPECT_EQ(total(j["bus"]["fill"]), printed(log, "line fills ([0-9]+) \\(")) << log;
  EXPECT_EQ(total(j["bus"]["ray"]), printed(log, "ray writes ([0-9]+)")) << log;
  EXPECT_EQ(total(j["bus"]["result"]), printed(log, "result reads ([0-9]+)")) << log;
  EXPECT_EQ(total(j["bus"]["status"]), printed(log, "status polls ([0-9]+)")) << log;
  EXPECT_EQ(total(j["bus"]["other"]), printed(log, "config/other ([0-9]+)")) << log;
  EXPECT_EQ(total(j["bus"]["idle"]), printed(log, "\\), idle ([0-9]+)")) << log;
  EXPECT_EQ(total(j["vu"][0]["idle"]), printed(log, "VU without a ray ([0-9]+)")) << log;
  EXPECT_EQ(total(j["vu"][1]["idle"]), printed(log, "VU without a ray [0-9]+ and ([0-9]+)")) << log;
  EXPECT_EQ(total(j["vu"][0]["wait"]), printed(log, "waiting for an element ([0-9]+)")) << log;
  EXPECT_EQ(total(j["vu"][1]["wait"]), printed(log, "waiting for an element [0-9]+ and ([0-9]+)")) << log;
  // --lockstep runs no bus: refused in one line, naming the option.
  EXPECT_EQ(test::run_command(std::string(RBCVR_CLI) + " cosim " + test::vectors_dir("mip") +
                                  " --lockstep --timeline " + path + " 2>&1",
                              &log),
            1);
  EXPECT_NE(log.find("--timeline"), std::string::npos) << log;
}

}  // namespace
