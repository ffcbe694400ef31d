// Shading quality of the default scene (docs/preprocessing.md, "Shading
// quality"): the contour rings ("wood grain") a thresholded surface can show,
// measured on ch2's forehead, and the sampling-phase independence of a
// landing-run maximum on a synthetic sphere.
//
// The ch2 measurement prints one JSON object (also written to the file named by
// $RBCVR_RING_JSON; scripts/ring_metric.sh runs it). $RBCVR_RING_PNG_DIR, if
// set, receives the frames it measured, for looking at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "host_sw/golden/golden_backend.hpp"
#include "host_sw/render/camera.hpp"
#include "host_sw/preprocess/classify.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/formats/image_io.hpp"
#include "host_sw/ref/metrics.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/ref/ref_renderer.hpp"
#include "host_sw/preprocess/shade.hpp"
#include "tests/support.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

struct Frame {
  Plane o;                 // opaque register, 0..255
  std::vector<uint8_t> landed;
};

// Surface mode (T 40, landing run L4 * 0.95 / step raypoints: the same depth
// in voxels at any step), default camera, 256x256 rays.
Frame render_surface(const ShadedScene& scene, const RbcImage* img, double step, double jitter, int threads) {
  const int nx = scene.intensity.nx, ny = scene.intensity.ny, nz = scene.intensity.nz;
  RaySettings rs;
  rs.step = step;
  rs.jitter = jitter;
  rs.threads = threads;
  FrameRays fr = setup_rays(default_camera(nx, ny, nz), nx, ny, nz, rs);
  fr.frame.threshold = 40;
  fr.frame.landing_run = uint16_t(std::lround(4 * 0.95 / step));
  Frame f{Plane(fr.frame.width, fr.frame.height), std::vector<uint8_t>(size_t(fr.frame.width) * fr.frame.height)};
  if (img) {
    std::vector<RayResult> g;
    make_golden_backend(threads)->run(FrameSetup{img, weight_table().data(), fr.frame}, fr.rays, g);
    for (const RayResult& r : g) {
      f.o.v[r.id] = r.opaque;
      f.landed[r.id] = r.landed;
    }
  } else {
    for (const RefRayResult& r : ref_render(scene, fr.frame, fr.rays, threads)) {
      f.o.v[r.id] = r.opaque;
      f.landed[r.id] = r.landed;
    }
  }
  return f;
}

// Separable Gaussian of the given sigma (pixels), zero outside the plane.
Plane gaussian_blur(const Plane& in, double sigma) {
  const int r = int(std::ceil(3 * sigma));
  std::vector<double> w(size_t(2 * r + 1));
  double sum = 0;
  for (int k = -r; k <= r; ++k) sum += w[size_t(k + r)] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& x : w) x /= sum;
  Plane tmp(in.width, in.height), out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      double a = 0;
      for (int k = -r; k <= r; ++k)
        if (x + k >= 0 && x + k < in.width) a += w[size_t(k + r)] * in(x + k, y);
      tmp(x, y) = a;
    }
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      double a = 0;
      for (int k = -r; k <= r; ++k)
        if (y + k >= 0 && y + k < in.height) a += w[size_t(k + r)] * tmp(x, y + k);
      out(x, y) = a;
    }
  return out;
}

// The forehead of the default ch2 view, in frame pixels (256x256): a smooth,
// nearly frontal patch where the rings were worst. Pixels count if every ray
// within `margin` landed in all frames given (no silhouette, no background).
constexpr int kWinX0 = 92, kWinX1 = 164, kWinY0 = 44, kWinY1 = 140;
constexpr double kSigma = 2.0;  // high-pass: what a sigma-2 pixel Gaussian removes

