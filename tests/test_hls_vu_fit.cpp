// hls::VuFit, the HLS twin of the 30 ns VU (rtl/vu_fit), renders what golden
// renders: the four known-answer frames and constrained-random frames through
// sim::run_clocked with ideal memories of latency 1..4 and a stalling,
// jittery one, for each Stats variant (1: every result field equals
// golden_ray; 2: the record counters visited and empty, the others 0; 0: no
// counters). It takes k + 3 clocks a raypoint, every raypoint class alike,
// where hls::Vu takes k + 1, measured. Clock for clock against the RTL:
// tests/rtl/test_rtl_vu_fit_lockstep.cpp.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "hls/vu.hpp"
#include "hls/vu_fit.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "sim/clock_loop.hpp"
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
UnitRun run_unit(const RbcImage& img, const FrameParams& f, const std::vector<RayParams>& rays,
                 const sim::IdealMemory::Config& mem) {
  Unit vu;
  UnitRun r;
  r.results.assign(rays.size(), RayResult{});
  sim::IdealPorts ports(img, f.base, mem);
  r.stats = sim::run_clocked(&vu, 1, ports, weight_table().data(), f, rays.data(), rays.size(), r.results.data(),
                             sim::clock_limit(rays.size(), 8));
  r.bad_addresses = ports.bad_addresses();
  return r;
}

UnitRun run_fit(int stats, const RbcImage& img, const FrameParams& f, const std::vector<RayParams>& rays,
                const sim::IdealMemory::Config& mem) {
  if (stats == 1) return run_unit<hls::VuFit<1>>(img, f, rays, mem);
  if (stats == 2) return run_unit<hls::VuFit<2>>(img, f, rays, mem);
  return run_unit<hls::VuFit<0>>(img, f, rays, mem);
}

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

