// The whole card (rbcvr_top) on the simulated PCI bus, on the four
// known-answer frames: results.bin byte for byte with the skip codes as
// stored, the same pixels with them forced to 0, with one VU, two VUs and
// two VUs with the hit-under-miss cache controller, from a random power-up
// state; every clock checked by the protocol monitor.
// Also: the card enumerates and says how many VUs it has, every ray comes
// back exactly once, the FST trace opens, and the stats add up.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "tables/weight_table.hpp"
#include "tests/rtl/card_configs.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

struct Frame {
  TestVectors tv;
  RbcImage img;
  std::vector<uint8_t> results_bin;
};

Frame load_frame(const std::string& name, bool strip_skips) {
  Frame f;
  const std::string dir = test::vectors_dir(name);
  f.tv = read_vectors(dir);
  f.img = read_rbc(resolve_rbc_path(dir, f.tv));
  if (strip_skips) f.img = without_skips(f.img);
  f.results_bin = read_file(dir + "/results.bin");
  return f;
}

// Card configurations (tests/rtl/card_configs.hpp): the board with 1 and 2
// VUs, the k+1 card with 2 VUs and hit-under-miss (3), the board with the
// fill queue (4).
class RtlSystemVectors : public ::testing::TestWithParam<std::tuple<std::string, int, bool>> {};

TEST_P(RtlSystemVectors, KnownAnswers) {
  const auto& [name, config, strip_skips] = GetParam();
  const Frame f = load_frame(name, strip_skips);
  sim::RtlSystemOptions opt = test::card_options(config);
  opt.seed = 17 + uint32_t(config);  // random power-up registers and cache SRAM
  sim::RtlSystem sys(opt);
  sys.load_volume(f.img);
  std::vector<RayResult> got;
  const sim::RtlSystemStats st = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got);
  ASSERT_TRUE(st.finished);
  ASSERT_EQ(got.size(), f.tv.rays.size());
  EXPECT_EQ(st.rays, f.tv.rays.size());
  if (!strip_skips) {
    EXPECT_EQ(pack_results(got), f.results_bin) << name << ": results.bin differs";
  } else {
    uint64_t visited = 0, known = 0;
    for (size_t i = 0; i < got.size(); ++i) {
      RayResult pixel = f.tv.results[i];
      pixel.count = got[i].count;
      EXPECT_TRUE(same_record(pixel, got[i])) << name << " ray " << i;
      visited += got[i].count.visited;
      known += f.tv.results[i].count.visited;
    }
    EXPECT_GT(visited, known) << "forcing the skip codes to 0 must visit more raypoints";
  }
  // The stats: every lookup is a hit or a miss, and every miss a line fill
  // of the bus (13 clocks of bus ownership at least: address phase, 7 wait
  // states, 4 data phases, turnaround).
  EXPECT_EQ(st.hits + st.misses, st.fetches);
  EXPECT_GT(st.misses, 0u);
  EXPECT_GE(st.fetches, st.raypoints);
  EXPECT_GE(st.bus.fills, 13 * st.misses);
  EXPECT_GT(st.bus.ray_writes, 0u);
  EXPECT_GT(st.bus.result_reads, 0u);
  EXPECT_EQ(st.bus.total(), st.clocks);
  EXPECT_EQ(st.host_retries, 0u) << "the host only does what STATUS allows: nothing is retried";
}

INSTANTIATE_TEST_SUITE_P(Frames, RtlSystemVectors,
                         ::testing::Combine(::testing::Values("surface", "mip", "mixed", "blend"),
                                            ::testing::ValuesIn(test::kCardConfigs), ::testing::Bool()),
                         [](const auto& info) {
                           const int c = std::get<1>(info.param);
                           return std::get<0>(info.param) + "_" + test::card_config_name(c) +
                                  (std::get<2>(info.param) ? "_noskip" : "_skips");
                         });

