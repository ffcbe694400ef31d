// The golden renderer end to end: distance coding never changes a pixel,
// MIP equals an independent brute-force maximum over the same fixed-point
// sample grid, nested spheres show their known silhouettes, the result does
// not depend on the thread count, and test vectors round-trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "host_sw/golden/golden_backend.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/render/render.hpp"
#include "tests/support.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

// Nested spheres about the volume centre: an outer shell of material
// `outer_tag` (textured intensities, so BTC has work to do) around a bright
// inner ball of material `inner_tag`.
ShadedScene nested_spheres(int n, double r_outer, double r_inner, int outer_tag, int inner_tag) {
  ShadedScene s{Volume8(n, n, n), Volume8(n, n, n)};
  test::for_each_voxel_radius(n, (n - 1) / 2.0, [&](int x, int y, int z, double r) {
    if (r <= r_inner) {
      s.intensity(x, y, z) = 230;
      s.material(x, y, z) = uint8_t(inner_tag);
    } else if (r <= r_outer) {
      s.intensity(x, y, z) = uint8_t(90 + (x * 7 + y * 13 + z * 5) % 100);
      s.material(x, y, z) = uint8_t(outer_tag);
    }
  });
  return s;
}

// Four materials in four regions plus sparse random specks: every skip code
// and every material property gets exercised.
ShadedScene multi_material(int nx, int ny, int nz, unsigned seed) {
  ShadedScene s{Volume8(nx, ny, nz), Volume8(nx, ny, nz)};
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> val(1, 255), pct(0, 999);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const double fx = double(x) / nx, fy = double(y) / ny, fz = double(z) / nz;
        int tag = -1;
        if ((fx - 0.3) * (fx - 0.3) + (fy - 0.4) * (fy - 0.4) + (fz - 0.5) * (fz - 0.5) < 0.04) tag = 0;
        else if (fx > 0.55 && fx < 0.8 && fy > 0.2 && fy < 0.7 && fz > 0.3 && fz < 0.6) tag = 1;
        else if (std::abs(fz - 0.75) < 0.06 && fy > 0.5) tag = 2;
        else if (std::abs(fx - 0.5) < 0.05 && std::abs(fy - 0.5) < 0.05) tag = 3;
        else if (pct(rng) < 4) tag = pct(rng) % 4;
        if (tag >= 0) {
          s.intensity(x, y, z) = uint8_t(val(rng) / 2 + 60 + 20 * tag);
          s.material(x, y, z) = uint8_t(tag);
        }
      }
  return s;
}

RenderRequest request(const Camera& cam, int size, const FrameControls& controls, double step = 0.95) {
  RenderRequest r;
  r.camera = cam;
  r.rays.width = r.rays.height = size;
  r.rays.step = step;
  r.controls = controls;
  return r;
}

FrameControls controls(uint8_t t, uint16_t l, std::initializer_list<uint8_t> p) {
  FrameControls c;
  c.threshold = t;
  c.landing_run = l;
  std::copy(p.begin(), p.end(), c.materials);
  return c;
}

Camera orbit(int nx, int ny, int nz, double az_deg, double el_deg, double dist) {
  Camera cam;
  const glm::dvec3 c{(nx - 1) / 2.0, (ny - 1) / 2.0, (nz - 1) / 2.0};
  const double az = az_deg * M_PI / 180, el = el_deg * M_PI / 180;
  cam.eye = c + dist * glm::dvec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  cam.target = c;
  cam.up = {0, 0, 1};
  cam.fov_deg = 40;
  return cam;
}

// Per-ray pixel results (A, O, landed) with and without skip codes agree,
// and skipping really happened somewhere.
void expect_skips_invisible(const RbcImage& img, const RenderRequest& req, const std::string& what) {
  auto backend = make_golden_backend(2);
  const RenderOutput with = render(img, req, *backend);
  const RbcImage plain = without_skips(img);
  const RenderOutput without = render(plain, req, *backend);
  ASSERT_EQ(with.results.size(), without.results.size());
  ASSERT_FALSE(with.results.empty()) << what;
  size_t bad = 0;
  for (size_t i = 0; i < with.results.size(); ++i) {
    const RayResult &a = with.results[i], &b = without.results[i];
    bool same = a.id == b.id && a.opaque == b.opaque && a.landed == b.landed;
    for (int t = 0; t < kMaterials; ++t) same = same && a.acc[t] == b.acc[t];
    if (!same && ++bad <= 3)
      ADD_FAILURE() << what << ": ray " << a.id << " O " << int(a.opaque) << " vs " << int(b.opaque) << ", A0 "
                    << a.acc[0] << " vs " << b.acc[0] << ", landed " << int(a.landed) << " vs " << int(b.landed);
  }
  EXPECT_EQ(bad, 0u) << what;
  EXPECT_LT(with.totals.visited, without.totals.visited) << what << ": no raypoint was skipped";
  EXPECT_GT(with.totals.full, 0u) << what << ": nothing was hit";
}

