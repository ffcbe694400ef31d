// Stability cases: scenes built to make a method fail. Each test
// asserts what must hold (no crash, frames unchanged by skipping, bounded
// error) and prints one "STABILITY|case|psnr|psnr_rays|hit_ratio|raypoints|
// modeled_ms" line that scripts/report.sh copies into docs/REPORT.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "host_sw/common/error.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "host_sw/perf/timing_model.hpp"
#include "host_sw/render/render.hpp"
#include "host_sw/study/sweep.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "tables/weight_table.hpp"

namespace rbcvr {
namespace {

ShadedScene filled(int nx, int ny, int nz, uint8_t v) {
  ShadedScene s;
  s.intensity = Volume8(nx, ny, nz, v);
  s.material = Volume8(nx, ny, nz, 0);
  return s;
}

PointResult measure(const std::string& name, ShadedScene scene, SweepConfig c, const std::string& view = "far") {
  SceneSpec spec;
  spec.name = name;
  spec.source = "memory";
  spec.view = view;
  PreparedScene p(spec, std::move(scene));
  auto golden = make_backend("golden", BackendOptions{});
  const PointResult r = run_point(p, c, *golden, 1);
  std::printf("STABILITY|%s|%.2f|%.2f|%.3f|%llu|%.3f\n", name.c_str(), r.psnr, r.psnr_rays, r.hit_ratio,
              static_cast<unsigned long long>(r.raypoints), r.modeled_ns * 1e-6);
  return r;
}

SweepConfig small(int size = 48) {
  SweepConfig c;
  c.size = size;
  return c;
}

// Two tissues (100 and 60) with a one-voxel bright sheet (250) between them:
// blocks with three levels, which two-level codes cannot hold.
ShadedScene sheet_between_tissues(int n) {
  ShadedScene s = filled(n, n, n, 0);
  for (int z = 4; z < n - 4; ++z)
    for (int y = 4; y < n - 4; ++y)
      for (int x = 4; x < n - 4; ++x) s.intensity(x, y, z) = x < n / 2 ? 100 : x == n / 2 ? 250 : 60;
  return s;
}

TEST(Stability, ThreeLevelBlocksThinSheetBetweenTissues) {
  for (const char* enc : {"btc", "interp"}) {
    SweepConfig c = small();
    c.encoder = enc;
    const PointResult r = measure(std::string("three-level sheet, ") + enc, sheet_between_tissues(32), c, "far");
    EXPECT_GT(r.psnr, 20);
  }
}

TEST(Stability, OneVoxelVesselsAndSheetsUnderEverySkipRadius) {
  ShadedScene s = filled(40, 40, 40, 0);
  for (int i = 2; i < 38; ++i) {
    s.intensity(i, 20, 20) = 200;      // a vessel along x
    s.intensity(12, i, 30) = 180;      // one along y
    for (int j = 2; j < 38; ++j) s.intensity(30, i, j) = 150;  // a one-voxel sheet
  }
  SweepConfig c = small();
  c.rmax = 0;
  const PointResult base = measure("vessels rmax 0", s, c);
  for (int r = 1; r <= kMaxRmax; ++r) {
    c.rmax = r;
    const PointResult p = measure("vessels rmax " + std::to_string(r), s, c);
    EXPECT_EQ(p.psnr, base.psnr) << "skipping must not lose a one-voxel structure, rmax " << r;
    EXPECT_LE(p.raypoints, base.raypoints);
  }
}

TEST(Stability, GrazingAxisParallelAndEyePositions) {
  ShadedScene s = filled(48, 48, 48, 0);
  for (int z = 0; z < 48; ++z)
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        const double d = std::hypot(x - 23.5, y - 23.5, z - 23.5);
        if (d < 18) s.intensity(x, y, z) = uint8_t(80 + 4 * (z % 20));
      }
  for (const char* view : {"grazing", "axis", "side", "corner", "face", "edge", "walk", "magnified"}) {
    const PointResult r = measure(std::string("sphere view ") + view, s, small(), view);
    EXPECT_GT(r.psnr, 20) << view;
  }
}

TEST(Stability, StepsAndDepthCueExtremes) {
  const ShadedScene s = sheet_between_tissues(24);
  for (double step : {0.1, 2.0}) {
    SweepConfig c = small(32);
    c.step = step;
    const PointResult r = measure("step " + std::to_string(step).substr(0, 3), s, c, "side");
    EXPECT_GT(r.raypoints, 0u);
    EXPECT_GT(r.psnr, 15);
  }
  SweepConfig c = small(32);
  c.cue = false;
  EXPECT_GT(measure("depth cue off", s, c, "side").psnr, 20);
  c.cue = true;
  c.ref_cue_8bit = true;
  EXPECT_GT(measure("depth cue on, ref 8-bit cue", s, c, "side").psnr, 20);
}

TEST(Stability, NoiseVolumeWithNoEmptySpace) {
  ShadedScene s = filled(40, 40, 40, 0);
  std::mt19937 rng(7);
  for (auto& v : s.intensity.data) v = uint8_t(1 + rng() % 255);
  SweepConfig c = small();
  const PointResult r = measure("noise, no empty space", s, c);
  EXPECT_GT(r.raypoints, 0u);
  EXPECT_GT(r.psnr, 5);  // measured, not a quality claim: noise is what BTC loses most on
}

TEST(Stability, AllEmptyVolume) {
  const PointResult r = measure("all empty", filled(32, 32, 32, 0), small());
  EXPECT_EQ(r.psnr, kPsnrCap);  // nothing to draw, and nothing drawn
  EXPECT_GT(r.raypoints, 0u);
}

TEST(Stability, DimensionsThreeAndTwoFiftySixOnEachAxis) {
  const int dims[][3] = {{3, 3, 3}, {256, 3, 3}, {3, 256, 3}, {3, 3, 256}, {256, 256, 3}};
  for (const auto& d : dims) {
    const std::string name = "dims " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
    // The camera frames the largest extent: a 3-voxel-thin volume is under
    // one ray tall at 32 rays a side and gets none; 256 rays give it three.
    const PointResult r = measure(name, filled(d[0], d[1], d[2], 120), small(256));
    EXPECT_EQ(r.nx, d[0]);
    EXPECT_GT(r.raypoints, 0u) << name;
    EXPECT_GT(r.psnr, 20) << name;  // a constant volume is coded exactly
  }
}

// Parallel rays along +x, `grid` x `grid` of them over the y-z face, raypoints
// d / 65536 voxels apart from x = 0, N as long as the volume allows (at most
// 4095), m[s] from the host's skip table: what the limits of the 12-bit N and
// m registers need, which no camera of the suite reaches.
std::vector<RayParams> rays_along_x(int nx, int ny, int nz, int32_t d, int grid) {
  std::vector<RayParams> rays;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      RayParams r;
      r.id = uint32_t(j * grid + i);
      r.X = 0;
      r.Y = uint32_t((ny - 1) * (i + 0.5) / grid * kOne);
      r.Z = uint32_t((nz - 1) * (j + 0.5) / grid * kOne);
      r.dX = d;
      r.F0 = 0xFFFF;
      r.N = uint16_t(std::min<int64_t>(kMaxRaypoints, (int64_t(nx - 1) * kOne - 1) / d + 1));
      skip_table(r.dX, r.dY, r.dZ, r.m);
      rays.push_back(r);
    }
  return rays;
}

