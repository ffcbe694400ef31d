// Speed of the clocked HLS unit beside the golden model (raypoints per second,
// one thread each), and the clocked system's frame time at 33 MHz for one and
// two units beside the paper's transaction-level model (timing_model.hpp).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>

#include "host_sw/perf/cache_model.hpp"
#include "host_sw/render/camera.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/perf/timing_model.hpp"
#include "sim/hls/system_model.hpp"
#include "sim/hls/hls_backend.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

struct Frame {
  RbcImage img;
  FrameParams frame;
  std::vector<RayParams> rays;
};

const Frame* get_frame(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Frame>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  auto f = std::make_unique<Frame>();
  if (name == "ch2") {
    const std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!std::filesystem::exists(ch2)) return nullptr;
    const Preprocessed p = preprocess(ch2, PreprocessOptions{});
    f->img = encode_rbc(p.scene, 3);
    RaySettings rs;  // 256x256 rays, step 0.95, 8x8 blocks: the paper's setting
    FrameRays fr = setup_rays(default_camera(f->img.nx, f->img.ny, f->img.nz), f->img.nx, f->img.ny, f->img.nz, rs);
    fr.frame.threshold = 40;
    fr.frame.landing_run = 2;
    f->frame = fr.frame;
    f->rays = std::move(fr.rays);
  } else {
    const std::string dir = std::string(RBCVR_TEST_DATA) + "/vectors/" + name;
    const TestVectors tv = read_vectors(dir);
    f->img = read_rbc(resolve_rbc_path(dir, tv));
    f->frame = tv.frame;
    f->rays = tv.rays;
  }
  return (cache[name] = std::move(f)).get();
}

const char* kFrames[] = {"surface", "mip", "mixed", "blend", "ch2"};

void BM_Golden(benchmark::State& state) {
  const Frame* f = get_frame(kFrames[state.range(0)]);
  if (!f) return state.SkipWithError("ch2 not installed");
  state.SetLabel(kFrames[state.range(0)]);
  uint64_t points = 0;
  for (auto _ : state) {
    for (const RayParams& r : f->rays) {
      const RayResult res = golden_ray(f->img, weight_table().data(), f->frame, r);
      points += res.count.visited;
      benchmark::DoNotOptimize(res);
    }
  }
  state.counters["raypoints/s"] = benchmark::Counter(double(points), benchmark::Counter::kIsRate);
}

void BM_Hls(benchmark::State& state) {
  const Frame* f = get_frame(kFrames[state.range(0)]);
  if (!f) return state.SkipWithError("ch2 not installed");
  state.SetLabel(kFrames[state.range(0)]);
  std::vector<RayResult> out(f->rays.size());
  uint64_t points = 0, clocks = 0;
  for (auto _ : state) {
    sim::UnitRunStats st;
    sim::run_hls_rays(f->img, weight_table().data(), f->frame, f->rays.data(), f->rays.size(), out.data(), {}, &st);
    points += st.raypoints;
    clocks += st.clocks;
  }
  state.counters["raypoints/s"] = benchmark::Counter(double(points), benchmark::Counter::kIsRate);
  state.counters["clocks/s"] = benchmark::Counter(double(clocks), benchmark::Counter::kIsRate);
}

// One frame on the clocked system from a cold Manhattan cache, beside the
// transaction-level model on the same frame and cache organisation.
void BM_System(benchmark::State& state) {
  const Frame* f = get_frame(kFrames[state.range(0)]);
  if (!f) return state.SkipWithError("ch2 not installed");
  const int vus = int(state.range(1));
  sim::SystemConfig cfg;
  cfg.vus = vus;
  cfg.hit_under_miss = state.range(2) != 0;
  state.SetLabel(std::string(kFrames[state.range(0)]) + (vus == 1 ? " 1 VU" : " 2 VUs") +
                 (cfg.hit_under_miss ? " hit-under-miss" : ""));
  sim::SystemStats st;
  for (auto _ : state) {
    auto cache = make_cache(CacheKind::kManhattan);
    cache->invalidate();
    st = sim::run_system(f->img, weight_table().data(), f->frame, f->rays, *cache, cfg);
  }
  const FrameTrace trace = trace_frame(f->img, weight_table().data(), f->frame, f->rays, 1);
  auto cache = make_cache(CacheKind::kManhattan);
  cache->invalidate();
  const FrameTiming paper = simulate_frame(trace, *cache, vus);
  state.counters["raypoints"] = double(st.raypoints);
  state.counters["clocks"] = double(st.clocks);
  state.counters["frame_ms"] = st.ns() * 1e-6;
  state.counters["frame_Hz"] = st.frame_rate_hz();
  state.counters["hit_ratio"] = st.hit_ratio();
  state.counters["clk/raypoint"] = double(st.clocks) / double(st.raypoints ? st.raypoints : 1);
  state.counters["paper_ms"] = paper.ns * 1e-6;
  state.counters["paper_Hz"] = paper.frame_rate_hz();
  state.counters["paper_hit_ratio"] = paper.counts.hit_ratio();
}

}  // namespace

BENCHMARK(BM_Golden)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hls)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_System)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1, 2}, {0}})
    ->Args({4, 2, 1})
    ->Args({2, 2, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
