// Frame time of the golden renderer on the ch2 head, 256x256 rays, default
// camera, surface and MIP, 2 threads. The reference point (VTK 9.1's CPU
// fixed-point ray caster on the same head, 2 threads): ~15 ms shaded surface,
// ~31 ms MIP. "Frame" = host ray setup + the VU backend + the frames, into
// buffers reused from the previous frame; "VU" = backend alone
// (backend "golden": the 16-lane AVX-512 kernel where the CPU has it).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "host_sw/golden/golden_backend.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/render/render.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

const RbcImage& ch2() {
  static const RbcImage img = [] {
    const std::string path = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!std::filesystem::exists(path)) return RbcImage{};
    return encode_rbc(preprocess(path, PreprocessOptions{}).scene, kDefaultRmax);
  }();
  return img;
}

RenderRequest ch2_request(RenderMode mode) {
  const RbcImage& img = ch2();
  RenderRequest req;
  req.camera = default_camera(img.nx, img.ny, img.nz);
  req.controls = mode_defaults(mode);
  req.rays.jitter = 1;  // as the CLI renders
  return req;
}

void report(benchmark::State& state, uint64_t raypoints, uint64_t rays) {
  state.counters["raypoints"] = double(raypoints);
  state.counters["raypoints/s"] =
      benchmark::Counter(double(raypoints), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rays"] = double(rays);
}

void BM_Frame(benchmark::State& state, RenderMode mode) {
  if (ch2().slots.empty()) return state.SkipWithError("ch2.nii.gz not installed");
  const RenderRequest req = ch2_request(mode);
  auto backend = make_golden_backend(int(state.range(0)));
  weight_table();
  // One RenderOutput reused from frame to frame, as a viewer or a
  // walk-through loop keeps it (the first, cold frame is the warm-up).
  RenderOutput out;
  render(ch2(), req, *backend, out);
  double setup = 0, vu = 0;
  for (auto _ : state) {
    render(ch2(), req, *backend, out);
    benchmark::DoNotOptimize(out.results.data());
    setup += out.seconds_setup;
    vu += out.seconds_vu;
  }
  report(state, out.totals.visited, out.rays.rays.size());
  // Where a frame's time goes: ray setup, the VU backend, the rest (frames, metadata).
  state.counters["setup_ms"] = 1e3 * setup / double(state.iterations());
  state.counters["vu_ms"] = 1e3 * vu / double(state.iterations());
}

void BM_VuOnly(benchmark::State& state, RenderMode mode, const char* backend_name = "golden") {
  if (ch2().slots.empty()) return state.SkipWithError("ch2.nii.gz not installed");
  const RenderRequest req = ch2_request(mode);
  FrameRays fr = setup_rays(req.camera, ch2().nx, ch2().ny, ch2().nz, req.rays);
  fr.frame.threshold = req.controls.threshold;
  fr.frame.landing_run = req.controls.landing_run;
  std::copy(req.controls.materials, req.controls.materials + kMaterials, fr.frame.materials);
  auto backend = make_backend(backend_name, {.threads = int(state.range(0))});
  std::vector<RayResult> results;
  for (auto _ : state) {
    results = run_rays(ch2(), fr.frame, fr.rays, *backend);
    benchmark::DoNotOptimize(results.data());
  }
  uint64_t visited = 0;
  for (const auto& r : results) visited += r.count.visited;
  report(state, visited, fr.rays.size());
}

void BM_RaySetup(benchmark::State& state) {
  if (ch2().slots.empty()) return state.SkipWithError("ch2.nii.gz not installed");
  const RenderRequest req = ch2_request(RenderMode::kSurface);
  for (auto _ : state) {
    FrameRays fr = setup_rays(req.camera, ch2().nx, ch2().ny, ch2().nz, req.rays);
    benchmark::DoNotOptimize(fr.rays.data());
  }
}

}  // namespace

#define RBCVR_BENCH(fn, mode, name)                                                                   \
  BENCHMARK_CAPTURE(fn, name, mode)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime() \
      ->Repetitions(5)->ReportAggregatesOnly(true)
RBCVR_BENCH(BM_Frame, RenderMode::kSurface, ch2_surface);
RBCVR_BENCH(BM_Frame, RenderMode::kMip, ch2_mip);
RBCVR_BENCH(BM_VuOnly, RenderMode::kSurface, ch2_surface);
RBCVR_BENCH(BM_VuOnly, RenderMode::kMip, ch2_mip);
// The previous fast path (one ray at a time, scalar), same run: the speed-up of the 16-lane kernel.
BENCHMARK_CAPTURE(BM_VuOnly, ch2_surface_scalar, RenderMode::kSurface, "golden-scalar")
    ->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_VuOnly, ch2_mip_scalar, RenderMode::kMip, "golden-scalar")
    ->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
// The readable golden_ray, for the speed-up of the fast path.
BENCHMARK_CAPTURE(BM_VuOnly, ch2_surface_readable, RenderMode::kSurface, "golden-readable")
    ->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_VuOnly, ch2_mip_readable, RenderMode::kMip, "golden-readable")
    ->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_RaySetup)->Unit(benchmark::kMillisecond)->UseRealTime();

namespace {
// A cache-resident scene (a 64^3 ball of texture, 512 KiB image): the
// compute-bound rate, against which ch2's memory-bound one can be read.
const RbcImage& small_scene() {
  static const RbcImage img = [] {
    ShadedScene s{Volume8(64, 64, 64), Volume8(64, 64, 64)};
    for (int z = 0; z < 64; ++z)
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          const int r2 = (x - 32) * (x - 32) + (y - 32) * (y - 32) + (z - 32) * (z - 32);
          if (r2 < 30 * 30) s.intensity(x, y, z) = uint8_t(60 + (x * 7 + y * 13 + z * 3) % 180);
        }
    return encode_rbc(s, kDefaultRmax);
  }();
  return img;
}

void BM_SmallMip(benchmark::State& state, const char* backend_name) {
  const RbcImage& img = small_scene();
  RenderRequest req;
  req.camera = default_camera(64, 64, 64);
  req.controls = mode_defaults(RenderMode::kMip);
  FrameRays fr = setup_rays(req.camera, 64, 64, 64, req.rays);
  fr.frame.threshold = 0;
  fr.frame.landing_run = kInfiniteLanding;
  auto backend = make_backend(backend_name, {.threads = 1});
  std::vector<RayResult> results;
  for (auto _ : state) {
    results = run_rays(img, fr.frame, fr.rays, *backend);
    benchmark::DoNotOptimize(results.data());
  }
  uint64_t visited = 0;
  for (const auto& r : results) visited += r.count.visited;
  report(state, visited, fr.rays.size());
}
}  // namespace
BENCHMARK_CAPTURE(BM_SmallMip, fast, "golden")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SmallMip, scalar, "golden-scalar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SmallMip, readable, "golden-readable")->Unit(benchmark::kMillisecond);
