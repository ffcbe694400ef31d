// The whole RTL card on the simulated PCI bus: co-simulation speed (clocks/s,
// rays/s of wall time) and the modeled frame time at 33 MHz, ray set-up and
// result traffic on the bus included, beside the paper's 568 ms, the
// transaction-level model (host_sw/perf/timing_model.hpp), the clocked system
// model (sim/hls/system_model.hpp) and the PCI bandwidth bounds, on the paper's
// figure 14a view: ch2, rbcvr table1's far view (far_view()), 256x256 rays,
// step 0.95, rmax 3, T 40, L 4, every material opaque. Each frame runs once
// (Iterations(1)); docs/rtl.md quotes the numbers.
//
//   build-d/tests/rtl/bench_rtl_system --benchmark_out=rtl.json --benchmark_out_format=json
//
// With RBCVR_TIMELINE_DIR set, every frame also records its timeline
// (RtlSystemOptions::timeline_bucket, 4096 clocks) and writes it there as
// rbcvr-timeline-1 JSON named after the benchmark's arguments
// (scripts/charts/timeline.py draws it; docs/figures/board_timeline.png).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>

#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "host_sw/perf/frame_bounds.hpp"
#include "host_sw/perf/table1.hpp"
#include "host_sw/perf/timing_model.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "sim/hls/system_model.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

constexpr double kPaperMs = 568.0;  // figure 14a, one VU, the paper's simulator

struct Frame {
  RbcImage img;
  FrameParams frame;
  std::vector<RayParams> rays;
};

// "far" issues its rays in 8x8 screen blocks (Table1Settings), "far-bN" in
// N x N blocks (1x1 blocks are scanlines), "far-hilbert" along a Hilbert
// curve (RayOrder::kHilbert): the same rays and results, another order, so
// another hit ratio (docs/rtl.md, the orders measured).
const char* kFrames[] = {"mip", "far", "far-b2", "far-hilbert", "far-b1", "far-b4", "far-b16"};

