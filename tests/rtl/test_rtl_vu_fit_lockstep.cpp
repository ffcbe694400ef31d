// The 30 ns VU (rtl/vu_fit, rbcvr_vu_fit) in lockstep with its HLS twin
// hls::VuFit<Stats>, for Stats 0, 1 and 2 (Vrbcvr_vu_fit, _stats, _record):
// every output field compared every clock, on the four known-answer frames
// and on the constrained-random stimulus (random_vu_stimulus.hpp) under
// memories of latency 1..4 and a stalling, jittery one, and with a host that
// holds results back (res_ready low at random). The RTL powers up random
// (randReset). Each run's results also equal golden_ray (with the counters
// its Stats keeps), and a planted difference is caught.
#include <gtest/gtest.h>

#include <random>

#include "hls/vu_fit.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "sim/clock_loop.hpp"
#include "sim/rtl/lockstep.hpp"
#include "tables/weight_table.hpp"
#include "tests/rtl/random_vu_stimulus.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

// The counters a Stats variant keeps; the others read 0.
RayResult kept(RayResult r, int stats) {
  if (stats == 1) return r;
  const RayCounters all = r.count;
  r.count = RayCounters{};
  if (stats == 2) {
    r.count.visited = all.visited;
    r.count.empty = all.empty;
  }
  return r;
}

struct Frame {
  std::string dir;
  TestVectors tv;
  RbcImage img;
};

Frame load(const std::string& name) {
  Frame f{test::vectors_dir(name), {}, {}};
  f.tv = read_vectors(f.dir);
  f.img = read_rbc(resolve_rbc_path(f.dir, f.tv));
  return f;
}

// --- Known-answer frames -----------------------------------------------------

class RtlVuFitLockstepVectors : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(RtlVuFitLockstepVectors, EveryOutputEveryClock) {
  const auto& [name, stats] = GetParam();
  const Frame f = load(name);
  const uint8_t* w = weight_table().data();
  sim::LockstepOptions opt;
  opt.rtl_seed = 17u + uint32_t(stats);
  const sim::LockstepReport rep = sim::run_lockstep_fit(stats, f.img, w, f.tv.frame, f.tv.rays, opt);
  ASSERT_TRUE(rep.match) << name << ": " << rep.mismatch;
  ASSERT_TRUE(rep.finished) << name;
  EXPECT_FALSE(rep.errors) << name;
  for (size_t i = 0; i < f.tv.rays.size(); ++i)
    ASSERT_EQ(rep.results[i], kept(golden_ray(f.img, w, f.tv.frame, f.tv.rays[i]), stats)) << name << " ray " << i;
  if (stats != 0) {
    EXPECT_EQ(pack_results(rep.results), read_file(f.dir + "/results.bin"));
  }
  std::printf("[ %s Stats %d ] %llu clocks in lockstep\n", name.c_str(), stats,
              static_cast<unsigned long long>(rep.clocks));
}

INSTANTIATE_TEST_SUITE_P(Frames, RtlVuFitLockstepVectors,
                         ::testing::Combine(::testing::Values("surface", "mip", "mixed", "blend"),
                                            ::testing::Values(0, 1, 2)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_stats" + std::to_string(std::get<1>(info.param));
                         });

// --- Constrained-random frames ------------------------------------------------

struct MemCase {
  const char* name;
  int latency, max_extra, stall_percent;
  uint32_t seed;
  int res_stall_percent = 0;  // the host withholds res_ready
};

sim::LockstepOptions options(const MemCase& mc, int image) {
  sim::LockstepOptions opt;
  opt.mem.latency = mc.latency;
  opt.mem.max_extra = mc.max_extra;
  opt.mem.stall_percent = mc.stall_percent;
  opt.mem.seed = mc.seed + uint32_t(image);
  opt.res_stall_percent = mc.res_stall_percent;
  opt.res_seed = mc.seed * 7u + uint32_t(image);
  return opt;
}

class RtlVuFitLockstepRandom : public ::testing::TestWithParam<MemCase> {};

