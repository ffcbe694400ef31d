// Whole frames of real and synthetic scenes through the hls backend, compared
// ray for ray (every RayResult field) with golden_ray: the mricron ch2 head
// with its aal labels (surface, MIP, labels translucent under an opaque head,
// a walk-through from inside) and a synthetic scene. Skipped without mricron.
#include <gtest/gtest.h>

#include <memory>

#include "host_sw/render/camera.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "sim/hls/hls_backend.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "tests/support.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

struct Scene {
  RbcImage img;
};

const Scene* ch2_scene() {
  static std::unique_ptr<Scene> scene;
  static bool tried = false;
  if (!tried) {
    tried = true;
    if (!test::ch2_path().empty() && !test::aal_path().empty()) {
      PreprocessOptions opt;
      opt.labels_path = test::aal_path();
      opt.threads = 2;
      const Preprocessed p = preprocess(test::ch2_path(), opt);
      scene = std::make_unique<Scene>();
      scene->img = encode_rbc(p.scene, 3);
    }
  }
  return scene.get();
}

void compare_frame(const RbcImage& img, const Camera& cam, int rays_edge, uint8_t threshold, uint16_t landing,
                   const uint8_t (&materials)[4], const char* what) {
  RaySettings rs;
  rs.width = rs.height = rays_edge;
  FrameRays fr = setup_rays(cam, img.nx, img.ny, img.nz, rs);
  fr.frame.threshold = threshold;
  fr.frame.landing_run = landing;
  for (int t = 0; t < 4; ++t) fr.frame.materials[t] = materials[t];
  ASSERT_GT(fr.rays.size(), 100u) << what;
  FrameSetup setup{&img, weight_table().data(), fr.frame};
  std::vector<RayResult> got;
  make_backend("hls", {.threads = 2})->run(setup, fr.rays, got);
  ASSERT_EQ(got.size(), fr.rays.size());
  RayCounters total;
  size_t bad = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    const RayResult want = golden_ray(img, weight_table().data(), fr.frame, fr.rays[i]);
    total += want.count;
    if (!(got[i] == want) && ++bad <= 3)
      ADD_FAILURE() << what << ": ray " << i << " id " << fr.rays[i].id << " differs (hls visited "
                    << got[i].count.visited << " O " << int(got[i].opaque) << ", golden visited "
                    << want.count.visited << " O " << int(want.opaque) << ")";
  }
  EXPECT_EQ(bad, 0u) << what;
  // The frame must exercise the unit, not just empty space.
  EXPECT_GT(total.full, 1000u) << what;
  EXPECT_GT(total.empty, 1000u) << what;
}

TEST(HlsScenes, Ch2Surface) {
  const Scene* s = ch2_scene();
  if (!s) GTEST_SKIP() << "mricron templates not installed";
  const uint8_t mats[4] = {kOpaque, kOpaque, kInvalid, kInvalid};
  compare_frame(s->img, default_camera(s->img.nx, s->img.ny, s->img.nz), 64, 40, 2, mats, "ch2 surface");
}

TEST(HlsScenes, Ch2Mip) {
  const Scene* s = ch2_scene();
  if (!s) GTEST_SKIP() << "mricron templates not installed";
  const uint8_t mats[4] = {kOpaque, kOpaque, kOpaque, kOpaque};
  compare_frame(s->img, default_camera(s->img.nx, s->img.ny, s->img.nz), 48, 0, kInfiniteLanding, mats, "ch2 mip");
}

TEST(HlsScenes, Ch2LabelsTranslucentAndOpaque) {
  const Scene* s = ch2_scene();
  if (!s) GTEST_SKIP() << "mricron templates not installed";
  const uint8_t mats[4] = {kTranslucent, kOpaque, kTranslucent, kReserved};
  compare_frame(s->img, default_camera(s->img.nx, s->img.ny, s->img.nz), 64, 30, 5, mats, "ch2 aal translucent");
  const uint8_t mats2[4] = {kOpaque, kTranslucent, kInvalid, kOpaque};
  compare_frame(s->img, default_camera(s->img.nx, s->img.ny, s->img.nz), 48, 20, 0, mats2, "ch2 aal opaque");
}

TEST(HlsScenes, Ch2WalkThrough) {
  const Scene* s = ch2_scene();
  if (!s) GTEST_SKIP() << "mricron templates not installed";
  Camera cam;
  cam.eye = {s->img.nx * 0.5, s->img.ny * 0.3, s->img.nz * 0.5};
  cam.target = {s->img.nx * 0.5, s->img.ny * 0.9, s->img.nz * 0.55};
  cam.up = {0, 0, 1};
  cam.fov_deg = 70;
  const uint8_t mats[4] = {kTranslucent, kTranslucent, kTranslucent, kTranslucent};
  compare_frame(s->img, cam, 64, 10, 4095, mats, "ch2 walk-through");
}

TEST(HlsScenes, SyntheticScene) {
  PreprocessOptions opt;
  opt.threads = 2;
  const Preprocessed p = preprocess("synthetic:spheres:64", opt);
  const RbcImage img = encode_rbc(p.scene, 3);
  const uint8_t mats[4] = {kOpaque, kTranslucent, kOpaque, kTranslucent};
  compare_frame(img, default_camera(img.nx, img.ny, img.nz), 64, 25, 3, mats, "synthetic spheres");
}

}  // namespace
