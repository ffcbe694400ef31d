// The reusable rendering pipeline: memory image + camera -> rays (camera.hpp)
// -> a VU backend (vu_backend.hpp) -> per-material frames (frame_store.hpp);
// compose.hpp turns frames into a screen. The CLI, tests, sweeps and the ref
// renderer's comparisons all go through render().
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "host_sw/render/camera.hpp"
#include "host_sw/formats/frame_store.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/backend/vu_backend.hpp"

namespace rbcvr {

// The per-frame controls of the greyvalue processor (docs/design.md section 8).
struct FrameControls {
  uint8_t threshold = 0;
  uint16_t landing_run = 0;
  uint8_t materials[kMaterials] = {kOpaque, kOpaque, kOpaque, kOpaque};
};

// The surface mode's controls: the threshold rejects the faint interpolated
// fringe around a surface; the landing run lets O take the brightest of a few
// raypoints past it. (Also Table 1's defaults.)
inline constexpr uint8_t kSurfaceThreshold = 40;
inline constexpr uint16_t kSurfaceLandingRun = 4;

// surface: all opaque, threshold + short landing run; mip: all opaque, T = 0,
// L = 4095 (paper 3.1); translucent: all translucent, T = 0.
enum class RenderMode { kSurface, kMip, kTranslucent };
RenderMode parse_mode(const std::string& name);
FrameControls mode_defaults(RenderMode mode);
// "opaque,translucent,invalid,invalid" (or o/t/i, or the codes 0..3) -> P[0..3].
void parse_materials(const std::string& spec, uint8_t out[kMaterials]);

struct RenderRequest {
  Camera camera;
  RaySettings rays;
  FrameControls controls;
  // Runs after the rays are set up, before the VU: the host may drop or
  // shorten rays there (clipping them to the data, host_sw/study/clip.hpp).
  std::function<void(FrameRays&)> before_run;
};

struct RenderOutput {
  FrameRays rays;                  // frame parameters (controls applied) and rays, issue order
  std::vector<RayResult> results;  // results[i] belongs to rays.rays[i]
  MaterialFrames frames;           // results scattered to pixels, meta filled in
  RayCounters totals;
  RunStats run;                    // what the back end reports of the run (clocks etc. if clocked)
  double seconds_setup = 0;        // host ray setup
  double seconds_vu = 0;           // backend run: the render time proper
};

// Sets up the rays for `image`, runs them on `backend`, gathers the frames.
RenderOutput render(const RbcImage& image, const RenderRequest& request, VuBackend& backend);
// The same into `out`, reusing its memory from the previous frame (a
// walk-through or a viewer loop: once warm, a frame allocates nothing large).
void render(const RbcImage& image, const RenderRequest& request, VuBackend& backend, RenderOutput& out);

// Runs prepared rays only (what sweeps and the test-vector round trip need).
std::vector<RayResult> run_rays(const RbcImage& image, const FrameParams& frame,
                                const std::vector<RayParams>& rays, VuBackend& backend);

// Times of a run of frames of one request (rbcvr render --repeat): the first
// frame of a process is cold (fresh memory, caches, the thread pool
// starting); the warm figure is the median of the frames after it.
struct RenderTiming {
  int frames = 1;                         // frames rendered
  double cold_setup = 0, cold_vu = 0;     // the first frame
  double median_setup = 0, median_vu = 0; // the frames after it (= the first when frames == 1)
};

// Renders `frames` (>= 1) frames of `request` into `out` (the last stays
// there; every frame is the same) and times them.
RenderTiming render_timed(const RbcImage& image, const RenderRequest& request, VuBackend& backend, int frames,
                         RenderOutput& out);

// The --stats record: raypoint classes, rays, times, raypoints/s (JSON text).
// Without `timing`, the times are those of `out`'s frame; with it, the warm
// medians, plus the frame count and the cold first frame's times.
std::string stats_json(const RenderOutput& out, const std::string& backend_name, const RenderTiming* timing = nullptr);

}  // namespace rbcvr
