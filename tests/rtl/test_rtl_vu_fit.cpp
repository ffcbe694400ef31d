// The 30 ns VU (rtl/vu_fit, rbcvr_vu_fit; docs/area.md "Beside the paper")
// renders what golden renders: the four known-answer frames and
// constrained-random frames through sim::run_clocked with ideal memories of
// latency 1..4 and a stalling, jittery one. With the statistics counters
// (Stats = 1) every result field equals golden; without them (Stats = 0, the
// variant measured for the XC4013) every field but the counters, which are 0.
// It takes k + 3 clocks a raypoint where rbcvr_vu takes k + 1, measured.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "sim/clock_loop.hpp"
#include "sim/rtl/rtl_vu.hpp"
#include "sim/rtl/rtl_vu_fit.hpp"
#include "tables/weight_table.hpp"
#include "tests/rtl/random_vu_stimulus.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

struct UnitRun {
  std::vector<RayResult> results;
  sim::LoopStats stats;
  uint64_t bad_addresses = 0;
};

template <class Unit>
UnitRun run_unit(Unit& vu, const RbcImage& img, const FrameParams& f, const std::vector<RayParams>& rays,
             const sim::IdealMemory::Config& mem) {
  UnitRun r;
  r.results.assign(rays.size(), RayResult{});
  sim::IdealPorts ports(img, f.base, mem);
  r.stats = sim::run_clocked(&vu, 1, ports, weight_table().data(), f, rays.data(), rays.size(), r.results.data(),
                             sim::clock_limit(rays.size(), 8));
  r.bad_addresses = ports.bad_addresses();
  return r;
}

UnitRun run_fit(bool stats, uint32_t seed, const RbcImage& img, const FrameParams& f, const std::vector<RayParams>& rays,
            const sim::IdealMemory::Config& mem) {
  sim::RtlVuFit::Options o;
  o.stats = stats;
  o.seed = seed;
  sim::RtlVuFit vu(o);
  return run_unit(vu, img, f, rays, mem);
}

// Every field the image depends on: id, accumulators, opaque register, landed.
bool same_pixel(const RayResult& a, const RayResult& b) {
  for (int t = 0; t < kMaterials; ++t)
    if (a.acc[t] != b.acc[t]) return false;
  return a.id == b.id && a.opaque == b.opaque && a.landed == b.landed;
}

void expect_clean(const UnitRun& r, const std::string& what) {
  EXPECT_TRUE(r.stats.finished) << what;
  EXPECT_FALSE(r.stats.errors) << what << ": an error flag (multiplier hazard or protocol)";
  EXPECT_EQ(r.bad_addresses, 0u) << what;
}

// --- Known-answer frames -----------------------------------------------------

class VuFitVectors : public ::testing::TestWithParam<std::tuple<std::string, bool>> {};

