// The float reference renderer (ref_renderer.hpp) on synthetic scenes whose
// answers are known analytically, and its integer conversion.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "host_sw/golden/golden_backend.hpp"
#include "host_sw/render/camera.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "host_sw/ref/metrics.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/ref/ref_compare.hpp"
#include "host_sw/ref/ref_renderer.hpp"
#include "host_sw/render/render.hpp"
#include "tests/support.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

ShadedScene empty_scene(int n) { return {Volume8(n, n, n), Volume8(n, n, n)}; }

// Nested balls around (c, c, c): radius r_in at v_in inside radius r_out at v_out.
ShadedScene nested_balls(int n, double c, double r_in, uint8_t v_in, double r_out, uint8_t v_out) {
  ShadedScene s = empty_scene(n);
  test::for_each_voxel_radius(n, c, [&](int x, int y, int z, double r) {
    if (r <= r_in) {
      s.intensity(x, y, z) = v_in;
      s.material(x, y, z) = 1;
    } else if (r <= r_out) {
      s.intensity(x, y, z) = v_out;
    }
  });
  return s;
}

// A slab 10 <= z <= 20 of intensity 200 across the whole volume.
ShadedScene slab_scene(int n) {
  ShadedScene s = empty_scene(n);
  for (int z = 10; z <= 20; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) s.intensity(x, y, z) = 200;
  return s;
}

// A ray along +z from (x, y, z0) with `n` raypoints of `step`, depth cue F0, dF.
RayParams z_ray(double x, double y, double z0, double step, int n, uint32_t f0 = 0x8000, int32_t df = 0) {
  RayParams r;
  r.X = uint32_t(std::lround(x * kOne));
  r.Y = uint32_t(std::lround(y * kOne));
  r.Z = uint32_t(std::lround(z0 * kOne));
  r.dZ = int32_t(std::lround(step * kOne));
  r.N = uint16_t(n);
  r.F0 = f0;
  r.dF = df;
  r.octant = octant_of(r.dX, r.dY, r.dZ);
  skip_table(r.dX, r.dY, r.dZ, r.m);
  return r;
}

FrameParams mip_frame() {
  FrameParams f;
  f.threshold = 1;
  f.landing_run = kInfiniteLanding;
  for (auto& m : f.materials) m = kOpaque;
  return f;
}

}  // namespace

TEST(Ref, SampleInterpolatesTrilinearly) {
  ShadedScene s = empty_scene(4);
  s.intensity(1, 1, 1) = 80;
  s.intensity(2, 1, 1) = 160;
  s.material(2, 1, 1) = 2;
  s.material(1, 1, 1) = 3;
  const RefSample a = ref_sample(s, 1.25, 1.0, 1.0);
  EXPECT_NEAR(a.c, 80 * 0.75 + 160 * 0.25, 1e-12);
  EXPECT_EQ(a.material, 3);  // nearest voxel
  const RefSample b = ref_sample(s, 1.75, 1.5, 1.0);
  EXPECT_NEAR(b.c, (80 * 0.25 + 160 * 0.75) * 0.5, 1e-12);
  EXPECT_EQ(b.material, 2);
  // The nearest corner (1, 2, 2) is empty: the nearest non-empty one governs.
  EXPECT_EQ(ref_sample(s, 1.2, 1.9, 1.9).material, 3);
  EXPECT_TRUE(ref_sample(s, 0.2, 2.5, 2.5).empty);
  // Outside the volume reads as 0.
  EXPECT_NEAR(ref_sample(s, 2.5, 1.0, 1.0).c, 80, 1e-12);
}

TEST(Ref, MipOfNestedBallsIsAnalytic) {
  const int n = 40;
  const ShadedScene s = nested_balls(n, 20, 5, 250, 12, 100);
  const FrameParams f = mip_frame();
  const double cue = 0x8000 / 65536.0;
  // Through the centre: somewhere all eight corners lie in the inner ball.
  RefRayResult r = ref_ray(s, f, z_ray(20, 20, 0.3, 0.95, 40));
  EXPECT_TRUE(r.landed);
  EXPECT_NEAR(r.opaque, 250 * cue, 1e-9);
  EXPECT_EQ(r.count.visited, 40u);
  // Offset 8 from the centre: no inner voxel is a corner of any cell the ray
  // crosses (their distance is >= 8 > 5), but outer ones all are near z = 20.
  r = ref_ray(s, f, z_ray(28, 20, 0.3, 0.95, 40));
  EXPECT_NEAR(r.opaque, 100 * cue, 1e-9);
  // Outside both balls: nothing.
  r = ref_ray(s, f, z_ray(34, 34, 0.3, 0.95, 40));
  EXPECT_FALSE(r.landed);
  EXPECT_EQ(r.opaque, 0);
  EXPECT_EQ(r.count.empty, 40u);
}