std::vector<size_t> window_pixels(const std::vector<const Frame*>& frames, int width) {
  const int margin = int(std::ceil(3 * kSigma));
  std::vector<size_t> out;
  for (int y = kWinY0; y < kWinY1; ++y)
    for (int x = kWinX0; x < kWinX1; ++x) {
      bool ok = true;
      for (int dy = -margin; dy <= margin && ok; ++dy)
        for (int dx = -margin; dx <= margin && ok; ++dx)
          for (const Frame* f : frames) ok = ok && f->landed[size_t(y + dy) * width + size_t(x + dx)];
      if (ok) out.push_back(size_t(y) * width + size_t(x));
    }
  return out;
}

// RMS of what the Gaussian removes, over the window: the ring (and speckle) energy.
double high_freq_rms(const Frame& f, const std::vector<size_t>& win) {
  const Plane b = gaussian_blur(f.o, kSigma);
  double s = 0;
  for (size_t i : win) s += (f.o.v[i] - b.v[i]) * (f.o.v[i] - b.v[i]);
  return std::sqrt(s / double(win.size()));
}

double rms_diff(const Frame& a, const Frame& b, const std::vector<size_t>& win) {
  double s = 0;
  for (size_t i : win) s += (a.o.v[i] - b.o.v[i]) * (a.o.v[i] - b.o.v[i]);
  return std::sqrt(s / double(win.size()));
}

double mean_in(const Frame& f, const std::vector<size_t>& win) {
  double s = 0;
  for (size_t i : win) s += f.o.v[i];
  return s / double(win.size());
}

// The cause, directly: how much the landing-run maximum of one ray depends on
// where the 0.95 sample grid falls along it. For every 4th ray of the window,
// ref's samples are taken at 16 phases of the grid (t = t0 + (k + j/16) * 0.95),
// threshold 40 and landing run 4 applied as the VU does (the landing sample and
// the 4 after it), and the spread max - min of the 16 results is averaged.
// The profile along the ray is summarised by the width (in voxels) of the part
// within 10 grey levels of its peak inside the landing depth.
struct PhaseStats {
  double spread = 0, plateau = 0;
};
PhaseStats phase_stats(const ShadedScene& s, const std::vector<size_t>& win, int width) {
  const int nx = s.intensity.nx, ny = s.intensity.ny, nz = s.intensity.nz;
  const Camera cam = default_camera(nx, ny, nz);
  const CameraBasis b = camera_basis(cam);
  auto sample = [&](const glm::dvec3& p) {
    if (p.x < 0 || p.y < 0 || p.z < 0 || p.x >= nx - 1 || p.y >= ny - 1 || p.z >= nz - 1) return 0.0;
    return ref_sample(s, p.x, p.y, p.z).c;
  };
  double spread = 0, plateau = 0;
  int rays = 0;
  for (size_t w = 0; w < win.size(); w += 4) {
    const int px = int(win[w] % size_t(width)), py = int(win[w] / size_t(width));
    const glm::dvec3 d = pixel_direction(b, width, width, px, py);
    double t_hit = -1;  // first crossing of the threshold, to 0.02 voxels
    for (double t = 0; t < 4 * (nx + ny + nz) && t_hit < 0; t += 0.02)
      if (sample(cam.eye + t * d) >= 40) t_hit = t;
    if (t_hit < 0) continue;
    double lo = 1e9, hi = -1e9;
    for (int j = 0; j < 16; ++j) {
      const double t0 = t_hit - 0.95 * (1 + j / 16.0);
      int k = 0;
      while (sample(cam.eye + (t0 + k * 0.95) * d) < 40) ++k;
      double m = 0;
      for (int q = 0; q <= 4; ++q) m = std::max(m, sample(cam.eye + (t0 + (k + q) * 0.95) * d));
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
    double peak = 0;
    for (double t = t_hit; t <= t_hit + 3.8; t += 0.02) peak = std::max(peak, sample(cam.eye + t * d));
    double wide = 0;
    for (double t = t_hit; t <= t_hit + 3.8; t += 0.02) wide += sample(cam.eye + t * d) >= peak - 10 ? 0.02 : 0;
    spread += hi - lo;
    plateau += wide;
    ++rays;
  }
  return {spread / rays, plateau / rays};
}

// $RBCVR_SHADE_ORDER / $RBCVR_SHADE_GRADIENT: other smoothing, for sweeps
// (scripts/ring_metric.sh --order M --gradient G; 2 and 0.1 were the old values).
ShadingOptions shading_from_env() {
  ShadingOptions so;
  so.threads = 2;
  if (const char* e = std::getenv("RBCVR_SHADE_ORDER")) so.smooth_order = std::atoi(e);
  if (const char* e = std::getenv("RBCVR_SHADE_GRADIENT")) so.surface_gradient = std::atof(e);
  return so;
}
ShadedScene reshade(const Preprocessed& pre, const ShadingOptions& so) {
  return shade(classify(pre.windowed, nullptr, pre.materials, 2), pre.materials, so);
}

void save_png(const std::string& dir, const std::string& name, const Frame& f) {
  Image8 im(f.o.width, f.o.height);
  for (size_t i = 0; i < f.o.v.size(); ++i) im.data[i] = uint8_t(std::clamp(std::lround(f.o.v[i]), 0L, 255L));
  write_png(dir + "/" + name + ".png", upscale_bilinear(im, 2));
}

}  // namespace