TEST_P(VuFitVectors, RendersTheKnownAnswers) {
  const auto& [frame, stats] = GetParam();
  const std::string dir = test::vectors_dir(frame);
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  sim::IdealMemory::Config mem;  // latency 2
  const UnitRun r = run_fit(stats, 11, img, tv.frame, tv.rays, mem);
  expect_clean(r, frame);
  ASSERT_EQ(r.results.size(), tv.results.size());
  size_t bad = 0;
  for (size_t i = 0; i < r.results.size(); ++i) {
    const RayResult want = golden_ray(img, weight_table().data(), tv.frame, tv.rays[i]);
    RayResult got = r.results[i];
    if (!stats) {
      EXPECT_EQ(got.count, RayCounters{}) << frame << " ray " << i << ": no counters, so 0";
      got.count = want.count;
    }
    if (!(got == want) && ++bad <= 3) ADD_FAILURE() << frame << " ray " << i << " differs from golden_ray";
    if (!same_pixel(r.results[i], tv.results[i]) && ++bad <= 3)
      ADD_FAILURE() << frame << " ray " << i << " differs from results.bin";
  }
  EXPECT_EQ(bad, 0u);
  if (stats) {
    EXPECT_EQ(pack_results(r.results), read_file(dir + "/results.bin"));
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, VuFitVectors,
                         ::testing::Combine(::testing::Values("surface", "mip", "mixed", "blend"), ::testing::Bool()),
                         [](const auto& info) {
                           return std::get<0>(info.param) + (std::get<1>(info.param) ? "_stats" : "_nostats");
                         });

TEST(VuFitVectors, WithoutSkipCodesTheSamePixels) {
  const std::string dir = test::vectors_dir("mixed");
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = without_skips(read_rbc(resolve_rbc_path(dir, tv)));
  const UnitRun r = run_fit(false, 3, img, tv.frame, tv.rays, sim::IdealMemory::Config{});
  expect_clean(r, "mixed without skips");
  for (size_t i = 0; i < r.results.size(); ++i) ASSERT_TRUE(same_pixel(r.results[i], tv.results[i])) << "ray " << i;
}

// --- Constrained-random frames ------------------------------------------------

// The shared stimulus (random_vu_stimulus.hpp), with edges up to 22 and dC > Cu too.
RbcImage random_image(std::mt19937& rng) { return test::random_image(rng, {20, 8, 16}); }

RayParams random_ray(std::mt19937& rng, uint32_t i) {
  RayParams r = test::random_ray(rng, i);
  r.id = i * 7u + 1u;
  return r;
}

struct MemCase {
  const char* name;
  int latency, max_extra, stall_percent;
  uint32_t seed;
};

class VuFitRandom : public ::testing::TestWithParam<MemCase> {};

TEST_P(VuFitRandom, EqualsGoldenWithAndWithoutCounters) {
  const MemCase& mc = GetParam();
  std::mt19937 rng(mc.seed);
  sim::IdealMemory::Config mem;
  mem.latency = mc.latency;
  mem.max_extra = mc.max_extra;
  mem.stall_percent = mc.stall_percent;
  uint64_t classes[4] = {}, landed = 0, skips_taken = 0;
  for (int im = 0; im < 6; ++im) {
    const RbcImage img = random_image(rng);
    const FrameParams f = test::random_frame(rng, img, im);
    std::vector<RayParams> rays;
    for (int i = 0; i < 64; ++i) rays.push_back(random_ray(rng, uint32_t(i)));
    mem.seed = mc.seed + uint32_t(im);
    for (bool stats : {true, false}) {
      const UnitRun r = run_fit(stats, mc.seed * 13u + uint32_t(im), img, f, rays, mem);
      const std::string what = std::string(mc.name) + " image " + std::to_string(im) + (stats ? " stats" : "");
      expect_clean(r, what);
      ASSERT_TRUE(r.stats.finished) << what;
      for (size_t i = 0; i < rays.size(); ++i) {
        const RayResult want = golden_ray(img, weight_table().data(), f, rays[i], [&](const RaypointEvent& ev) {
          if (!stats) return;
          ++classes[int(ev.cls)];
          if (ev.cls == RaypointClass::kEmpty && element::skip(ev.element, rays[i].octant) != 0) ++skips_taken;
        });
        RayResult got = r.results[i];
        if (!stats) {
          ASSERT_EQ(got.count, RayCounters{}) << what << " ray " << i;
          got.count = want.count;
        }
        ASSERT_EQ(got, want) << what << " ray " << i;
        if (!stats) landed += want.landed;
      }
    }
  }
  // The runs reach what they claim to test.
  for (int k = 0; k < 4; ++k) EXPECT_GT(classes[k], 50u) << "raypoint class " << k;
  EXPECT_GT(skips_taken, 50u);
  EXPECT_GT(landed, 10u);
}

INSTANTIATE_TEST_SUITE_P(Memories, VuFitRandom,
                         ::testing::Values(MemCase{"latency1", 1, 0, 0, 71}, MemCase{"latency2", 2, 0, 0, 72},
                                           MemCase{"latency3", 3, 0, 0, 73}, MemCase{"latency4", 4, 0, 0, 74},
                                           MemCase{"stalling", 1, 6, 40, 75}),
                         [](const auto& info) { return std::string(info.param.name); });

// --- Clocks a raypoint ------------------------------------------------------

// One ray through an image of empty elements with skip code 0: every raypoint
// is fetched, none lands, so the clocks grow by exactly the loop's period per
// raypoint. Measured as the difference of two ray lengths (the register
// writes and the pipeline drain cancel).
template <class MakeUnit>
uint64_t clocks_per_raypoint(MakeUnit make, int latency) {
  RbcImage img;
  img.nx = img.ny = img.nz = 8;
  img.map = AddressMap::for_dims(8, 8, 8);
  img.slots.assign(img.map.slots(), 0u);  // Cu = 0, skip codes 0
  FrameParams f;
  f.map = img.map;
  f.landing_run = 0;
  sim::IdealMemory::Config mem;
  mem.latency = latency;
  uint64_t clocks[2] = {};
  const uint16_t lengths[2] = {100, 1100};
  for (int k = 0; k < 2; ++k) {
    RayParams r;
    r.X = r.Y = r.Z = 0x20000;
    r.dX = 0x100;  // a long way inside the volume
    r.N = lengths[k];
    auto vu = make();
    const UnitRun run = run_unit(vu, img, f, {r}, mem);
    EXPECT_TRUE(run.stats.finished);
    EXPECT_EQ(run.results[0].count.visited, r.N);
    clocks[k] = run.stats.clocks;
  }
  const uint64_t delta = clocks[1] - clocks[0];
  EXPECT_EQ(delta % (lengths[1] - lengths[0]), 0u) << delta;
  return delta / (lengths[1] - lengths[0]);
}

TEST(VuFitClocks, KPlusThreeAgainstKPlusOne) {
  for (int k = 1; k <= 4; ++k) {
    const uint64_t fit = clocks_per_raypoint(
        [] {
          sim::RtlVuFit::Options o;
          o.stats = true;
          return sim::RtlVuFit(o);
        },
        k);
    const uint64_t base = clocks_per_raypoint([] { return sim::RtlVu(); }, k);
    EXPECT_EQ(fit, uint64_t(k + 3)) << "memory latency " << k;
    EXPECT_EQ(base, uint64_t(k + 1)) << "memory latency " << k;
    std::printf("[ latency %d ] rbcvr_vu_fit %llu clocks a raypoint, rbcvr_vu %llu\n", k,
                static_cast<unsigned long long>(fit), static_cast<unsigned long long>(base));
  }
}

// Random power-up state (randReset) does not reach the results after reset.
TEST(VuFitReset, PowerUpStateDoesNotMatter) {
  const std::string dir = test::vectors_dir("surface");
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  std::vector<RayParams> rays(tv.rays.begin(), tv.rays.begin() + 64);
  const UnitRun zero = run_fit(true, 0, img, tv.frame, rays, sim::IdealMemory::Config{});
  for (uint32_t seed : {1u, 99u, 12345u}) {
    const UnitRun r = run_fit(true, seed, img, tv.frame, rays, sim::IdealMemory::Config{});
    expect_clean(r, "seed " + std::to_string(seed));
    EXPECT_EQ(r.results, zero.results) << "seed " << seed;
    EXPECT_EQ(r.stats.clocks, zero.stats.clocks) << "seed " << seed;
  }
}

}  // namespace