TEST(Ref, TranslucentSlabWithExactDepthCueing) {
  // A slab 10 <= z <= 20 of intensity 200: along z at integer (x, y) the
  // interpolant is 200 * (z - 9) on [9, 10], 200 on [10, 20], 200 * (21 - z) on
  // [20, 21]. With a linear depth cue the sum is known sample by sample.
  const int n = 32;
  const ShadedScene s = slab_scene(n);
  FrameParams f;
  f.threshold = 0;
  for (auto& m : f.materials) m = kTranslucent;
  const uint32_t f0 = 0xFF00;
  const int32_t df = -0x0500;
  const double z0 = 0.4, step = 0.95;
  const int count = 30;
  const RefRayResult r = ref_ray(s, f, z_ray(7, 9, z0, step, count, f0, df));
  double expected = 0;
  int nonempty = 0;
  for (int k = 0; k < count; ++k) {
    const double z = (std::lround(z0 * kOne) + k * std::lround(step * kOne)) / 65536.0;
    double c = 0;
    if (z > 9 && z < 10) c = 200 * (z - 9);
    else if (z >= 10 && z <= 20) c = 200;
    else if (z > 20 && z < 21) c = 200 * (21 - z);
    if (c > 0) ++nonempty;
    expected += c * (f0 + k * df) / 65536.0;
  }
  EXPECT_NEAR(r.acc[0], expected, 1e-6);
  EXPECT_EQ(r.count.full, uint32_t(nonempty));
  EXPECT_EQ(r.acc[1], 0);
  EXPECT_FALSE(r.landed);
}

TEST(Ref, ThresholdLandingRunAndDiscard) {
  const int n = 32;
  const ShadedScene s = slab_scene(n);
  FrameParams f;
  f.threshold = 100;
  f.landing_run = 3;
  for (auto& m : f.materials) m = kOpaque;
  // Samples at z = 0.5 + k: C = 200 * (z - 9) >= 100 first at z = 9.5 (k = 9);
  // the landing run then allows 3 more raypoints: k = 9..12 visited, 13 stop.
  RefRayResult r = ref_ray(s, f, z_ray(5, 5, 0.5, 1.0, 30, 0x8000, 0x100));
  EXPECT_TRUE(r.landed);
  EXPECT_EQ(r.count.visited, 13u);
  EXPECT_EQ(r.count.full, 4u);
  EXPECT_NEAR(r.opaque, 200 * (0x8000 + 12 * 0x100) / 65536.0, 1e-9);
  // The same ray with the material invalid: every non-empty raypoint discarded.
  f.materials[0] = kInvalid;
  r = ref_ray(s, f, z_ray(5, 5, 0.5, 1.0, 30, 0x8000, 0x100));
  EXPECT_FALSE(r.landed);
  EXPECT_EQ(r.count.discarded, 12u);  // z = 9.5 .. 20.5
  EXPECT_EQ(r.count.visited, 30u);
}

TEST(Ref, ConvertsToGoldenIntegerForm) {
  RefRayResult r;
  r.id = 7;
  r.acc[0] = 2.5;
  r.acc[1] = 3e7;  // saturates like the 20-bit accumulator
  r.acc[2] = 0.49;
  r.opaque = 254.6;
  r.landed = true;
  const RayResult g = to_ray_result(r);
  EXPECT_EQ(g.id, 7u);
  EXPECT_EQ(g.acc[0], 3u);
  EXPECT_EQ(g.acc[1], kAccMax);
  EXPECT_EQ(g.acc[2], 0u);
  EXPECT_EQ(g.opaque, 255);
  EXPECT_EQ(g.landed, 1);
}

