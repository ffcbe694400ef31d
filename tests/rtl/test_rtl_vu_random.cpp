// Constrained-random images, frames and rays through the Verilog unit in
// lockstep with hls::Vu, under memories of latency 1..4 and one that stalls
// (req_ready low at random) and jitters. Each run also checks every ray
// against golden_ray and asserts the coverage it promises: every raypoint
// class, all 8 octants, every skip code taken, landing with L = 0 and 4095,
// N = 1 and 4095.
#include <gtest/gtest.h>

#include <random>

#include "host_sw/golden/golden_vu.hpp"
#include "sim/rtl/lockstep.hpp"
#include "tables/weight_table.hpp"
#include "tests/rtl/random_vu_stimulus.hpp"

using namespace rbcvr;
using test::random_frame;
using test::random_image;
using test::random_ray;

namespace {

struct Coverage {
  uint64_t cls[4] = {};  // empty, discarded, below, full
  bool skip_taken[kSkipCodes] = {};
  bool octant[kOctants] = {};
  uint64_t landed_l0 = 0, landed_l4095 = 0, n1 = 0, n4095 = 0, full_length = 0, translucent_full = 0;
};

struct MemCase {
  const char* name;
  sim::IdealMemory::Config mem;
  uint32_t seed;  // rays and the RTL's randReset
};

class RtlVuRandom : public ::testing::TestWithParam<MemCase> {};

TEST_P(RtlVuRandom, LockstepWithHlsAndGolden) {
  const MemCase& mc = GetParam();
  constexpr int kImages = 12;
  constexpr int kRaysPerImage = 96;
  std::mt19937 rng(mc.seed);
  const uint8_t* w = weight_table().data();
  Coverage cov;
  uint64_t clocks = 0;
  for (int im = 0; im < kImages; ++im) {
    const RbcImage img = random_image(rng);
    const FrameParams f = random_frame(rng, img, im);
    std::vector<RayParams> rays;
    for (int i = 0; i < kRaysPerImage; ++i) rays.push_back(random_ray(rng, uint32_t(i)));
    sim::LockstepOptions opt;
    opt.mem = mc.mem;
    opt.mem.seed = mc.seed + uint32_t(im);
    opt.rtl_seed = mc.seed * 31u + uint32_t(im);
    const sim::LockstepReport rep = sim::run_lockstep(img, w, f, rays, opt);
    ASSERT_TRUE(rep.match) << mc.name << " image " << im << ": " << rep.mismatch;
    ASSERT_TRUE(rep.finished) << mc.name << " image " << im;
    ASSERT_FALSE(rep.errors) << mc.name << " image " << im;
    clocks += rep.clocks;
    for (size_t i = 0; i < rays.size(); ++i) {
      const RayParams& r = rays[i];
      const RayResult want = golden_ray(img, w, f, r, [&](const RaypointEvent& ev) {
        ++cov.cls[int(ev.cls)];
        if (ev.cls == RaypointClass::kEmpty) cov.skip_taken[element::skip(ev.element, r.octant)] = true;
        if (ev.cls == RaypointClass::kFull && f.materials[element::tag(ev.element)] == kTranslucent)
          ++cov.translucent_full;
      });
      ASSERT_EQ(rep.results[i], want) << mc.name << " image " << im << " ray " << i;
      cov.octant[r.octant] = true;
      cov.n1 += r.N == 1;
      cov.n4095 += r.N == kMaxRaypoints;
      cov.full_length += want.count.visited == uint32_t(kMaxRaypoints);
      if (want.landed) {
        cov.landed_l0 += f.landing_run == 0;
        cov.landed_l4095 += f.landing_run == kMaxRaypoints;
      }
    }
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(cov.cls[k], 100u) << "raypoint class " << k;
  for (int s = 0; s < kSkipCodes; ++s) EXPECT_TRUE(cov.skip_taken[s]) << "skip code " << s;
  for (int o = 0; o < kOctants; ++o) EXPECT_TRUE(cov.octant[o]) << "octant " << o;
  EXPECT_GT(cov.landed_l0, 3u);
  EXPECT_GT(cov.landed_l4095, 3u);
  EXPECT_GT(cov.n1, 10u);
  EXPECT_GT(cov.n4095, 10u);
  EXPECT_GT(cov.full_length, 2u);
  EXPECT_GT(cov.translucent_full, 100u);
  std::printf("[ %s ] %llu clocks in lockstep\n", mc.name, static_cast<unsigned long long>(clocks));
}

sim::IdealMemory::Config mem(int latency, int max_extra = 0, int stall_percent = 0) {
  sim::IdealMemory::Config c;
  c.latency = latency;
  c.max_extra = max_extra;
  c.stall_percent = stall_percent;
  return c;
}

INSTANTIATE_TEST_SUITE_P(Memories, RtlVuRandom,
                         ::testing::Values(MemCase{"latency1", mem(1), 101}, MemCase{"latency2", mem(2), 202},
                                           MemCase{"latency3", mem(3), 303}, MemCase{"latency4", mem(4), 404},
                                           MemCase{"stalling", mem(1, 6, 40), 505}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