// docs/design.md section 7 from its definition, independently of the PROM code.
uint32_t weight_by_definition(uint32_t d8, uint32_t a, uint32_t b, uint32_t g) {
  uint32_t n = 0;
  for (uint32_t c = 0; c < 8; ++c) {
    if (d8 >> c & 1) continue;  // upper group
    const uint32_t ax = c >> 2 & 1, az = c >> 1 & 1, ay = c & 1;
    n += (ax ? 2 * a + 1 : 31 - 2 * a) * (ay ? 2 * b + 1 : 31 - 2 * b) * (az ? 2 * g + 1 : 31 - 2 * g);
  }
  return std::min<uint32_t>(255, (n + 64) >> 7);
}

// The element holding cell (x, y, z), by the address formula of section 6.
uint32_t element_by_formula(const RbcImage& img, uint32_t x, uint32_t y, uint32_t z) {
  const int bx = img.map.bx, by = img.map.by;
  const uint32_t omega = ((((z >> 1) << (by - 1) | (y >> 1)) << (bx - 1) | (x >> 1)) << 2) | (z & 1) << 1 | (y & 1);
  return img.slots.at(omega);
}

// MIP brute force: every raypoint k of the ray, no skipping, max of the
// depth-cued interpolated value (all materials opaque, T = 0).
uint8_t brute_force_mip(const RbcImage& img, const RayParams& r) {
  uint32_t best = 0;
  for (int64_t k = 0; k < r.N; ++k) {
    const int64_t p[3] = {r.X + k * r.dX, r.Y + k * r.dY, r.Z + k * r.dZ};
    const int64_t f = r.F0 + k * r.dF;
    const uint32_t x = uint32_t(p[0] >> 16), y = uint32_t(p[1] >> 16), z = uint32_t(p[2] >> 16);
    const uint32_t e = element_by_formula(img, x & ~1u, y, z);
    const uint32_t cu = e & 0xFF, dc = e >> 8 & 0xFF, d = e >> 16 & 0xFFF;
    if (cu == 0) continue;
    const uint32_t d8 = (x & 1) ? (d >> 4) & 0xFF : d & 0xFF;
    const uint32_t w = weight_by_definition(d8, uint32_t(p[0] >> 12 & 15), uint32_t(p[1] >> 12 & 15),
                                            uint32_t(p[2] >> 12 & 15));
    const int32_t c = int32_t(cu) - int32_t((w * dc + 128) >> 8);
    if (c < 0) continue;
    best = std::max(best, (uint32_t(c) * uint32_t(f >> 8) + 128) >> 8);
  }
  return uint8_t(best);
}

}  // namespace

TEST(Render, SkipsInvisibleOnNestedSpheresInEveryMode) {
  const RbcImage img = encode_rbc(nested_spheres(48, 20, 9, 1, 0), 3);
  const Camera cam = orbit(48, 48, 48, 30, 20, 110);
  expect_skips_invisible(img, request(cam, 64, mode_defaults(RenderMode::kSurface)), "surface");
  expect_skips_invisible(img, request(cam, 64, mode_defaults(RenderMode::kMip)), "mip");
  expect_skips_invisible(img, request(cam, 64, mode_defaults(RenderMode::kTranslucent)), "translucent");
  expect_skips_invisible(img, request(cam, 64, controls(40, 3, {kOpaque, kTranslucent, kInvalid, kInvalid})),
                         "inner opaque, shell translucent");
}