TEST(Ref, GoldenAgreesWithRefOnABall) {
  // golden renders the BTC-compressed, distance-coded volume through the weight
  // table; on a smooth ball the MIP images must stay close to ref's.
  const int n = 48;
  ShadedScene s = empty_scene(n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double r = std::sqrt((x - 24.0) * (x - 24.0) + (y - 23.5) * (y - 23.5) + (z - 24.2) * (z - 24.2));
        if (r < 18) s.intensity(x, y, z) = uint8_t(std::lround(240 - 10 * r));
      }
  const RbcImage img = encode_rbc(s, 3);
  FrameParams f = mip_frame();
  f.map = img.map;
  const int w = 40;
  Plane pg(w, w), pr(w, w);
  for (int j = 0; j < w; ++j)
    for (int i = 0; i < w; ++i) {
      RayParams ray = z_ray(4 + i, 4 + j * 0.97, 0.2, 0.95, 48, 0xF000, -0x200);
      pg(i, j) = golden_ray(img, weight_table().data(), f, ray).opaque;
      pr(i, j) = to_ray_result(ref_ray(s, f, ray)).opaque;
    }
  EXPECT_GT(psnr(pg, pr), 35.0);
  EXPECT_GT(ssim(pg, pr), 0.95);
}

TEST(Ref, OptionsPutGoldensQuantisationBack) {
  // The slab of TranslucentSlabWithExactDepthCueing, with the depth cue seen in
  // 8 bits and the offsets snapped to their 4-bit interval centres.
  const int n = 32;
  const ShadedScene s = slab_scene(n);
  FrameParams f;
  for (auto& m : f.materials) m = kTranslucent;
  const RayParams ray = z_ray(7, 9, 0.4, 0.95, 30, 0xFF00, -0x0530);
  RefOptions o;
  o.cue_8bit = true;
  o.offsets_4bit = true;
  const RefRayResult r = ref_ray(s, f, ray, o);
  double expected = 0;
  for (int k = 0; k < 30; ++k) {
    const double z = (double(ray.Z) + k * double(ray.dZ)) / 65536.0;
    const double zs = std::floor(z) + (std::floor((z - std::floor(z)) * 16) + 0.5) / 16;
    double c = 0;
    if (zs > 9 && zs < 10) c = 200 * (zs - 9);
    else if (zs >= 10 && zs <= 20) c = 200;
    else if (zs > 20 && zs < 21) c = 200 * (21 - zs);
    const uint32_t fq = uint32_t(int64_t(ray.F0) + int64_t(k) * ray.dF);
    expected += c * double(fq >> 8) / 256.0;
  }
  EXPECT_NEAR(r.acc[0], expected, 1e-6);
  EXPECT_GT(std::abs(r.acc[0] - ref_ray(s, f, ray).acc[0]), 1.0);  // the options do change the answer
}

TEST(Ref, GoldenAgainstRefOnCh2StaysAboveFloor) {
  // The accuracy of the whole accelerator pipeline (BTC compression, per-block
  // materials, the weight PROM, 4-bit offsets, 8-bit depth cue) on the default
  // scene: the far view of ch2's thresholded head surface, 256x256 rays.
  // Measured 38.7 dB and SSIM 0.984 (docs/accuracy.md; 34.9 dB and 0.947 before
  // surfaces were shaded as a band, docs/preprocessing.md "Shading quality"); the
  // floors sit a few dB and a few hundredths below, so a regression in any model shows.
  const std::string ch2 = test::ch2_path();
  if (ch2.empty()) GTEST_SKIP() << "mricron's ch2.nii.gz is not installed";
  PreprocessOptions po;
  po.threads = 2;
  const ShadedScene scene = preprocess(ch2, po).scene;
  const RbcImage img = encode_rbc(scene, 3);
  FrameRays fr = setup_rays(default_camera(img.nx, img.ny, img.nz), img.nx, img.ny, img.nz, RaySettings{});
  fr.frame.threshold = 40;
  fr.frame.landing_run = 4;
  std::vector<RayResult> g;
  make_golden_backend(2)->run(FrameSetup{&img, weight_table().data(), fr.frame}, fr.rays, g);
  const auto r = ref_render(scene, fr.frame, fr.rays, 2);
  Plane pg(fr.frame.width, fr.frame.height), pr(fr.frame.width, fr.frame.height);
  for (size_t i = 0; i < g.size(); ++i) {
    pg.v[g[i].id] = g[i].opaque;
    pr.v[r[i].id] = to_ray_result(r[i]).opaque;
  }
  const double p = psnr(pg, pr), s = ssim(pg, pr);
  RecordProperty("psnr_db", std::to_string(p));
  RecordProperty("ssim", std::to_string(s));
  EXPECT_GT(p, 35.5);
  EXPECT_GT(s, 0.96);
  EXPECT_LT(p, 60.0);  // not identical: ref really is another renderer
}