// The one-eval clock (the default: the card's falling-edge eval skipped,
// sim/rtl/verilated_harness.hpp) against the two evals a clock a trace
// takes: every card configuration, from a random power-up, with the bus
// models' random faults, a frame stopped in the middle, a reset and a whole
// frame: the same results, the same clock counts and bus cycles, the same
// cache lookups at the same clocks.
TEST(RtlSystem, OneEvalClockIsTheTwoEvalClock) {
  const Frame f = load_frame("mixed", false);
  for (const int config : test::kCardConfigs) {
    struct Run {
      std::vector<RayResult> results;
      std::vector<sim::RtlSystemStats> stats;
      std::vector<sim::CacheLookup> lookups;
      uint64_t clock = 0;
    } run[2];
    for (int two = 0; two < 2; ++two) {
      sim::RtlSystemOptions opt = test::card_options(config);
      opt.seed = 23 + uint32_t(config);
      opt.faults = true;
      opt.record_lookups = true;
      opt.two_eval_clock = two == 1;
      sim::RtlSystem sys(opt);
      sys.load_volume(f.img);
      std::vector<RayResult> part;
      run[two].stats.push_back(sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, part, 1500));
      sys.reset();
      run[two].stats.push_back(sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, run[two].results));
      run[two].lookups = sys.lookups();
      run[two].clock = sys.clock();
    }
    const std::string name = test::card_config_name(config);
    EXPECT_EQ(pack_results(run[0].results), f.results_bin) << name;
    EXPECT_EQ(pack_results(run[1].results), f.results_bin) << name;
    EXPECT_EQ(run[0].clock, run[1].clock) << name;
    ASSERT_EQ(run[0].stats.size(), run[1].stats.size());
    for (size_t i = 0; i < run[0].stats.size(); ++i) {
      const sim::RtlSystemStats &a = run[0].stats[i], &b = run[1].stats[i];
      EXPECT_EQ(a.finished, b.finished) << name << " frame " << i;
      EXPECT_EQ(a.clocks, b.clocks) << name << " frame " << i;
      EXPECT_EQ(a.rays, b.rays) << name << " frame " << i;
      EXPECT_EQ(a.raypoints, b.raypoints) << name << " frame " << i;
      EXPECT_EQ(a.fetches, b.fetches) << name << " frame " << i;
      EXPECT_EQ(a.hits, b.hits) << name << " frame " << i;
      EXPECT_EQ(a.bus.fills, b.bus.fills) << name << " frame " << i;
      EXPECT_EQ(a.bus.ray_writes, b.bus.ray_writes) << name << " frame " << i;
      EXPECT_EQ(a.bus.result_reads, b.bus.result_reads) << name << " frame " << i;
      EXPECT_EQ(a.bus.polls, b.bus.polls) << name << " frame " << i;
      EXPECT_EQ(a.bus.other, b.bus.other) << name << " frame " << i;
      EXPECT_EQ(a.bus.idle, b.bus.idle) << name << " frame " << i;
      EXPECT_EQ(a.host_transactions, b.host_transactions) << name << " frame " << i;
      EXPECT_EQ(a.host_retries, b.host_retries) << name << " frame " << i;
      EXPECT_EQ(a.memory_wait_states, b.memory_wait_states) << name << " frame " << i;
      EXPECT_EQ(a.fill_wait_clocks, b.fill_wait_clocks) << name << " frame " << i;
      EXPECT_EQ(a.vu_idle_clocks[0], b.vu_idle_clocks[0]) << name << " frame " << i;
      EXPECT_EQ(a.vu_idle_clocks[1], b.vu_idle_clocks[1]) << name << " frame " << i;
    }
    EXPECT_FALSE(run[0].stats[0].finished) << name << ": the first frame stops in the middle";
    ASSERT_EQ(run[0].lookups.size(), run[1].lookups.size()) << name;
    EXPECT_GT(run[0].lookups.size(), 0u) << name;
    for (size_t i = 0; i < run[0].lookups.size(); ++i) {
      const sim::CacheLookup &a = run[0].lookups[i], &b = run[1].lookups[i];
      ASSERT_TRUE(a.clock == b.clock && a.hit == b.hit && a.block.x == b.block.x && a.block.y == b.block.y &&
                  a.block.z == b.block.z)
          << name << ": lookup " << i << " at clock " << a.clock << " / " << b.clock;
    }
  }
}

TEST(RtlSystem, FramesInARowKeepTheCacheAndGiveTheSameResults) {
  const Frame f = load_frame("surface", false);
  sim::RtlSystem sys;
  sys.load_volume(f.img);
  std::vector<RayResult> first, second;
  const sim::RtlSystemStats a = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, first);
  const sim::RtlSystemStats b = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, second);
  EXPECT_EQ(pack_results(first), f.results_bin);
  EXPECT_EQ(pack_results(second), f.results_bin);
  // The valid flags are cleared once per volume, not per frame: the second
  // frame finds the first one's blocks. On the board this small frame is
  // bound by the host's ray and result traffic, so the hits need not make
  // it shorter; they never make it longer.
  EXPECT_GT(b.hits, a.hits);
  EXPECT_LE(b.clocks, a.clocks);
  // A new volume invalidates: the same frame is as cold as the first one.
  sys.load_volume(f.img);
  std::vector<RayResult> third;
  const sim::RtlSystemStats c = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, third);
  EXPECT_EQ(pack_results(third), f.results_bin);
  EXPECT_EQ(c.misses, a.misses);
}

