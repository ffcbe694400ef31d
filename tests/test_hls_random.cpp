// Constrained-random rays and code elements through the clocked unit, compared
// field for field (all five counters included) with golden_ray. Fixed seeds;
// the coverage the brief asks for is asserted, not hoped for.
#include <gtest/gtest.h>

#include <random>

#include "host_sw/golden/golden_vu.hpp"
#include "hls/vu.hpp"
#include "sim/hls/hls_backend.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

struct Coverage {
  uint64_t cls[4] = {0, 0, 0, 0};
  bool skip_code[8] = {};
  bool octant[8] = {};
  uint64_t landed = 0, landed_l0 = 0, landed_l4095 = 0, n4095 = 0, n1 = 0;
  uint64_t translucent_full = 0, rays = 0;
};

RbcImage random_image(std::mt19937& rng) {
  RbcImage img;
  img.nx = uint16_t(3 + rng() % 30);
  img.ny = uint16_t(3 + rng() % 30);
  img.nz = uint16_t(3 + rng() % 30);
  img.map = AddressMap::for_dims(img.nx, img.ny, img.nz);
  img.slots.resize(img.map.slots());
  const uint32_t empty_pct = 20 + rng() % 60;
  for (uint32_t& e : img.slots) {
    const uint32_t r = rng();
    if (rng() % 100 < empty_pct) {
      e = r & ~0xFFu;  // every skip code, random high bits
    } else {
      e = r;
      if ((e & 0xFFu) == 0) e |= 1 + rng() % 255;
      if (rng() % 8 == 0) e = (e & ~0xFFFFu) | 0xFFu | (rng() % 2 ? 0xFF00u : 0u);  // Cu=255, dC 0 or 255
    }
  }
  return img;
}

FrameParams random_frame(std::mt19937& rng, const RbcImage& img) {
  FrameParams f;
  f.base = rng();
  f.map = img.map;
  const uint32_t tsel = rng() % 4;
  f.threshold = uint8_t(tsel == 0 ? 0 : tsel == 1 ? 255 : rng() % 256);
  const uint32_t lsel = rng() % 4;
  f.landing_run = uint16_t(lsel == 0 ? 0 : lsel == 1 ? 4095 : rng() % 4096);
  for (int t = 0; t < kMaterials; ++t) f.materials[t] = uint8_t(rng() % 4);
  return f;
}

int32_t signed24(uint32_t r) { return int32_t(r << 8) >> 8; }

RayParams random_ray(std::mt19937& rng, uint32_t id) {
  RayParams r;
  r.id = id;
  r.X = rng() & 0xFFFFFFu;
  r.Y = rng() & 0xFFFFFFu;
  r.Z = rng() & 0xFFFFFFu;
  const uint32_t scale = rng() % 3;  // small, voxel-sized, or any 24-bit step
  auto step = [&] {
    const uint32_t v = rng();
    return scale == 0 ? signed24(v) >> 10 : scale == 1 ? signed24(v) >> 6 : signed24(v);
  };
  r.dX = step();
  r.dY = step();
  r.dZ = step();
  r.F0 = rng();
  r.dF = signed24(rng()) >> (rng() % 16);
  const uint32_t nsel = rng() % 8;
  r.N = uint16_t(nsel == 0 ? 1 : nsel == 1 ? 4095 : 1 + rng() % (nsel < 5 ? 64 : 600));
  r.octant = uint8_t(rng() % 8);
  if (rng() % 2) {
    skip_table(r.dX, r.dY, r.dZ, r.m);
  } else {
    r.m[0] = uint16_t(rng() % 4 ? 1 : 1 + rng() % 3);
    for (int s = 1; s < kSkipCodes; ++s) r.m[s] = uint16_t(1 + rng() % (rng() % 2 ? 8 : 4095));
  }
  return r;
}