TEST(Render, SkipsInvisibleOnMultiMaterialScene) {
  const RbcImage img = encode_rbc(multi_material(61, 50, 43, 7), 5);
  for (int view = 0; view < 4; ++view) {
    const Camera cam = orbit(61, 50, 43, 45 + 97 * view, -30 + 25 * view, 90 + 20 * view);
    expect_skips_invisible(img, request(cam, 48, controls(30, 4, {kOpaque, kTranslucent, kInvalid, kTranslucent})),
                           "mixed view " + std::to_string(view));
    expect_skips_invisible(img, request(cam, 48, controls(0, 0, {kTranslucent, kOpaque, kTranslucent, kReserved})),
                           "blend view " + std::to_string(view));
  }
}

TEST(Render, SkipsInvisibleOnWalkThrough) {
  const RbcImage img = encode_rbc(multi_material(64, 64, 64, 3), 7);
  Camera cam;
  cam.eye = {8, 8, 50};  // inside the volume, in empty space between the objects
  cam.target = {50, 40, 25};
  cam.up = {0, 0, 1};
  cam.fov_deg = 80;
  expect_skips_invisible(img, request(cam, 48, controls(20, 6, {kOpaque, kTranslucent, kTranslucent, kOpaque})),
                         "walk-through");
  expect_skips_invisible(img, request(cam, 48, mode_defaults(RenderMode::kMip), 0.6), "walk-through mip");
}

TEST(Render, MipEqualsBruteForceMaximum) {
  const RbcImage img = encode_rbc(multi_material(40, 36, 30, 11), 3);
  auto backend = make_golden_backend(2);
  for (int view = 0; view < 3; ++view) {
    const Camera cam = orbit(40, 36, 30, 10 + 120 * view, 35 - 30 * view, 70);
    const RenderOutput out = render(img, request(cam, 40, mode_defaults(RenderMode::kMip), 0.7 + 0.2 * view), *backend);
    ASSERT_GT(out.rays.rays.size(), 500u);
    size_t bad = 0, nonzero = 0;
    for (size_t i = 0; i < out.rays.rays.size(); ++i) {
      const uint8_t want = brute_force_mip(img, out.rays.rays[i]);
      nonzero += want > 0;
      if (out.results[i].opaque != want && ++bad <= 3)
        ADD_FAILURE() << "view " << view << " ray " << out.rays.rays[i].id << ": golden O "
                      << int(out.results[i].opaque) << ", brute force " << int(want);
    }
    EXPECT_EQ(bad, 0u);
    EXPECT_GT(nonzero, 200u);
  }
}

TEST(Render, NestedSpheresShowTheirSilhouettes) {
  // From a distance D the silhouette of a sphere of radius R has angular
  // radius asin(R / D); on a screen of half-height H pixels and half-angle
  // fov/2 that is H * tan(asin(R / D)) / tan(fov/2) pixels.
  const int n = 64, size = 128;
  const double r_outer = 26, r_inner = 12, dist = 150, fov = 30;
  const RbcImage img = encode_rbc(nested_spheres(n, r_outer, r_inner, 1, 0), 3);
  const Camera cam = orbit(n, n, n, 0, 0, dist);
  auto backend = make_golden_backend(2);
  auto radius = [&](const uint8_t props[4]) {
    FrameControls c = controls(100, 2, {props[0], props[1], props[2], props[3]});
    RenderRequest req = request(cam, size, c);
    req.camera.fov_deg = fov;
    const RenderOutput out = render(img, req, *backend);
    // Landed pixels along the middle row and column, from the centre out.
    auto extent = [&](int dx, int dy) {
      int k = 0;
      while (true) {
        const int x = size / 2 + (dx ? k : 0) * dx, y = size / 2 + (dy ? k : 0) * dy;
        if (x < 0 || y < 0 || x >= size || y >= size || !out.frames.landed[size_t(y) * size + x]) break;
        ++k;
      }
      return k;
    };
    return (extent(1, 0) + extent(-1, 0) + extent(0, 1) + extent(0, -1)) / 4.0;
  };
  auto expected = [&](double r) {
    return (size / 2.0) * std::tan(std::asin(r / dist)) / std::tan(fov * M_PI / 360);
  };
  const uint8_t both[4] = {kOpaque, kOpaque, kInvalid, kInvalid};
  const uint8_t inner_only[4] = {kOpaque, kInvalid, kInvalid, kInvalid};
  // A pixel is about 2.1 voxels wide at the sphere: allow 1.5 pixels.
  EXPECT_NEAR(radius(both), expected(r_outer), 1.5);
  EXPECT_NEAR(radius(inner_only), expected(r_inner), 1.5);
}