class HlsVuFitVectors : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(HlsVuFitVectors, RendersTheKnownAnswers) {
  const auto& [frame, stats] = GetParam();
  const std::string dir = test::vectors_dir(frame);
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  const UnitRun r = run_fit(stats, img, tv.frame, tv.rays, sim::IdealMemory::Config{});
  expect_clean(r, frame);
  ASSERT_EQ(r.results.size(), tv.results.size());
  size_t bad = 0;
  for (size_t i = 0; i < r.results.size(); ++i) {
    const RayResult want = kept(golden_ray(img, weight_table().data(), tv.frame, tv.rays[i]), stats);
    if (!(r.results[i] == want) && ++bad <= 3) ADD_FAILURE() << frame << " ray " << i << " differs from golden_ray";
    if (!same_pixel(r.results[i], tv.results[i]) && ++bad <= 3)
      ADD_FAILURE() << frame << " ray " << i << " differs from results.bin";
  }
  EXPECT_EQ(bad, 0u);
  // results.bin carries visited and empty: Stats 1 and 2 give it byte for byte.
  if (stats != 0) {
    EXPECT_EQ(pack_results(r.results), read_file(dir + "/results.bin"));
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, HlsVuFitVectors,
                         ::testing::Combine(::testing::Values("surface", "mip", "mixed", "blend"),
                                            ::testing::Values(0, 1, 2)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_stats" + std::to_string(std::get<1>(info.param));
                         });

TEST(HlsVuFitVectorsNoSkips, WithoutSkipCodesTheSamePixels) {
  const std::string dir = test::vectors_dir("mixed");
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = without_skips(read_rbc(resolve_rbc_path(dir, tv)));
  const UnitRun r = run_fit(2, img, tv.frame, tv.rays, sim::IdealMemory::Config{});
  expect_clean(r, "mixed without skips");
  for (size_t i = 0; i < r.results.size(); ++i) ASSERT_TRUE(same_pixel(r.results[i], tv.results[i])) << "ray " << i;
}

// --- Constrained-random frames ------------------------------------------------

struct MemCase {
  const char* name;
  int latency, max_extra, stall_percent;
  uint32_t seed;
};

class HlsVuFitRandom : public ::testing::TestWithParam<MemCase> {};

TEST_P(HlsVuFitRandom, EqualsGoldenInEveryVariant) {
  const MemCase& mc = GetParam();
  std::mt19937 rng(mc.seed);
  sim::IdealMemory::Config mem;
  mem.latency = mc.latency;
  mem.max_extra = mc.max_extra;
  mem.stall_percent = mc.stall_percent;
  uint64_t classes[4] = {}, landed = 0, skips_taken = 0;
  for (int im = 0; im < 6; ++im) {
    const RbcImage img = test::random_image(rng, {20, 8, 16});
    const FrameParams f = test::random_frame(rng, img, im);
    std::vector<RayParams> rays;
    for (int i = 0; i < 64; ++i) {
      rays.push_back(test::random_ray(rng, uint32_t(i)));
      rays.back().id = uint32_t(i) * 7u + 1u;
    }
    mem.seed = mc.seed + uint32_t(im);
    std::vector<RayResult> want;
    for (const RayParams& ray : rays) {
      want.push_back(golden_ray(img, weight_table().data(), f, ray, [&](const RaypointEvent& ev) {
        ++classes[int(ev.cls)];
        if (ev.cls == RaypointClass::kEmpty && element::skip(ev.element, ray.octant) != 0) ++skips_taken;
      }));
      landed += want.back().landed;
    }
    for (int stats : {1, 2, 0}) {
      const UnitRun r = run_fit(stats, img, f, rays, mem);
      const std::string what = std::string(mc.name) + " image " + std::to_string(im) + " Stats " +
                               std::to_string(stats);
      expect_clean(r, what);
      ASSERT_TRUE(r.stats.finished) << what;
      for (size_t i = 0; i < rays.size(); ++i) ASSERT_EQ(r.results[i], kept(want[i], stats)) << what << " ray " << i;
    }
  }
  // The runs reach what they claim to test.
  for (int k = 0; k < 4; ++k) EXPECT_GT(classes[k], 50u) << "raypoint class " << k;
  EXPECT_GT(skips_taken, 50u);
  EXPECT_GT(landed, 10u);
}

INSTANTIATE_TEST_SUITE_P(Memories, HlsVuFitRandom,
                         ::testing::Values(MemCase{"latency1", 1, 0, 0, 81}, MemCase{"latency2", 2, 0, 0, 82},
                                           MemCase{"latency3", 3, 0, 0, 83}, MemCase{"latency4", 4, 0, 0, 84},
                                           MemCase{"stalling", 1, 6, 40, 85}),
                         [](const auto& info) { return std::string(info.param.name); });

// --- Clocks a raypoint ------------------------------------------------------

// One ray through an 8^3 image whose every element is `element`, so that
// every raypoint is of one class and none lands: the clocks grow by exactly
// the loop's period per raypoint. Measured as the difference of two ray
// lengths (the register writes and the pipeline drain cancel).
template <class Unit>
uint64_t clocks_per_raypoint(uint32_t element, const FrameParams& frame, int latency, RaypointClass cls) {
  RbcImage img;
  img.nx = img.ny = img.nz = 8;
  img.map = AddressMap::for_dims(8, 8, 8);
  img.slots.assign(img.map.slots(), element);
  FrameParams f = frame;
  f.map = img.map;
  sim::IdealMemory::Config mem;
  mem.latency = latency;
  uint64_t clocks[2] = {};
  const uint16_t lengths[2] = {100, 1100};
  for (int k = 0; k < 2; ++k) {
    RayParams r;
    r.X = r.Y = r.Z = 0x20000;
    r.dX = 0x100;  // a long way inside the volume
    r.N = lengths[k];
    const UnitRun run = run_unit<Unit>(img, f, {r}, mem);
    EXPECT_TRUE(run.stats.finished);
    const RayResult want = golden_ray(img, weight_table().data(), f, r);
    EXPECT_EQ(run.results[0], want);
    const uint32_t of_class[4] = {want.count.empty, want.count.discarded, want.count.below, want.count.full};
    EXPECT_EQ(of_class[int(cls)], r.N) << "every raypoint of class " << int(cls);
    clocks[k] = run.stats.clocks;
  }
  const uint64_t delta = clocks[1] - clocks[0];
  EXPECT_EQ(delta % (lengths[1] - lengths[0]), 0u) << delta;
  return delta / (lengths[1] - lengths[0]);
}

TEST(HlsVuFitClocks, KPlusThreeForEveryClassAgainstKPlusOne) {
  FrameParams f;
  f.landing_run = 0;
  f.threshold = 20;
  f.materials[0] = kTranslucent;  // tag 0: full or below
  f.materials[1] = 0;             // tag 1: discarded
  struct Class {
    const char* name;
    uint32_t element;
    RaypointClass cls;
  } classes[] = {
      {"empty", 0x00000000u, RaypointClass::kEmpty},
      {"discarded", 0x10000080u, RaypointClass::kDiscarded},
      {"below", 0x00000010u, RaypointClass::kBelow},
      {"full", 0x00FF00C8u, RaypointClass::kFull},
  };
  for (const Class& c : classes) {
    for (int k = 1; k <= 4; ++k) {
      const uint64_t fit = clocks_per_raypoint<hls::VuFit<1>>(c.element, f, k, c.cls);
      const uint64_t base = clocks_per_raypoint<hls::Vu>(c.element, f, k, c.cls);
      EXPECT_EQ(fit, uint64_t(k + 3)) << c.name << ", memory latency " << k;
      EXPECT_EQ(base, uint64_t(k + 1)) << c.name << ", memory latency " << k;
      std::printf("[ %-9s latency %d ] hls::VuFit %llu clocks a raypoint, hls::Vu %llu\n", c.name, k,
                  static_cast<unsigned long long>(fit), static_cast<unsigned long long>(base));
    }
  }
}

}  // namespace
