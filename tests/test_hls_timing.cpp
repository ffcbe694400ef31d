// Clock counts of the unit (not wall-clock time): clocks per raypoint of each
// class with a fixed-latency memory, the per-ray overhead, and two units
// stepping in the same clock on different rays without interfering.
#include <gtest/gtest.h>

#include "host_sw/golden/golden_vu.hpp"
#include "hls/vu.hpp"
#include "sim/clock_loop.hpp"
#include "sim/hls/hls_backend.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

// A 16^3 volume whose every element is `e`.
RbcImage uniform_image(uint32_t e) {
  RbcImage img;
  img.nx = img.ny = img.nz = 16;
  img.map = AddressMap::for_dims(16, 16, 16);
  img.slots.assign(img.map.slots(), e);
  return img;
}

RayParams straight_ray(uint16_t n) {
  RayParams r;
  r.X = 1u << 16;
  r.Y = 3u << 16;
  r.Z = 5u << 16;
  r.dX = 1 << 8;  // tiny steps: the ray stays inside for 4095 raypoints
  r.dY = 1 << 7;
  r.dZ = 0;
  r.F0 = 0xC000;
  r.dF = -1;
  r.N = n;
  r.octant = 0;
  skip_table(r.dX, r.dY, r.dZ, r.m);
  return r;
}

uint64_t clocks_for(const RbcImage& img, const FrameParams& f, uint16_t n, int latency, RayResult* out) {
  const RayParams r = straight_ray(n);
  sim::IdealMemory::Config mem;
  mem.latency = latency;
  sim::UnitRunStats stats;
  EXPECT_TRUE(sim::run_hls_rays(img, weight_table().data(), f, &r, 1, out, mem, &stats));
  EXPECT_FALSE(stats.errors);
  EXPECT_EQ(*out, golden_ray(img, weight_table().data(), f, r));
  return stats.clocks;
}

struct ClassCase {
  const char* name;
  uint32_t element;
  uint8_t threshold;
  uint8_t material;  // P[tag]
  RaypointClass cls;
};

TEST(HlsTiming, EveryRaypointClassTakesLatencyPlusOneClocks) {
  const ClassCase cases[] = {
      {"empty", 0u, 0, kOpaque, RaypointClass::kEmpty},
      {"discarded", element::make(200, 0, 0xFFF, 3), 0, kInvalid, RaypointClass::kDiscarded},
      {"below", element::make(10, 0, 0xFFF, 2), 200, kTranslucent, RaypointClass::kBelow},
      {"full", element::make(200, 50, 0x0F0, 2), 0, kTranslucent, RaypointClass::kFull},
  };
  for (const ClassCase& c : cases) {
    const RbcImage img = uniform_image(c.element);
    FrameParams f;
    f.map = img.map;
    f.threshold = c.threshold;
    f.landing_run = 4095;
    for (auto& m : f.materials) m = c.material;
    for (int latency = 1; latency <= 4; ++latency) {
      RayResult r1, r2;
      const uint64_t c1 = clocks_for(img, f, 1000, latency, &r1);
      const uint64_t c2 = clocks_for(img, f, 3000, latency, &r2);
      const uint32_t* count = &r2.count.empty;
      EXPECT_EQ(count[int(c.cls)], 3000u) << c.name;
      EXPECT_EQ((c2 - c1) % 2000, 0u) << c.name;
      EXPECT_EQ((c2 - c1) / 2000, uint64_t(latency + 1)) << c.name << " latency " << latency;
      // The rest is the host's register writes, then 7 clocks: the start edge,
      // 4 greyvalue stages after the last response, the end edge, and the clock
      // in which the result register is seen.
      const uint64_t overhead = c1 - 1000u * uint64_t(latency + 1);
      EXPECT_EQ(overhead, uint64_t(sim::kFrameWrites + sim::kRayWrites + 7)) << c.name;
    }
  }
}

// Two units in the one clock loop, each with its own memory (a different
// image, latency and stall pattern) and PROM, on different rays: both match
// golden (instances share nothing).
TEST(HlsTiming, TwoUnitsRunIndependently) {
  const RbcImage img_a = uniform_image(element::make(200, 50, 0x0F0, 2));
  const RbcImage img_b = uniform_image(element::make(90, 80, 0xA5A, 1));
  FrameParams f;
  f.map = img_a.map;
  f.threshold = 15;
  f.landing_run = 7;
  f.materials[1] = kOpaque;
  f.materials[2] = kTranslucent;
  const RbcImage* imgs[2] = {&img_a, &img_b};
  const sim::IdealMemory::Config cfg[2] = {{1, 0, 0, 1}, {3, 2, 20, 5}};
  sim::IdealPorts ports(imgs, 0, cfg, 2);
  hls::Vu vu[2];
  RayParams rays[2] = {straight_ray(700), straight_ray(300)};
  rays[1].X += 3u << 15;
  RayResult got[2];
  const sim::LoopStats st =
      sim::run_clocked(vu, 2, ports, weight_table().data(), f, rays, 2, got, sim::clock_limit(2, 8));
  ASSERT_TRUE(st.finished);
  EXPECT_FALSE(st.errors);
  EXPECT_GT(st.busy_clocks[0], 0u);
  EXPECT_GT(st.busy_clocks[1], 0u);
  for (int u = 0; u < 2; ++u)
    EXPECT_EQ(got[u], golden_ray(*imgs[u], weight_table().data(), f, rays[u])) << "unit " << u;
}

}  // namespace