TEST(Render, ResultsDoNotDependOnThreadCount) {
  const RbcImage img = encode_rbc(multi_material(50, 40, 45, 5), 3);
  const RenderRequest req = request(orbit(50, 40, 45, 200, 10, 80), 64,
                                    controls(25, 3, {kOpaque, kTranslucent, kTranslucent, kInvalid}));
  auto one = make_golden_backend(1), two = make_golden_backend(2), five = make_golden_backend(5);
  const RenderOutput a = render(img, req, *one), b = render(img, req, *two), c = render(img, req, *five);
  ASSERT_FALSE(a.results.empty());
  EXPECT_TRUE(a.results == b.results);
  EXPECT_TRUE(a.results == c.results);
  EXPECT_TRUE(a.frames == b.frames);
}

// A RenderOutput reused from frame to frame (a walk-through's loop) holds
// stale rays, results and planes from the previous, larger frame: none of it
// may show. Each frame must equal a fresh render, rays and pixels alike.
TEST(Render, ReusedOutputEqualsAFreshRender) {
  const RbcImage img = encode_rbc(multi_material(50, 40, 45, 5), 3);
  auto backend = make_golden_backend(2);
  const RenderRequest wide = request(orbit(50, 40, 45, 200, 10, 80), 64, mode_defaults(RenderMode::kMip));
  RenderRequest narrow = request(orbit(50, 40, 45, 30, -20, 80), 48,
                                 controls(25, 3, {kOpaque, kTranslucent, kTranslucent, kInvalid}));
  narrow.camera.fov_deg = 12;  // fewer rays hit: the reused buffers shrink
  RenderOutput reused;
  for (const RenderRequest* req : std::initializer_list<const RenderRequest*>{&wide, &narrow, &wide}) {
    render(img, *req, *backend, reused);
    const RenderOutput fresh = render(img, *req, *backend);
    ASSERT_FALSE(fresh.results.empty());
    ASSERT_EQ(reused.rays.rays.size(), fresh.rays.rays.size());
    for (size_t i = 0; i < fresh.rays.rays.size(); ++i) {
      const RayParams &a = reused.rays.rays[i], &b = fresh.rays.rays[i];
      ASSERT_TRUE(a.id == b.id && a.X == b.X && a.Y == b.Y && a.Z == b.Z && a.dX == b.dX && a.dY == b.dY &&
                  a.dZ == b.dZ && a.F0 == b.F0 && a.dF == b.dF && a.N == b.N && a.octant == b.octant &&
                  std::equal(a.m, a.m + kSkipCodes, b.m))
          << "ray " << i;
    }
    EXPECT_TRUE(reused.results == fresh.results);
    EXPECT_TRUE(reused.frames == fresh.frames);
    EXPECT_EQ(reused.totals, fresh.totals);
  }
}

TEST(Render, TimedRunsKeepTheFrameAndRefuseBadCounts) {
  const RbcImage img = encode_rbc(nested_spheres(32, 14, 6, 1, 0), 3);
  auto backend = make_golden_backend(2);
  const RenderRequest req = request(orbit(32, 32, 32, 40, 10, 80), 32, mode_defaults(RenderMode::kSurface));
  RenderOutput one, three;
  const RenderTiming t1 = render_timed(img, req, *backend, 1, one);
  EXPECT_EQ(t1.frames, 1);
  EXPECT_EQ(t1.median_vu, t1.cold_vu);  // one frame: the cold one is all there is
  const RenderTiming t3 = render_timed(img, req, *backend, 3, three);
  EXPECT_EQ(t3.frames, 3);
  EXPECT_GT(t3.median_vu, 0.0);
  EXPECT_TRUE(one.results == three.results);
  EXPECT_TRUE(one.frames == three.frames);
  for (int bad : {0, -1, 1001})
    EXPECT_NE(test::error_of([&] { render_timed(img, req, *backend, bad, three); }).find("repeat"), std::string::npos)
        << bad;
}