// The board's cache device with the fill queue: a second VU's miss no longer
// waits for the first fill's answer and its look-up again, so the same frame
// (same answers, the same misses within a few) takes fewer clocks and leaves
// the bus idle less; the line fills themselves cost the bus the same.
TEST(RtlSystem, TheFillQueueGivesTheSameFrameInFewerClocks) {
  const Frame f = load_frame("mixed", false);
  sim::RtlSystemStats st[2];
  for (int fq = 0; fq < 2; ++fq) {
    sim::RtlSystemOptions opt;
    opt.fill_queue = fq == 1;
    sim::RtlSystem sys(opt);
    sys.load_volume(f.img);
    std::vector<RayResult> got;
    st[fq] = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got);
    ASSERT_TRUE(st[fq].finished);
    EXPECT_EQ(pack_results(got), f.results_bin) << (fq ? "fill queue" : "board");
  }
  EXPECT_LT(st[1].clocks, st[0].clocks);
  EXPECT_LT(st[1].bus.idle, st[0].bus.idle);
  EXPECT_NEAR(double(st[1].misses), double(st[0].misses), 0.02 * double(st[0].misses));
  std::printf("mixed, 2 VUs: board %llu clocks, with the fill queue %llu (%.1f%% fewer)\n",
              static_cast<unsigned long long>(st[0].clocks), static_cast<unsigned long long>(st[1].clocks),
              100.0 * (1.0 - double(st[1].clocks) / double(st[0].clocks)));
}

// The host that waits for INTA# and the host that polls STATUS give the same
// results; the interrupt-driven one reads STATUS about once an event, so it
// spends fewer bus clocks on it.
TEST(RtlSystem, InterruptsAndPollingGiveTheSameResults) {
  const Frame f = load_frame("mixed", false);
  sim::RtlSystemStats st[2];
  for (int poll = 0; poll < 2; ++poll) {
    sim::RtlSystemOptions opt;
    opt.interrupts = poll == 0;
    opt.seed = 5;
    sim::RtlSystem sys(opt);
    sys.load_volume(f.img);
    std::vector<RayResult> got;
    st[poll] = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got);
    ASSERT_TRUE(st[poll].finished);
    EXPECT_EQ(pack_results(got), f.results_bin) << (poll ? "polling" : "interrupts");
  }
  EXPECT_LT(st[0].bus.polls, st[1].bus.polls);
  EXPECT_LE(st[0].bus.polls, 5 * (2 * f.tv.rays.size() + 8)) << "about one STATUS read (5 clocks) an event";
}

TEST(RtlSystem, EveryRayGoesToTheVusInTurnAndComesBackOnce) {
  // Ray ids are the issue index here, so an extra, lost or repeated ray
  // would show as a wrong id at its index.
  const Frame f = load_frame("mixed", false);
  std::vector<RayParams> rays = f.tv.rays;
  for (size_t i = 0; i < rays.size(); ++i) rays[i].id = uint32_t(i) * 7 + 3;
  sim::RtlSystem sys;
  sys.load_volume(f.img);
  std::vector<RayResult> got;
  sys.run_frame(weight_table().data(), f.tv.frame, rays, got);
  ASSERT_EQ(got.size(), rays.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].id, rays[i].id);
    RayResult want = f.tv.results[i];
    want.id = rays[i].id;
    EXPECT_TRUE(same_record(got[i], want)) << "ray " << i;
  }
}

