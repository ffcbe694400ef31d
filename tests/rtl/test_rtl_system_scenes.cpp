// Small ch2-like frames through the whole RTL card, every RayResult field
// equal to golden_ray: the mricron ch2 head with its aal labels (surface,
// MIP, labels translucent under opaque material, a walk-through from inside)
// at 24x24 rays, and synthetic scenes (spheres, Marschner-Lobb), with one
// and two VUs. The ch2 frames are skipped when mricron is not installed.
#include <gtest/gtest.h>

#include <memory>

#include "host_sw/formats/vector_files.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/render/camera.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "tables/weight_table.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

constexpr int kRaysEdge = 24;

const RbcImage* ch2_image() {
  static std::unique_ptr<RbcImage> img;
  static bool tried = false;
  if (!tried) {
    tried = true;
    if (!test::ch2_path().empty() && !test::aal_path().empty()) {
      PreprocessOptions opt;
      opt.labels_path = test::aal_path();
      opt.threads = 2;
      img = std::make_unique<RbcImage>(encode_rbc(preprocess(test::ch2_path(), opt).scene, kDefaultRmax));
    }
  }
  return img.get();
}

RbcImage synthetic(const std::string& source) {
  PreprocessOptions opt;
  opt.threads = 2;
  return encode_rbc(preprocess(source, opt).scene, kDefaultRmax);
}

void compare_frame(const RbcImage& img, const Camera& cam, uint8_t threshold, uint16_t landing,
                   const uint8_t (&materials)[4], int vus, const char* what, RayOrder order = RayOrder::kBlocks) {
  RaySettings rs;
  rs.width = rs.height = kRaysEdge;
  rs.order = order;
  FrameRays fr = setup_rays(cam, img.nx, img.ny, img.nz, rs);
  fr.frame.threshold = threshold;
  fr.frame.landing_run = landing;
  for (int t = 0; t < 4; ++t) fr.frame.materials[t] = materials[t];
  ASSERT_GT(fr.rays.size(), 100u) << what;
  sim::RtlSystemOptions opt;
  opt.vus = vus;
  opt.seed = 23;
  sim::RtlSystem sys(opt);
  sys.load_volume(img);
  std::vector<RayResult> got;
  const sim::RtlSystemStats st = sys.run_frame(weight_table().data(), fr.frame, fr.rays, got);
  ASSERT_EQ(got.size(), fr.rays.size());
  RayCounters total;
  size_t bad = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    const RayResult want = golden_ray(img, weight_table().data(), fr.frame, fr.rays[i]);
    total += want.count;
    // A result record's fields (the board's VU keeps the two counters a
    // record carries, visited and empty).
    if (!same_record(got[i], want) && ++bad <= 3)
      ADD_FAILURE() << what << ": ray " << i << " id " << fr.rays[i].id << " differs (rtl visited "
                    << got[i].count.visited << " O " << int(got[i].opaque) << " A0 " << got[i].acc[0]
                    << ", golden visited " << want.count.visited << " O " << int(want.opaque) << " A0 "
                    << want.acc[0] << ")";
  }
  EXPECT_EQ(bad, 0u) << what;
  // The frame must exercise the card: raypoints of every kind, cache misses.
  EXPECT_GT(total.full, 200u) << what;
  EXPECT_GT(total.empty, 200u) << what;
  EXPECT_GT(st.misses, 100u) << what;
  EXPECT_EQ(st.raypoints, uint64_t(total.visited));
}

TEST(RtlSystemScenes, Ch2Surface) {
  const RbcImage* img = ch2_image();
  if (!img) GTEST_SKIP() << "mricron templates not installed";
  const uint8_t mats[4] = {kOpaque, kOpaque, kInvalid, kInvalid};
  compare_frame(*img, default_camera(img->nx, img->ny, img->nz), 40, 4, mats, 2, "ch2 surface");
}

// The issue order changes which blocks the cache holds, never a result: the
// rays along a Hilbert curve (the order of the 2x frame in docs/rtl.md).
TEST(RtlSystemScenes, Ch2SurfaceInHilbertOrder) {
  const RbcImage* img = ch2_image();
  if (!img) GTEST_SKIP() << "mricron templates not installed";
  const uint8_t mats[4] = {kOpaque, kOpaque, kInvalid, kInvalid};
  compare_frame(*img, default_camera(img->nx, img->ny, img->nz), 40, 4, mats, 2, "ch2 surface, Hilbert order",
                RayOrder::kHilbert);
}

TEST(RtlSystemScenes, Ch2Mip) {
  const RbcImage* img = ch2_image();
  if (!img) GTEST_SKIP() << "mricron templates not installed";
  const uint8_t mats[4] = {kOpaque, kOpaque, kOpaque, kOpaque};
  compare_frame(*img, default_camera(img->nx, img->ny, img->nz), 0, kInfiniteLanding, mats, 1, "ch2 mip");
}

TEST(RtlSystemScenes, Ch2LabelsTranslucentAndOpaque) {
  const RbcImage* img = ch2_image();
  if (!img) GTEST_SKIP() << "mricron templates not installed";
  const uint8_t mats[4] = {kTranslucent, kOpaque, kTranslucent, kReserved};
  compare_frame(*img, default_camera(img->nx, img->ny, img->nz), 30, 5, mats, 2, "ch2 aal translucent + opaque");
}

TEST(RtlSystemScenes, Ch2WalkThrough) {
  const RbcImage* img = ch2_image();
  if (!img) GTEST_SKIP() << "mricron templates not installed";
  Camera cam;
  cam.eye = {img->nx * 0.5, img->ny * 0.3, img->nz * 0.5};
  cam.target = {img->nx * 0.5, img->ny * 0.9, img->nz * 0.55};
  cam.up = {0, 0, 1};
  cam.fov_deg = 70;
  const uint8_t mats[4] = {kTranslucent, kTranslucent, kTranslucent, kTranslucent};
  compare_frame(*img, cam, 10, kInfiniteLanding, mats, 2, "ch2 walk-through");
}

TEST(RtlSystemScenes, SyntheticSpheres) {
  const RbcImage img = synthetic("synthetic:spheres:48");
  const uint8_t mats[4] = {kOpaque, kTranslucent, kOpaque, kTranslucent};
  compare_frame(img, default_camera(img.nx, img.ny, img.nz), 25, 3, mats, 2, "synthetic spheres");
}

TEST(RtlSystemScenes, SyntheticMarschnerLobb) {
  const RbcImage img = synthetic("synthetic:marschner-lobb:40");
  const uint8_t mats[4] = {kOpaque, kOpaque, kOpaque, kOpaque};
  compare_frame(img, default_camera(img.nx, img.ny, img.nz), 60, 2, mats, 1, "synthetic marschner-lobb");
}

}  // namespace