TEST(Render, FramesCarryTheResultsPerPixel) {
  const RbcImage img = encode_rbc(nested_spheres(32, 14, 6, 1, 0), 3);
  auto backend = make_golden_backend(1);
  const RenderOutput out = render(img, request(orbit(32, 32, 32, 0, 0, 80), 32, mode_defaults(RenderMode::kSurface)),
                                  *backend);
  size_t issued = 0;
  for (size_t i = 0; i < out.frames.pixels(); ++i) issued += out.frames.issued[i];
  EXPECT_EQ(issued, out.rays.rays.size());
  RayCounters sum;
  for (size_t i = 0; i < out.results.size(); ++i) {
    const RayResult& r = out.results[i];
    EXPECT_EQ(r.id, out.rays.rays[i].id);
    EXPECT_EQ(out.frames.opaque[r.id], r.opaque);
    EXPECT_EQ(out.frames.landed[r.id], r.landed);
    sum += r.count;
  }
  EXPECT_EQ(sum, out.totals);
  EXPECT_EQ(out.totals.visited, out.totals.empty + out.totals.discarded + out.totals.below + out.totals.full);
}

TEST(Render, TestVectorsRoundTrip) {
  const RbcImage img = encode_rbc(multi_material(40, 30, 20, 9), 3);
  auto backend = make_golden_backend(2);
  const RenderOutput out = render(img, request(orbit(40, 30, 20, 60, 30, 60), 32,
                                               controls(30, 5, {kTranslucent, kOpaque, kTranslucent, kInvalid})),
                                  *backend);
  const std::string dir = test::temp_dir("render_vectors");
  write_rbc(dir + "/scene.rbc", img);
  TestVectors tv{"scene.rbc", out.rays.frame, out.rays.rays, out.results};
  write_vectors(dir, tv);
  const TestVectors back = read_vectors(dir);
  const RbcImage img2 = read_rbc(resolve_rbc_path(dir, back));
  const auto again = run_rays(img2, back.frame, back.rays, *backend);
  EXPECT_EQ(pack_results(again), read_file(dir + "/results.bin"));
  EXPECT_EQ(pack_rays(back.rays), pack_rays(out.rays.rays));
}

TEST(Render, ModesAndMaterialSpecs) {
  EXPECT_EQ(parse_mode("mip"), RenderMode::kMip);
  EXPECT_THROW(parse_mode("xray"), Error);
  const FrameControls mip = mode_defaults(RenderMode::kMip);
  EXPECT_EQ(mip.landing_run, 4095);
  EXPECT_EQ(mip.threshold, 0);
  for (auto p : mip.materials) EXPECT_EQ(p, kOpaque);
  uint8_t p[4];
  parse_materials("opaque,translucent,invalid,I", p);
  EXPECT_EQ(p[0], kOpaque);
  EXPECT_EQ(p[1], kTranslucent);
  EXPECT_EQ(p[2], kInvalid);
  EXPECT_EQ(p[3], kInvalid);
  EXPECT_THROW(parse_materials("opaque,translucent", p), Error);
  EXPECT_THROW(parse_materials("opaque,glass,invalid,invalid", p), Error);
}

// The fast path (golden_fast.hpp, backend "golden") against the readable
// golden_ray (backend "golden-readable"): every field, counters included.
TEST(Render, FastPathBitIdenticalOnRenderedFrames) {
  const RbcImage img = encode_rbc(multi_material(61, 50, 43, 21), 3);
  auto fast = make_backend("golden", {.threads = 2}), readable = make_backend("golden-readable", {.threads = 2});
  const FrameControls cases[] = {
      mode_defaults(RenderMode::kSurface), mode_defaults(RenderMode::kMip), mode_defaults(RenderMode::kTranslucent),
      controls(30, 4, {kOpaque, kTranslucent, kInvalid, kTranslucent}),
      controls(200, 0, {kTranslucent, kOpaque, kReserved, kOpaque})};
  int view = 0;
  for (const FrameControls& c : cases) {
    const RenderRequest req = request(orbit(61, 50, 43, 30 + 70 * view, 40 - 20 * view, 70 + 15 * view), 48, c);
    const RenderOutput a = render(img, req, *fast), b = render(img, req, *readable);
    ASSERT_EQ(a.results.size(), b.results.size());
    ASSERT_FALSE(a.results.empty());
    size_t bad = 0;
    for (size_t i = 0; i < a.results.size(); ++i) bad += !(a.results[i] == b.results[i]);
    EXPECT_EQ(bad, 0u) << "case " << view;
    ++view;
  }
}

