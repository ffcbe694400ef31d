// rbcvr cosim: a test-vector directory through the Verilog RTL under
// Verilator. By default the whole card (sim/rtl/rtl_system.hpp) on the
// simulated PCI bus; --lockstep runs the card's RTL VU and its HLS twin on
// one input stream instead (sim/rtl/lockstep.hpp: the board's rbcvr_vu_fit
// against hls::VuFit, or with --card k1 rbcvr_vu against hls::Vu) and names
// the first difference.
// The results are compared with the directory's results.bin and with golden;
// the clocks, modeled time, hit ratio and bus cycles are printed.
#ifdef RBCVR_HAVE_RTL
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>

#include "host_sw/cli/command.hpp"
#include "host_sw/cli/options.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "sim/rtl/lockstep.hpp"
#include "tables/weight_table.hpp"

namespace rbcvr::cli {
namespace {

struct CosimArgs {
  std::string dir, scene, out, trace, timeline, card = "board";
  uint64_t timeline_bucket = 0;
  int vus = 2, threads = 0, host_latency_timer = 0;
  uint32_t seed = 0;
  bool faults = false, lockstep = false, quiet = false, hit_under_miss = false, poll = false,
       fill_queue = false;
};

// How many rays differ from `want` (results.bin's fields), and the first.
struct Compare {
  size_t differ = 0, first = 0;
};
Compare compare(const std::vector<RayResult>& got, const std::vector<RayResult>& want) {
  Compare c;
  for (size_t i = 0; i < got.size(); ++i)
    if (!same_record(got[i], want[i]) && c.differ++ == 0) c.first = i;
  return c;
}

std::string describe(const RayResult& r) {
  char b[160];
  std::snprintf(b, sizeof b, "O=%u A=%u,%u,%u,%u landed=%u visited=%u empty=%u", unsigned(r.opaque), r.acc[0],
                r.acc[1], r.acc[2], r.acc[3], unsigned(r.landed), r.count.visited, r.count.empty);
  return b;
}

double pct(uint64_t part, uint64_t whole) { return whole ? 100.0 * double(part) / double(whole) : 0.0; }

int run_cosim(const CosimArgs& a) {
  if (!std::filesystem::is_directory(a.dir)) throw Error(a.dir + ": not a test-vector directory");
  const TestVectors tv = read_vectors(a.dir);
  const std::string rbc = a.scene.empty() ? resolve_rbc_path(a.dir, tv) : a.scene;
  const RbcImage img = read_rbc(rbc);
  if (!tv.results.empty() && tv.results.size() != tv.rays.size())
    throw Error(a.dir + "/results.bin: " + std::to_string(tv.results.size()) + " results for " +
                std::to_string(tv.rays.size()) + " rays in rays.bin");
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  check_frame(setup);
  check_rays(tv.rays);

  std::vector<RayResult> got;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  if (a.lockstep && !a.timeline.empty())
    throw Error("cosim: --timeline records the whole card on the bus; --lockstep runs a VU alone");
  if (a.lockstep) {
    sim::LockstepOptions lo;
    lo.rtl_seed = a.seed ? a.seed : 1;
    lo.trace_path = a.trace;
    // The board's VU carries the two counters of a result record (Stats 2).
    constexpr int kBoardVuStats = 2;
    const sim::LockstepReport rep = a.card == "k1" ? sim::run_lockstep(img, setup.weights, tv.frame, tv.rays, lo)
                                                   : sim::run_lockstep_fit(kBoardVuStats, img, setup.weights,
                                                                           tv.frame, tv.rays, lo);
    if (!rep.match) std::printf("lockstep: first difference at %s\n", rep.mismatch.c_str());
    else std::printf("lockstep: no difference in %llu clocks\n", static_cast<unsigned long long>(rep.clocks));
    if (!rep.finished) throw Error("cosim --lockstep: the units did not finish the rays");
    if (rep.errors) throw Error("cosim --lockstep: a unit raised an error flag");
    got = rep.results;
    if (!rep.match) throw Error("cosim --lockstep: the RTL VU and its HLS twin differ (" + rep.mismatch + ")");
  } else {
    BackendOptions bo;
    bo.card = a.card;
    bo.vus = a.vus;
    bo.seed = a.seed;
    bo.faults = a.faults;
    bo.hit_under_miss = a.hit_under_miss;
    bo.fill_queue = a.fill_queue;
    bo.poll = a.poll;
    bo.host_latency_timer = a.host_latency_timer;
    bo.trace_path = a.trace;
    bo.timeline_path = a.timeline;
    bo.timeline_bucket = a.timeline_bucket;
    if (!a.quiet)
      bo.progress = [](uint64_t clocks, size_t done, size_t total) {
        std::fprintf(stderr, "cosim: %llu clocks, %zu of %zu rays back\n", static_cast<unsigned long long>(clocks),
                     done, total);
      };
    const RunStats st = make_backend("rtl", bo)->run(setup, tv.rays, got);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto c = [&st](const char* name) { return static_cast<unsigned long long>(st.counter(name)); };
    const uint64_t bus_total = st.counter("bus_fills") + st.counter("bus_ray_writes") +
                               st.counter("bus_result_reads") + st.counter("bus_polls") + st.counter("bus_other") +
                               st.counter("bus_idle");
    auto share = [&](const char* name) { return pct(st.counter(name), bus_total); };
    const std::string host_lt =
        a.host_latency_timer ? ", latency timer " + std::to_string(a.host_latency_timer) : std::string();
    std::printf("rtl %s, %d VU%s%s, host %s%s: %zu rays, %llu raypoints\n", a.card.c_str(), a.vus,
                a.vus > 1 ? "s" : "", a.vus > 1 && a.hit_under_miss ? ", hit-under-miss cache" : a.fill_queue ? ", fill queue" : "",
                a.poll ? "polling STATUS" : "on INTA#", host_lt.c_str(), tv.rays.size(),
                static_cast<unsigned long long>(st.raypoints));
    std::printf("clocks %llu = %.3f ms at 33 MHz; fetches %llu, hits %llu, misses %llu, hit ratio %.1f%%\n",
                static_cast<unsigned long long>(st.clocks), st.ns() * 1e-6, static_cast<unsigned long long>(st.fetches),
                static_cast<unsigned long long>(st.hits), static_cast<unsigned long long>(st.misses),
                100.0 * st.hit_ratio());
    std::printf("bus cycles: line fills %llu (%.1f%%), ray writes %llu (%.1f%%), result reads %llu (%.1f%%), "
                "status polls %llu (%.1f%%), config/other %llu (%.1f%%), idle %llu (%.1f%%)\n",
                c("bus_fills"), share("bus_fills"), c("bus_ray_writes"), share("bus_ray_writes"),
                c("bus_result_reads"), share("bus_result_reads"), c("bus_polls"), share("bus_polls"),
                c("bus_other"), share("bus_other"), c("bus_idle"), share("bus_idle"));
    std::printf("line fills waiting for the bus %llu clocks; VU without a ray %llu", c("fill_wait_clocks"),
                c("vu0_idle_clocks"));
    if (a.vus > 1) std::printf(" and %llu", c("vu1_idle_clocks"));
    std::printf(" clocks");
    if (a.card == "board") {
      std::printf(", waiting for an element %llu", c("vu0_wait_clocks"));
      if (a.vus > 1) std::printf(" and %llu", c("vu1_wait_clocks"));
      std::printf(" clocks");
    }
    std::printf("\n");
    if (!a.timeline.empty()) std::printf("timeline: %s\n", a.timeline.c_str());
    if (a.faults)
      std::printf("faults: host memory retries %llu, disconnects %llu, wait states %llu; GNT# removals %llu\n",
                  c("memory_retries"), c("memory_disconnects"), c("memory_wait_states"), c("gnt_removals"));
    // CPU seconds beside wall: on a shared machine the wall time is mostly
    // other people's work, the CPU time is this run's.
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf("co-simulation: %.2f s wall, %.2f s CPU, %.2f M clocks/s (%.2f M clocks per CPU second), %.0f rays/s\n",
                wall, cpu, wall > 0 ? double(st.clocks) / wall * 1e-6 : 0.0,
                cpu > 0 ? double(st.clocks) / cpu * 1e-6 : 0.0, wall > 0 ? double(tv.rays.size()) / wall : 0.0);
  }
  if (!a.out.empty()) write_file_atomic(a.out, pack_results(got));

  // Against the directory's known answers and against golden.
  std::string failures;
  if (!tv.results.empty()) {
    const Compare c = compare(got, tv.results);
    const bool bytes = pack_results(got) == read_file(a.dir + "/results.bin");
    if (c.differ == 0 && bytes) {
      std::printf("results.bin: %zu rays byte for byte\n", got.size());
    } else {
      std::printf("results.bin: %zu of %zu rays differ, first ray %zu: %s, results.bin %s\n", c.differ, got.size(),
                  c.first, describe(got[c.first]).c_str(), describe(tv.results[c.first]).c_str());
      failures += " results.bin";
    }
  } else {
    std::printf("results.bin: none in %s\n", a.dir.c_str());
  }
  std::vector<RayResult> golden;
  make_backend("golden", {.threads = a.threads})->run(setup, tv.rays, golden);
  const Compare g = compare(got, golden);
  if (g.differ == 0) {
    std::printf("golden: %zu rays equal\n", got.size());
  } else {
    std::printf("golden: %zu of %zu rays differ, first ray %zu: %s, golden %s\n", g.differ, got.size(), g.first,
                describe(got[g.first]).c_str(), describe(golden[g.first]).c_str());
    failures += " golden";
  }
  if (!failures.empty()) throw Error("cosim: the RTL's results differ from" + failures);
  return 0;
}

const Registration reg(
    "cosim", "Run a test-vector directory through the Verilog RTL (the whole card on PCI, or --lockstep)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<CosimArgs>();
      sub.add_option("vectors", a->dir, "VECTORS_DIR with frame.json, rays.bin (and results.bin)")->required();
      sub.add_option("--scene", a->scene, "the .rbc to render (default: frame.json's rbc)");
      add_vus(sub, a->vus);
      add_trace(sub, a->trace);
      add_seed(sub, a->seed);
      add_card(sub, a->card);
      sub.add_flag("--faults", a->faults,
                   "random PCI wait states, disconnects, retries and GNT# removal (seeded by --seed)");
      sub.add_flag("--lockstep", a->lockstep,
                   "run the card's RTL VU and its HLS twin (hls::VuFit on the board, hls::Vu on k1) on the same "
                   "input stream and print the first difference");
      sub.add_flag("--hit-under-miss", a->hit_under_miss,
                   "with --card k1: its cache controller serves the other VU's hits while a fill is on the bus "
                   "(default: one request at a time, as the paper's); the board's cache device has it built in");
      sub.add_flag("--fill-queue", a->fill_queue,
                   "the board's cache device with the fill queue (a second miss's fill follows the first on the "
                   "bus at once; 16-bit tags, so an MDRP write sweeps the cache); two VUs");
      sub.add_flag("--poll", a->poll, "the host polls STATUS instead of waiting for the card's INTA#");
      sub.add_option("--host-latency-timer", a->host_latency_timer,
                     "the host CPU's PCI latency timer in clocks: once it has run out and GNT# is gone, the host "
                     "ends its ray burst so that a waiting line fill gets the bus (default: 255, or 16 with "
                     "--faults)")
          ->check(CLI::Range(1, 255));
      sub.add_option("--timeline", a->timeline,
                     "write the frame over time here (rbcvr-timeline-1 JSON: bus clocks by kind and each VU's "
                     "busy, wait and idle clocks per bucket; scripts/charts/timeline.py draws it)");
      sub.add_option("--timeline-bucket", a->timeline_bucket, "clocks in one --timeline bucket (default " + std::to_string(kDefaultTimelineBucket) + ")")
          ->check(CLI::Range(uint64_t(1), uint64_t(1) << 32));
      sub.add_option("-o,--output", a->out, "write the RTL's results.bin here");
      sub.add_flag("-q,--quiet", a->quiet, "no progress on stderr");
      add_threads(sub, a->threads);
      return [a] { return run_cosim(*a); };
    });

}  // namespace
}  // namespace rbcvr::cli
#endif  // RBCVR_HAVE_RTL