// Golden, the clocked HLS VU and ref on hand-built rays; golden must equal hls
// bit for bit and equal itself with skipping off (every m[s] = 1). Prints the
// STABILITY line (PSNR of the opaque values over the rays, golden vs ref).
void run_hand_rays(const std::string& name, const ShadedScene& scene, std::vector<RayParams> rays) {
  SceneSpec spec;
  spec.name = name;
  spec.source = "memory";
  PreparedScene p(spec, scene);
  const RbcImage& img = p.image("btc", kMaxRmax, kSurfaceThreshold);
  const int grid = int(std::lround(std::sqrt(double(rays.size()))));
  FrameParams f = setup_rays(default_camera(img.nx, img.ny, img.nz), img.nx, img.ny, img.nz,
                             RaySettings{.width = grid, .height = grid})
                      .frame;
  f.threshold = kSurfaceThreshold;
  f.landing_run = kSurfaceLandingRun;
  auto golden = make_backend("golden", BackendOptions{.threads = 1});
  auto hls = make_backend("hls", BackendOptions{.threads = 1});
  const std::vector<RayResult> g = run_rays(img, f, rays, *golden);
  EXPECT_EQ(run_rays(img, f, rays, *hls), g) << name << ": hls differs from golden";
  std::vector<RayParams> unskipped = rays;
  for (RayParams& r : unskipped) std::fill(std::begin(r.m), std::end(r.m), uint16_t(1));
  const std::vector<RayResult> u = run_rays(img, f, unskipped, *golden);
  RayCounters gc, uc;
  double se = 0;
  const auto ref = ref_render(scene, f, rays, 1);
  for (size_t i = 0; i < rays.size(); ++i) {
    EXPECT_EQ(g[i].opaque, u[i].opaque) << name << ": skipping changed ray " << i;
    EXPECT_EQ(g[i].landed, u[i].landed) << name << ": skipping changed ray " << i;
    gc += g[i].count;
    uc += u[i].count;
    const double e = double(g[i].opaque) - double(to_ray_result(ref[i]).opaque);
    se += e * e;
  }
  EXPECT_LE(gc.visited, uc.visited);
  const double mse = se / double(rays.size());
  const double psnr = mse == 0 ? kPsnrCap : std::min(kPsnrCap, 10 * std::log10(255.0 * 255.0 / mse));
  const FrameTrace trace = trace_frame(img, weight_table().data(), f, rays, 1);
  auto cache = make_cache(CacheKind::kManhattan, kCacheLines);
  const FrameTiming t = simulate_frame(trace, *cache, 1);
  std::printf("STABILITY|%s|%.2f|%.2f|%.3f|%llu|%.3f\n", name.c_str(), psnr, psnr, t.counts.hit_ratio(),
              static_cast<unsigned long long>(gc.visited), t.ns * 1e-6);
  EXPECT_GT(psnr, 25) << name;
}