TEST(Render, FastPathBitIdenticalOnRandomRays) {
  // A small image of random elements, including ones the encoder never makes
  // (dC > Cu, any tag), and rays with any start, increment, octant, skip
  // table and count: wrapping positions and F, landing at any point.
  std::mt19937 rng(2024);
  RbcImage img;
  img.nx = 30;
  img.ny = 17;
  img.nz = 9;
  img.map = AddressMap::for_dims(30, 17, 9);
  img.slots.resize(img.map.slots());
  for (auto& e : img.slots) e = (rng() % 3 == 0) ? (rng() & ~0xFFu) : uint32_t(rng());
  std::vector<RayParams> rays(4000);
  for (size_t i = 0; i < rays.size(); ++i) {
    RayParams& r = rays[i];
    r.id = uint32_t(i);
    r.X = rng() & 0xFFFFFF;
    r.Y = rng() & 0xFFFFFF;
    r.Z = rng() & 0xFFFFFF;
    auto inc = [&] { return int32_t(rng() % (1u << 24)) - (1 << 23); };
    r.dX = i % 2 ? inc() : inc() / 256;
    r.dY = i % 3 ? inc() : inc() / 256;
    r.dZ = inc() / 64;
    r.F0 = rng() & 0x1FFFF;
    r.dF = inc() / 16;
    r.N = uint16_t(1 + rng() % (i % 10 ? 200 : 4095));
    r.octant = uint8_t(rng() & 7);
    for (auto& m : r.m) m = uint16_t(1 + rng() % (i % 5 ? 8 : 4095));
  }
  for (int frame = 0; frame < 6; ++frame) {
    FrameParams f;
    f.map = img.map;
    f.threshold = uint8_t(rng());
    if (frame < 2) f.threshold = uint8_t(frame * 10);
    f.landing_run = uint16_t(frame == 0 ? 4095 : rng() % 4096);
    for (auto& p : f.materials) p = uint8_t(rng() & 3);
    if (frame == 0) std::fill(std::begin(f.materials), std::end(f.materials), uint8_t(kOpaque));
    const auto a = run_rays(img, f, rays, *make_backend("golden", {.threads = 2}));
    ASSERT_EQ(a.size(), rays.size());
    size_t bad = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      const RayResult want = golden_ray(img, weight_table().data(), f, rays[i]);
      if (!(a[i] == want) && ++bad <= 3)
        ADD_FAILURE() << "frame " << frame << " ray " << i << ": O " << int(a[i].opaque) << " vs "
                      << int(want.opaque) << ", visited " << a[i].count.visited << " vs " << want.count.visited
                      << ", full " << a[i].count.full << " vs " << want.count.full;
    }
    EXPECT_EQ(bad, 0u) << "frame " << frame;
  }
}

// The real head: distance codes invisible on ch2, alone and classified with
// the AAL labels (two materials), surface and MIP, default camera; and every
// raypoint of the frame inside the volume.
TEST(Render, SkipsInvisibleOnCh2AndCh2WithLabels) {
  if (test::ch2_path().empty()) GTEST_SKIP() << "mricron ch2 not installed";
  PreprocessOptions plain;
  const RbcImage head = encode_rbc(preprocess(test::ch2_path(), plain).scene, 3);
  const Camera cam = default_camera(head.nx, head.ny, head.nz);
  RenderRequest req = request(cam, 96, mode_defaults(RenderMode::kSurface));
  req.rays.jitter = 1;
  for (const RayParams& r : setup_rays(cam, head.nx, head.ny, head.nz, req.rays).rays)
    ASSERT_TRUE(ray_inside(r, head.nx, head.ny, head.nz)) << "ray " << r.id;
  expect_skips_invisible(head, req, "ch2 surface");
  req.controls = mode_defaults(RenderMode::kMip);
  expect_skips_invisible(head, req, "ch2 mip");
  if (test::aal_path().empty()) return;
  PreprocessOptions labelled;
  labelled.labels_path = test::aal_path();
  const RbcImage both = encode_rbc(preprocess(test::ch2_path(), labelled).scene, 3);
  req.controls = controls(40, 4, {kOpaque, kTranslucent, kInvalid, kInvalid});
  expect_skips_invisible(both, req, "ch2 + aal, labels opaque, head translucent");
  req.controls = controls(40, 4, {kInvalid, kOpaque, kInvalid, kInvalid});
  expect_skips_invisible(both, req, "ch2 + aal, head only");
}