TEST(RtlSystem, EmptyFrameAndOneRay) {
  const Frame f = load_frame("surface", false);
  sim::RtlSystem sys(sim::RtlSystemOptions{.vus = 1});
  sys.load_volume(f.img);
  std::vector<RayResult> got;
  const sim::RtlSystemStats none = sys.run_frame(weight_table().data(), f.tv.frame, {}, got);
  EXPECT_TRUE(none.finished);
  EXPECT_TRUE(got.empty());
  const std::vector<RayParams> one = {f.tv.rays[f.tv.rays.size() / 2]};
  sys.run_frame(weight_table().data(), f.tv.frame, one, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(same_record(got[0], f.tv.results[f.tv.rays.size() / 2]));
}

TEST(RtlSystem, RunsWithoutAVolumeOrWeightsAreErrors) {
  sim::RtlSystem sys;
  std::vector<RayResult> got;
  EXPECT_NE(test::error_of([&] { sys.run_frame(weight_table().data(), FrameParams{}, {}, got); }).find("no volume"),
            std::string::npos);
  EXPECT_NE(test::error_of([] { sim::RtlSystem s(sim::RtlSystemOptions{.vus = 3}); }).find("1 or 2"),
            std::string::npos);
}

// A trace of a card, and every signal of its saved GTKWave view in it.
void expect_trace_has_view(sim::RtlCard card, const std::string& view_file) {
  const Frame f = load_frame("blend", false);
  const std::string dir = test::temp_dir(std::string("rtl_system_trace_") + sim::rtl_card_name(card));
  const std::string path = dir + "/card.fst";
  {
    sim::RtlSystemOptions opt;
    opt.card = card;
    opt.trace_path = path;
    sim::RtlSystem sys(opt);
    sys.load_volume(f.img);
    std::vector<RayParams> few(f.tv.rays.begin(), f.tv.rays.begin() + 40);
    std::vector<RayResult> got;
    sys.run_frame(weight_table().data(), f.tv.frame, few, got);
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
  // fst2vcd (GTKWave's) reads it back, and every signal of the saved view
  // (sim/rtl/VIEW) is in it.
  if (test::run_command("command -v fst2vcd >/dev/null") != 0) GTEST_SKIP() << "fst2vcd not installed";
  const std::string vcd = dir + "/card.vcd";
  ASSERT_EQ(test::run_command("fst2vcd " + path + " > " + vcd), 0);
  std::set<std::string> names;
  {
    std::ifstream in(vcd);
    std::vector<std::string> scope;
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream w(line);
      std::string tok;
      w >> tok;
      if (tok == "$scope") {
        std::string kind, name;
        w >> kind >> name;
        scope.push_back(name);
      } else if (tok == "$upscope") {
        if (!scope.empty()) scope.pop_back();
      } else if (tok == "$var") {
        std::string type, width, id, name, range;
        w >> type >> width >> id >> name >> range;
        std::string full;
        for (const std::string& sc : scope) full += sc + ".";
        names.insert(full + name + (range.size() && range[0] == '[' ? range : ""));
      } else if (tok == "$enddefinitions") {
        break;
      }
    }
  }
  ASSERT_GT(names.size(), 1000u);
  std::ifstream view(std::string(RBCVR_SOURCE_DIR) + "/sim/rtl/" + view_file);
  ASSERT_TRUE(view.good());
  std::string line;
  int signals = 0;
  while (std::getline(view, line)) {
    if (line.rfind("rbcvr_top.", 0) != 0) continue;
    ++signals;
    EXPECT_TRUE(names.count(line)) << view_file << " names " << line << ", which the trace does not have";
  }
  EXPECT_GT(signals, 40);
}

TEST(RtlSystem, WritesAnFstTraceOfTheBoard) { expect_trace_has_view(sim::RtlCard::kBoard, "rbcvr.gtkw"); }

TEST(RtlSystem, WritesAnFstTraceOfTheK1Card) { expect_trace_has_view(sim::RtlCard::kK1, "rbcvr_k1.gtkw"); }

TEST(RtlSystem, ProgressIsReported) {
  const Frame f = load_frame("mip", false);
  sim::RtlSystemOptions opt;
  size_t calls = 0, last_done = 0;
  opt.progress_every = 4096;
  opt.progress = [&](const sim::RtlProgress& p) {
    ++calls;
    EXPECT_GE(p.rays_done, last_done);
    EXPECT_EQ(p.rays_total, f.tv.rays.size());
    last_done = p.rays_done;
  };
  sim::RtlSystem sys(opt);
  sys.load_volume(f.img);
  std::vector<RayResult> got;
  const sim::RtlSystemStats st = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got);
  EXPECT_GE(calls, st.clocks / 4096 - 1);
  EXPECT_GT(last_done, 0u);
}

TEST(RtlSystem, TheClockLimitEndsARunWithAnError) {
  const Frame f = load_frame("mip", false);
  sim::RtlSystemOptions opt;
  opt.max_clocks = 5000;
  sim::RtlSystem sys(opt);
  sys.load_volume(f.img);
  std::vector<RayResult> got;
  const std::string e = test::error_of([&] { sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got); });
  EXPECT_NE(e.find("did not finish in 5000 clocks"), std::string::npos) << e;
}

}  // namespace