// A 256-voxel-long volume with a ball in it, crossed by rays of 4095 raypoints
// (4081/65536 voxel apart): the raypoint counter at its 12-bit limit.
TEST(Stability, RaysOf4095RaypointsTheCountersLimit) {
  ShadedScene s = filled(256, 24, 24, 0);
  for (int z = 0; z < 24; ++z)
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 256; ++x)
        if (std::hypot(x - 200.0, y - 11.5, z - 11.5) < 10) s.intensity(x, y, z) = uint8_t(120 + 5 * (x % 20));
  std::vector<RayParams> rays = rays_along_x(256, 24, 24, 4081, 16);
  ASSERT_EQ(rays[0].N, kMaxRaypoints);
  run_hand_rays("N = 4095 (step 0.062)", s, rays);
  rays[0].N = kMaxRaypoints + 1;  // one more does not fit the register: refused, not wrapped
  auto golden = make_backend("golden", BackendOptions{.threads = 1});
  std::vector<RayResult> out;
  EXPECT_THROW(golden->run(FrameSetup{nullptr, nullptr, FrameParams{}}, rays, out), Error);
  EXPECT_THROW(check_rays(rays), Error);
}

// m[s] at both ends of its 12 bits: a step of 100/65536 voxel makes the far
// skip codes' m = s * 655 clamp at 4095 (a skip shorter than allowed: still
// safe); a step of 8 voxels makes every m[s] = 1 (no skip longer than a step).
TEST(Stability, SkipIncrementsAtTheir12BitLimits) {
  ShadedScene s = filled(64, 16, 16, 0);
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 64; ++x)
        if (std::hypot(x - 4.5, y - 7.5, z - 7.5) < 3.5 || std::hypot(x - 50.0, y - 7.5, z - 7.5) < 6)
          s.intensity(x, y, z) = 150;
  const std::vector<RayParams> fine = rays_along_x(64, 16, 16, 100, 16);
  ASSERT_EQ(fine[0].m[kSkipCodes - 1], kMaxRaypoints);
  ASSERT_EQ(fine[0].m[1], 655);
  run_hand_rays("m[s] = 4095 (step 100/65536)", s, fine);
  const std::vector<RayParams> coarse = rays_along_x(64, 16, 16, 8 * kOne, 16);
  for (int c = 0; c < kSkipCodes; ++c) ASSERT_EQ(coarse[0].m[c], 1) << c;
  run_hand_rays("m[s] = 1 (step 8)", s, coarse);
}

}  // namespace
}  // namespace rbcvr