const Frame* get_frame(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Frame>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  auto f = std::make_unique<Frame>();
  if (name.rfind("far", 0) == 0) {
    const std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!std::filesystem::exists(ch2)) return nullptr;
    const Preprocessed p = preprocess(ch2, PreprocessOptions{});
    f->img = encode_rbc(p.scene, kDefaultRmax);
    Table1Settings s;  // 256x256 rays, step 0.95, 8x8 screen blocks, T 40, L 4
    if (name == "far-hilbert")
      s.rays.order = RayOrder::kHilbert;
    else if (name.size() > 5)
      s.rays.block = std::stoi(name.substr(5));
    FrameRays fr = setup_rays(far_view(f->img.nx, f->img.ny, f->img.nz), f->img.nx, f->img.ny, f->img.nz, s.rays);
    fr.frame.threshold = s.threshold;
    fr.frame.landing_run = s.landing_run;
    for (auto& m : fr.frame.materials) m = kOpaque;  // as measure_view: a thresholded surface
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

double ms(uint64_t clocks) { return double(clocks) * kPciClockNs * 1e-6; }

// One frame through the RTL system from a cold cache. Args: frame, VUs,
// poll_gap_max (0: the host waits for INTA#, no polling), the host's latency timer (0: 255), host memory's initial
// latency (8: the paper's 450 ns line fill), hit-under-miss (1) or the
// simple cache controller (0), the card: the board (0), the k+1 study card
// (1; the only one with hit-under-miss) or the board with the fill queue (2).
void BM_RtlSystem(benchmark::State& state) {
  const Frame* f = get_frame(kFrames[state.range(0)]);
  if (!f) return state.SkipWithError("ch2 not installed");
  const int vus = int(state.range(1));
  sim::RtlSystemOptions opt;
  opt.vus = vus;
  opt.interrupts = state.range(2) == 0;
  if (!opt.interrupts) opt.poll_gap_max = int(state.range(2));
  opt.host_latency_timer = int(state.range(3));
  opt.memory_first_trdy = int(state.range(4));
  opt.hit_under_miss = state.range(5) != 0;
  opt.card = state.range(6) == 1 ? sim::RtlCard::kK1 : sim::RtlCard::kBoard;
  opt.fill_queue = state.range(6) == 2;
  const char* timeline_dir = std::getenv("RBCVR_TIMELINE_DIR");
  if (timeline_dir && *timeline_dir) opt.timeline_bucket = kDefaultTimelineBucket;
  state.SetLabel(std::string(sim::rtl_card_name(opt.card)) + " " + kFrames[state.range(0)] +
                 (vus == 1 ? " 1 VU" : " 2 VUs") +
                 (vus == 2 && opt.hit_under_miss ? " hit-under-miss" : "") +
                 (opt.fill_queue ? " fill queue" : "") + (opt.interrupts ? "" : " polling") +
                 (opt.host_latency_timer ? " host LT " + std::to_string(opt.host_latency_timer) : ""));
  sim::RtlSystemStats st;
  double wall = 0, cpu = 0;
  for (auto _ : state) {
    sim::RtlSystem sys(opt);
    sys.load_volume(f->img);
    std::vector<RayResult> out;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    st = sys.run_frame(weight_table().data(), f->frame, f->rays, out);
    cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (opt.timeline_bucket) {
    char name[160];
    std::snprintf(name, sizeof name, "/timeline_%d_%d_%d_%d_%d_%d_%d.json", int(state.range(0)), int(state.range(1)),
                  int(state.range(2)), int(state.range(3)), int(state.range(4)), int(state.range(5)),
                  int(state.range(6)));
    write_file_atomic(std::string(timeline_dir) + name, sim::timeline_json(st.timeline));
  }
  const sim::BusCycles& b = st.bus;
  state.counters["rays"] = double(f->rays.size());
  state.counters["raypoints"] = double(st.raypoints);
  state.counters["clocks"] = double(st.clocks);
  state.counters["frame_ms"] = st.ns() * 1e-6;
  state.counters["x_paper"] = kPaperMs / (st.ns() * 1e-6);
  state.counters["hit_ratio"] = st.hit_ratio();
  state.counters["misses"] = double(st.misses);
  state.counters["bus_fill_ms"] = ms(b.fills);
  state.counters["bus_ray_ms"] = ms(b.ray_writes);
  state.counters["bus_result_ms"] = ms(b.result_reads);
  state.counters["bus_poll_ms"] = ms(b.polls);
  state.counters["bus_other_ms"] = ms(b.other);
  state.counters["bus_idle_ms"] = ms(b.idle);
  state.counters["fill_wait_ms"] = ms(st.fill_wait_clocks);
  state.counters["vu0_idle_ms"] = ms(st.vu_idle_clocks[0]);
  state.counters["vu1_idle_ms"] = ms(st.vu_idle_clocks[1]);
  state.counters["wall_s"] = wall;
  state.counters["clocks/s"] = wall > 0 ? double(st.clocks) / wall : 0;
  // The frame's CPU seconds (the process's: the co-simulation is one
  // thread), the figure to compare on a shared machine.
  state.counters["cpu_s"] = cpu;
  state.counters["clocks/cpu_s"] = cpu > 0 ? double(st.clocks) / cpu : 0;
  // The limits on the same frame (host_sw/perf/frame_bounds.hpp), so a frame
  // time reads as how close to which: the compulsory misses' fills at the
  // board's bus clocks a fill plus the host traffic this run had (rays,
  // results, status), the bus bound of this run's own traffic (the busy bus),
  // and the VU bound (every raypoint a hit).
  if (opt.card == sim::RtlCard::kBoard) {
    BoundsParams bp;
    bp.vus = vus;
    bp.clocks_per_raypoint = sim::kBoardHitClocks + 3;
    bp.fill_bus_clocks = sim::kBoardFillHold;
    const FrameBounds fb = frame_bounds(trace_frame(f->img, weight_table().data(), f->frame, f->rays, 0), bp);
    const double host_ms = ms(b.ray_writes + b.result_reads + b.polls);
    state.counters["compulsory_lines"] = double(fb.distinct_lines);
    state.counters["compulsory_bound_ms"] = fb.compulsory_fill_ns * 1e-6 + host_ms;
    state.counters["bus_bound_ms"] = st.ns() * 1e-6 - ms(b.idle);
    state.counters["vu_bound_ms"] = fb.vu_ns * 1e-6;
  }
  state.counters["rays/s"] = wall > 0 ? double(f->rays.size()) / wall : 0;
}

// The clocked system model and the paper's transaction-level model on the
// same frame, and the PCI bandwidth bound (the line fills alone).
void BM_Models(benchmark::State& state) {
  const Frame* f = get_frame(kFrames[state.range(0)]);
  if (!f) return state.SkipWithError("ch2 not installed");
  const int vus = int(state.range(1));
  state.SetLabel(std::string(kFrames[state.range(0)]) + (vus == 1 ? " 1 VU" : " 2 VUs"));
  sim::SystemStats st, hum, board;
  for (auto _ : state) {
    auto board_cache = make_cache(CacheKind::kManhattan);
    board = sim::run_system(f->img, weight_table().data(), f->frame, f->rays, *board_cache,
                            sim::SystemConfig::board(vus));
    sim::SystemConfig cfg;
    cfg.vus = vus;
    auto cache = make_cache(CacheKind::kManhattan);
    st = sim::run_system(f->img, weight_table().data(), f->frame, f->rays, *cache, cfg);
    cfg.hit_under_miss = true;
    cache = make_cache(CacheKind::kManhattan);
    hum = sim::run_system(f->img, weight_table().data(), f->frame, f->rays, *cache, cfg);
  }
  const FrameTrace trace = trace_frame(f->img, weight_table().data(), f->frame, f->rays, 1);
  auto cache = make_cache(CacheKind::kManhattan);
  const FrameTiming paper = simulate_frame(trace, *cache, vus);
  state.counters["system_model_board_ms"] = board.ns() * 1e-6;
  state.counters["system_model_ms"] = st.ns() * 1e-6;
  state.counters["system_model_hum_ms"] = hum.ns() * 1e-6;
  state.counters["system_hit_ratio"] = st.hit_ratio();
  state.counters["timing_model_ms"] = paper.ns * 1e-6;
  state.counters["pci_fill_bound_ms"] = paper.pci_bound_ns * 1e-6;
  state.counters["paper_ms"] = kPaperMs;
}

}  // namespace

BENCHMARK(BM_RtlSystem)
    // The board: the figure 14a frame in 8x8 blocks and in Hilbert order, MIP; 1 and 2 VUs.
    ->ArgsProduct({{1, 3, 0}, {1, 2}, {0}, {0}, {8}, {0}, {0}})
    // The board's bus knob: the host's latency timer cuts its ray bursts for a fill.
    ->ArgsProduct({{1, 3}, {2}, {0}, {2, 4, 8, 16}, {8}, {0}, {0}})
    // The board with the fill queue in its cache device, alone and with a short host latency timer.
    ->ArgsProduct({{1, 3, 0}, {2}, {0}, {0, 4}, {8}, {0}, {2}})
    // The k+1 study card, as docs/rtl.md measured it before the board.
    ->ArgsProduct({{0, 1}, {1, 2}, {0}, {0}, {8}, {0}, {1}})
    ->Args({0, 2, 0, 0, 8, 1, 1})
    ->Args({1, 2, 0, 0, 8, 1, 1})
    ->Args({1, 1, 256, 0, 8, 0, 1})
    ->Args({1, 2, 256, 0, 8, 0, 1})
    ->Args({1, 2, 256, 0, 8, 1, 1})
    ->Args({1, 2, 16, 0, 8, 0, 1})
    ->Args({1, 2, 0, 8, 8, 0, 1})
    ->Args({1, 2, 0, 0, 5, 0, 1})
    ->Args({1, 2, 0, 0, 5, 1, 1})
    ->ArgsProduct({{2, 3, 4, 5, 6}, {2}, {0}, {0}, {8}, {0, 1}, {1}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Models)->ArgsProduct({{0, 1}, {1, 2}})->Args({3, 2})->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