// Each image runs in all three variants; the coverage the stimulus promises
// is asserted over the run.
TEST_P(RtlVuFitLockstepRandom, EveryOutputEveryClock) {
  const MemCase& mc = GetParam();
  constexpr int kImages = 6;
  constexpr int kRaysPerImage = 64;
  std::mt19937 rng(mc.seed);
  const uint8_t* w = weight_table().data();
  uint64_t cls[4] = {}, clocks = 0, landed = 0, n4095 = 0, held = 0;
  bool skip_taken[kSkipCodes] = {};
  for (int im = 0; im < kImages; ++im) {
    const RbcImage img = test::random_image(rng, {20, 8, 16});
    const FrameParams f = test::random_frame(rng, img, im);
    std::vector<RayParams> rays;
    for (int i = 0; i < kRaysPerImage; ++i) rays.push_back(test::random_ray(rng, uint32_t(i)));
    std::vector<RayResult> want;
    for (const RayParams& r : rays) {
      want.push_back(golden_ray(img, w, f, r, [&](const RaypointEvent& ev) {
        ++cls[int(ev.cls)];
        if (ev.cls == RaypointClass::kEmpty) skip_taken[element::skip(ev.element, r.octant)] = true;
      }));
      landed += want.back().landed;
      n4095 += r.N == kMaxRaypoints;
    }
    for (int stats : {0, 1, 2}) {
      sim::LockstepOptions opt = options(mc, im);
      opt.rtl_seed = mc.seed * 31u + uint32_t(im * 3 + stats);
      // Observes (changes nothing): the clocks a result waits for the host.
      opt.corrupt = [&](uint64_t, const hls::VuOut& out, hls::VuIn& in) { held += out.res_valid && !in.res_ready; };
      const sim::LockstepReport rep = sim::run_lockstep_fit(stats, img, w, f, rays, opt);
      const std::string what = std::string(mc.name) + " image " + std::to_string(im) + " Stats " +
                               std::to_string(stats);
      ASSERT_TRUE(rep.match) << what << ": " << rep.mismatch;
      ASSERT_TRUE(rep.finished) << what;
      ASSERT_FALSE(rep.errors) << what;
      clocks += rep.clocks;
      for (size_t i = 0; i < rays.size(); ++i) ASSERT_EQ(rep.results[i], kept(want[i], stats)) << what << " ray " << i;
    }
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(cls[k], 50u) << "raypoint class " << k;
  for (int s = 0; s < kSkipCodes; ++s) EXPECT_TRUE(skip_taken[s]) << "skip code " << s;
  EXPECT_GT(landed, 10u);
  EXPECT_GT(n4095, 10u);
  if (mc.res_stall_percent > 0) {
    EXPECT_GT(held, 100u) << "clocks a result waited";
  }
  std::printf("[ %s ] %llu clocks in lockstep\n", mc.name, static_cast<unsigned long long>(clocks));
}

INSTANTIATE_TEST_SUITE_P(Memories, RtlVuFitLockstepRandom,
                         ::testing::Values(MemCase{"latency1", 1, 0, 0, 111}, MemCase{"latency2", 2, 0, 0, 222},
                                           MemCase{"latency3", 3, 0, 0, 333}, MemCase{"latency4", 4, 0, 0, 444},
                                           MemCase{"stalling", 1, 6, 40, 555},
                                           MemCase{"result_backpressure", 2, 0, 0, 666, 90},
                                           MemCase{"stalling_backpressure", 1, 6, 40, 777, 80}),
                         [](const auto& info) { return std::string(info.param.name); });

// The k+1 unit and hls::Vu on the same stimulus with the result port held
// back, which the other suites' hosts never do (they take every result at
// once): a ray then ends into a result register freed in the same clock.
TEST(RtlLockstepResultBackpressure, KPlusOneUnitOnTheRandomStimulus) {
  const MemCase mc{"k+1 backpressure", 2, 3, 20, 888, 85};
  std::mt19937 rng(mc.seed);
  const uint8_t* w = weight_table().data();
  uint64_t held = 0;
  for (int im = 0; im < 6; ++im) {
    const RbcImage img = test::random_image(rng, {20, 8, 16});
    const FrameParams f = test::random_frame(rng, img, im);
    std::vector<RayParams> rays;
    for (int i = 0; i < 64; ++i) rays.push_back(test::random_ray(rng, uint32_t(i)));
    sim::LockstepOptions opt = options(mc, im);
    opt.rtl_seed = 41u + uint32_t(im);
    // Observes (changes nothing): the clocks a result waits for the host.
    opt.corrupt = [&](uint64_t, const hls::VuOut& out, hls::VuIn& in) { held += out.res_valid && !in.res_ready; };
    const sim::LockstepReport rep = sim::run_lockstep(img, w, f, rays, opt);
    ASSERT_TRUE(rep.ok()) << "image " << im << ": " << rep.mismatch;
    for (size_t i = 0; i < rays.size(); ++i) ASSERT_EQ(rep.results[i], golden_ray(img, w, f, rays[i])) << "ray " << i;
  }
  EXPECT_GT(held, 100u) << "clocks a result waited";
}

// --- The comparison is live ----------------------------------------------------

// One flipped bit of the decision vector in one element on the RTL side: the
// PROM address register differs on the next clock, and the run stops there.
TEST(RtlVuFitLockstep, CatchesACorruptedElement) {
  Frame f = load("surface");
  f.tv.rays.resize(40);
  for (int stats : {0, 1, 2}) {
    uint64_t corrupted_at = 0;
    sim::LockstepOptions opt;
    opt.corrupt = [&](uint64_t clock, const hls::VuOut&, hls::VuIn& in) {
      if (corrupted_at == 0 && clock > 200 && in.rsp_valid) {
        corrupted_at = clock;
        in.rsp_data = in.rsp_data.to_uint() ^ 0x00100000u;  // D[4], in both D[7:0] and D[11:4]
      }
    };
    const sim::LockstepReport rep = sim::run_lockstep_fit(stats, f.img, weight_table().data(), f.tv.frame,
                                                          f.tv.rays, opt);
    ASSERT_NE(corrupted_at, 0u);
    EXPECT_FALSE(rep.ok());
    EXPECT_EQ(rep.mismatch_clock, corrupted_at + 1) << rep.mismatch;
    EXPECT_EQ(rep.mismatch.rfind("clock " + std::to_string(corrupted_at + 1) + ": prom_addr rtl=", 0), 0u)
        << rep.mismatch;
    EXPECT_EQ(rep.clocks, rep.mismatch_clock) << "the run stops at the first difference";
  }
}

// A result pop withheld from the hls side: its result register stays full, so
// res_valid differs on the next clock.
TEST(RtlVuFitLockstep, CatchesAWithheldResultHandshake) {
  Frame f = load("blend");
  f.tv.rays.resize(10);
  uint64_t corrupted_at = 0;
  sim::LockstepOptions opt;
  opt.corrupt_side = sim::Side::kHls;
  opt.corrupt = [&](uint64_t clock, const hls::VuOut& out, hls::VuIn& in) {
    if (corrupted_at == 0 && out.res_valid) {
      corrupted_at = clock;
      in.res_ready = false;
    }
  };
  const sim::LockstepReport rep = sim::run_lockstep_fit(2, f.img, weight_table().data(), f.tv.frame, f.tv.rays, opt);
  ASSERT_NE(corrupted_at, 0u);
  ASSERT_FALSE(rep.match);
  EXPECT_EQ(rep.mismatch_clock, corrupted_at + 1) << rep.mismatch;
}

// A clean lockstep run agrees with the hls twin alone in the project's clock
// loop (run_clocked, one ideal memory): results, clocks and element requests.
TEST(RtlVuFitLockstep, AgreesWithTheTwinRunAlone) {
  Frame f = load("mixed");
  f.tv.rays.resize(120);
  const uint8_t* w = weight_table().data();
  const sim::LockstepReport rep = sim::run_lockstep_fit(1, f.img, w, f.tv.frame, f.tv.rays);
  ASSERT_TRUE(rep.ok()) << rep.mismatch;
  hls::VuFit<1> hv;
  sim::IdealPorts mem(f.img, f.tv.frame.base, sim::IdealMemory::Config{});
  std::vector<RayResult> alone(f.tv.rays.size());
  const sim::LoopStats st = sim::run_clocked(&hv, 1, mem, w, f.tv.frame, f.tv.rays.data(), f.tv.rays.size(),
                                             alone.data(), sim::default_max_clocks(f.tv.rays.size()));
  ASSERT_TRUE(st.finished);
  EXPECT_FALSE(st.errors);
  EXPECT_EQ(rep.results, alone);
  EXPECT_EQ(rep.clocks, st.clocks);
  EXPECT_EQ(rep.requests, mem.requests());
}

}  // namespace