TEST(ShadingQuality, Ch2ForeheadIsFreeOfRings) {
  // Four renderings of the far surface view: golden at the default step 0.95
  // with jitter 0 and 1, ref (uncompressed, float) at 0.95, and ref at step 0.1
  // ("hq": the same landing depth in voxels, ten times the samples), which is
  // what the surface looks like with no sampling-phase error.
  //   hf_*          ring energy: RMS high-pass (sigma 2 px) on the forehead
  //   sampling_rms  RMS(ref - hq): what the 0.95 sample grid alone adds
  //   golden_rms    RMS(golden jitter 0 - hq)
  const std::string ch2 = test::ch2_path();
  if (ch2.empty()) GTEST_SKIP() << "mricron's ch2.nii.gz is not installed";
  PreprocessOptions po;
  po.threads = 2;
  const Preprocessed pre = preprocess(ch2, po);
  const ShadingOptions so = shading_from_env();
  const bool defaults = so.smooth_order == kSmoothOrder && so.surface_gradient == kSurfaceGradient;
  const ShadedScene scene = defaults ? pre.scene : reshade(pre, so);
  EncodeStats es;
  const RbcImage img = encode_rbc(scene, 3, &es);
  size_t nonzero = 0;
  for (uint8_t v : scene.intensity.data) nonzero += v != 0;
  const Frame g0 = render_surface(scene, &img, 0.95, 0, 2), g1 = render_surface(scene, &img, 0.95, 1, 2);
  const Frame r0 = render_surface(scene, nullptr, 0.95, 0, 2), hq = render_surface(scene, nullptr, 0.1, 0, 2);
  const auto win = window_pixels({&g0, &g1, &r0, &hq}, g0.o.width);
  ASSERT_GT(win.size(), 3000u) << "the forehead window must be on the head";

  const PhaseStats ph = phase_stats(scene, win, g0.o.width);
  std::ostringstream js;
  js.precision(4);
  js << "{\"scene\": \"ch2 far surface T40 L4 256x256\", \"window_pixels\": " << win.size()
     << ", \"phase_spread\": " << ph.spread << ", \"plateau_voxels\": " << ph.plateau
     << ", \"hf_golden_j0\": " << high_freq_rms(g0, win) << ", \"hf_golden_j1\": " << high_freq_rms(g1, win)
     << ", \"hf_ref_j0\": " << high_freq_rms(r0, win) << ", \"hf_ref_hq\": " << high_freq_rms(hq, win)
     << ", \"sampling_rms\": " << rms_diff(r0, hq, win) << ", \"golden_rms\": " << rms_diff(g0, hq, win)
     << ", \"mean_hq\": " << mean_in(hq, win) << ", \"psnr_golden_hq\": " << psnr(g0.o, hq.o)
     << ", \"psnr_ref_hq\": " << psnr(r0.o, hq.o) << ", \"psnr_golden_ref\": " << psnr(g0.o, r0.o)
     << ", \"ssim_golden_ref\": " << ssim(g0.o, r0.o)
     << ", \"nonzero_voxels\": " << double(nonzero) / double(scene.intensity.voxels())
     << ", \"empty_elements\": " << double(es.empty_elements) / double(es.elements)
     << ", \"smooth_order\": " << so.smooth_order << ", \"surface_gradient\": " << so.surface_gradient << "}";
  std::printf("RING_METRIC %s\n", js.str().c_str());
  if (const char* path = std::getenv("RBCVR_RING_JSON")) {
    if (std::FILE* f = std::fopen(path, "w")) {
      std::fprintf(f, "%s\n", js.str().c_str());
      std::fclose(f);
    }
  }
  if (const char* dir = std::getenv("RBCVR_RING_PNG_DIR")) {
    save_png(dir, "golden_j0", g0);
    save_png(dir, "golden_j1", g1);
    save_png(dir, "ref_j0", r0);
    save_png(dir, "ref_hq", hq);
  }
  if (!defaults) return;  // a sweep point: measure only
  // Measured with the defaults (docs/preprocessing.md): phase spread 1.0 grey
  // levels (20.0 with the former [1 2 1] and 0.1), ring energy 2.1 (9.9),
  // sampling error 0.8 (12.9). The bounds sit well above those and far below
  // the old values, so a return of the thin shell fails here.
  EXPECT_LT(ph.spread, 3.0);
  EXPECT_GT(ph.plateau, 1.2) << "the shade must be flat over more than a raypoint step";
  EXPECT_LT(rms_diff(r0, hq, win), 3.0);
  EXPECT_LT(high_freq_rms(g0, win), 4.0);
  EXPECT_LT(high_freq_rms(hq, win), 2.8);
  EXPECT_LE(high_freq_rms(g0, win), high_freq_rms(g1, win)) << "jitter should no longer be needed";
}