TEST(RefCompare, ComparesFramesOfARendering) {
  // A rendering of the ball of GoldenAgreesWithRefOnABall through render(), then
  // compare_with_ref: the composed surface image is the opaque frame, the
  // metrics are those of the frames themselves, the diff is |golden - ref| x 4.
  const int n = 40;
  ShadedScene s = empty_scene(n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double r = std::sqrt((x - 20.0) * (x - 20.0) + (y - 19.5) * (y - 19.5) + (z - 20.2) * (z - 20.2));
        if (r < 15) s.intensity(x, y, z) = uint8_t(std::lround(230 - 9 * r));
        if (r < 6) s.material(x, y, z) = 2;
      }
  const RbcImage img = encode_rbc(s, 3);
  RenderRequest req;
  req.camera = default_camera(n, n, n);
  req.rays.width = req.rays.height = 48;
  req.controls = mode_defaults(RenderMode::kSurface);
  auto backend = make_golden_backend(2);
  const RenderOutput out = render(img, req, *backend);
  const ComposeOptions co;
  const RefComparison c = compare_with_ref(s, out, co, 2);
  ASSERT_GE(c.metrics.size(), 2u);
  EXPECT_EQ(c.metrics[0].frame, "composed");
  EXPECT_DOUBLE_EQ(c.metric("composed").psnr, c.metric("opaque").psnr);
  EXPECT_GT(c.metric("opaque").psnr, 28.0);
  EXPECT_LT(c.metric("opaque").psnr, 60.0);
  EXPECT_GT(c.metric("opaque").ssim, 0.8);
  EXPECT_THROW(c.metric("acc1"), Error);  // no translucent content in a surface rendering
  Plane pg(48, 48), pr(48, 48);
  for (size_t i = 0; i < pg.v.size(); ++i) {
    pg.v[i] = out.frames.opaque[i];
    pr.v[i] = c.ref_frames.opaque[i];
    ASSERT_EQ(c.diff.data[i], std::min(255, 4 * std::abs(int(c.golden_image.data[i]) - int(c.ref_image.data[i]))));
  }
  EXPECT_DOUBLE_EQ(psnr(pg, pr), c.metric("opaque").psnr);
  EXPECT_EQ(c.ref_totals.visited, c.ref_totals.empty + c.ref_totals.discarded + c.ref_totals.below + c.ref_totals.full);
  EXPECT_EQ(diff_png_path("out/a.png"), "out/a.diff.png");
  EXPECT_EQ(diff_png_path("a"), "a.diff.png");
  EXPECT_EQ(ref_png_path("out/a.png"), "out/a.ref.png");

  // Translucent: the accumulator frames are compared on ref's scale.
  req.controls = mode_defaults(RenderMode::kTranslucent);
  const RefComparison t = compare_with_ref(s, render(img, req, *backend), co, 2);
  EXPECT_GT(t.metric("acc0").psnr, 30.0);
  EXPECT_GT(t.metric("acc2").psnr, 20.0);
  EXPECT_THROW(t.metric("opaque"), Error);
}

TEST(RefCompare, RenderCommandPrintsMetricsAndWritesDiff) {
  const std::string dir = test::temp_dir("compare_ref");
  std::string log;
  ASSERT_EQ(test::run_command(std::string(RBCVR_CLI) + " render synthetic:spheres:48 --size 64 --threads 2 " +
                                  "--compare-ref -o " + dir + "/s.png",
                              &log),
            0)
      << log;
  EXPECT_NE(log.find("ref composed  PSNR"), std::string::npos) << log;
  EXPECT_TRUE(std::filesystem::exists(dir + "/s.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/s.diff.png"));
  ASSERT_TRUE(std::filesystem::exists(dir + "/s.ref.png"));
  EXPECT_GT(std::filesystem::file_size(dir + "/s.ref.png"), 100u);
  EXPECT_NE(log.find("reference   -> " + dir + "/s.ref.png"), std::string::npos) << log;
  // An .rbc has no uncompressed scene: refused before any work.
  EXPECT_EQ(test::run_command(std::string(RBCVR_CLI) + " render " + test::data_path("vectors/scene.rbc") +
                                  " --compare-ref -o " + dir + "/r.png",
                              &log),
            1);
  EXPECT_NE(log.find("--compare-ref"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir + "/r.png"));
}