void run_random(uint32_t seed, int images, int rays_per_image, const sim::IdealMemory::Config& mem,
                Coverage& cov) {
  std::mt19937 rng(seed);
  const uint8_t* w = weight_table().data();
  for (int im = 0; im < images; ++im) {
    const RbcImage img = random_image(rng);
    const FrameParams f = random_frame(rng, img);
    std::vector<RayParams> rays;
    for (int i = 0; i < rays_per_image; ++i) rays.push_back(random_ray(rng, uint32_t(i)));
    std::vector<RayResult> got(rays.size());
    sim::UnitRunStats stats;
    ASSERT_TRUE(sim::run_hls_rays(img, w, f, rays.data(), rays.size(), got.data(), mem, &stats));
    EXPECT_FALSE(stats.errors);
    for (size_t i = 0; i < rays.size(); ++i) {
      const RayParams& r = rays[i];
      const RayResult want = golden_ray(img, w, f, r, [&](const RaypointEvent& ev) {
        ++cov.cls[int(ev.cls)];
        if (ev.cls == RaypointClass::kEmpty) cov.skip_code[element::skip(ev.element, r.octant)] = true;
        if (ev.cls == RaypointClass::kFull && f.materials[element::tag(ev.element)] == kTranslucent)
          ++cov.translucent_full;
      });
      ++cov.rays;
      cov.octant[r.octant] = true;
      cov.n4095 += r.N == 4095;
      cov.n1 += r.N == 1;
      if (want.landed) {
        ++cov.landed;
        cov.landed_l0 += f.landing_run == 0;
        cov.landed_l4095 += f.landing_run == 4095;
      }
      if (!(got[i] == want)) {
        ADD_FAILURE() << "seed " << seed << " image " << im << " ray " << i << ": hls O=" << int(got[i].opaque)
                      << " visited=" << got[i].count.visited << " full=" << got[i].count.full
                      << " A0=" << got[i].acc[0] << "; golden O=" << int(want.opaque)
                      << " visited=" << want.count.visited << " full=" << want.count.full << " A0=" << want.acc[0];
        return;
      }
    }
  }
}

void expect_coverage(const Coverage& c) {
  for (int k = 0; k < 4; ++k) EXPECT_GT(c.cls[k], 100u) << "raypoint class " << k;
  for (int s = 0; s < 8; ++s) EXPECT_TRUE(c.skip_code[s]) << "skip code " << s;
  for (int o = 0; o < 8; ++o) EXPECT_TRUE(c.octant[o]) << "octant " << o;
  EXPECT_GT(c.landed_l0, 10u);
  EXPECT_GT(c.landed_l4095, 10u);
  EXPECT_GT(c.n4095, 10u);
  EXPECT_GT(c.n1, 10u);
  EXPECT_GT(c.translucent_full, 1000u);
}

TEST(HlsRandom, IdealMemoryMatchesGolden) {
  Coverage cov;
  sim::IdealMemory::Config mem;
  mem.latency = 1;
  run_random(1234, 40, 100, mem, cov);
  expect_coverage(cov);
}

TEST(HlsRandom, JitteryStallingMemoryMatchesGolden) {
  Coverage cov;
  sim::IdealMemory::Config mem;
  mem.latency = 2;
  mem.max_extra = 9;
  mem.stall_percent = 40;
  mem.seed = 99;
  run_random(777, 24, 100, mem, cov);
  expect_coverage(cov);
}

// The accumulators saturate at 2^20 - 1, but with N <= 4095 raypoints of at most
// (255*255+128)>>8 = 254 a ray cannot get there: the unit's saturation is proven
// in test_hls_bits (sat_add), and this records why no ray can show it.
TEST(HlsRandom, SaturationIsUnreachableWithinTheRaypointCounter) {
  EXPECT_EQ(hls::mul8r(255, 255).to_uint(), 254u);
  EXPECT_LT(uint64_t(kMaxRaypoints) * 254u, uint64_t(kAccMax));
}

}  // namespace