TEST(ShadingQuality, SphereSurfaceDoesNotDependOnSamplePhase) {
  // The same cause on a clean surface: the outer sphere of synthetic:spheres
  // (an anti-aliased ball of radius 28 voxels) seen from the front. Its landing
  // run maximum must not move with the sample phase (measured 1.2 grey levels
  // with the defaults, 10.8 with the former [1 2 1] and 0.1), and golden without
  // jitter must agree with ref as well as with jitter.
  const Preprocessed pre = preprocess("synthetic:spheres", {});
  const ShadingOptions so = shading_from_env();
  const bool defaults = so.smooth_order == kSmoothOrder && so.surface_gradient == kSurfaceGradient;
  const ShadedScene scene = defaults ? pre.scene : reshade(pre, so);
  const RbcImage img = encode_rbc(scene, 3);
  const Frame g0 = render_surface(scene, &img, 0.95, 0, 2), r0 = render_surface(scene, nullptr, 0.95, 0, 2);
  std::vector<size_t> disc;  // rays well inside the outline, lit side and centre
  const int w = g0.o.width;
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x)
      if ((x - w / 2) * (x - w / 2) + (y - w / 2) * (y - w / 2) < (w / 5) * (w / 5) && g0.landed[size_t(y) * w + x])
        disc.push_back(size_t(y) * w + size_t(x));
  ASSERT_GT(disc.size(), 1000u);
  const PhaseStats ph = phase_stats(scene, disc, w);
  RecordProperty("phase_spread", std::to_string(ph.spread));
  std::printf("sphere phase_spread %.3g plateau %.3g golden_ref_rms %.3g\n", ph.spread, ph.plateau, rms_diff(g0, r0, disc));
  if (!defaults) return;
  EXPECT_LT(ph.spread, 2.5);
  EXPECT_LT(rms_diff(g0, r0, disc), 4.0);
}
