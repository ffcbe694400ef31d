// rbcvr table1: the paper's Table 1 (section 7) for a volume: a far and a
// magnified view, the paper's columns for every cache organisation beside the
// paper's own rows, and a hit-ratio sweep from far to walk-through.
#include <chrono>
#include <cstdio>
#include <string>

#include "host_sw/cli/command.hpp"
#include "host_sw/cli/options.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/perf/table1.hpp"
#include "host_sw/preprocess/scene_source.hpp"
#include "tables/weight_table.hpp"

namespace rbcvr::cli {

namespace {

struct Table1Args {
  std::string source = "/usr/share/mricron/templates/ch2.nii.gz";
  std::string prefix;
  ClassifyArgs classify;
  int size = 256, rmax = kDefaultRmax, sweep = 8, lines = kCacheLines, threads = 0;
  int threshold = kSurfaceThreshold, landing = kSurfaceLandingRun;
  double step = 0.95;
  bool clocked = false;
  bool rtl = false;
  uint64_t max_voxels = InputLimits::kDefaultMaxVoxels;
};

// The board's clocked system model ("hls-system": one or two clocked VUs,
// the board's cache controller, PCI burst fills) on the same views, beside
// the paper's transaction-level model, and with --rtl the board itself
// co-simulated on its PCI bus ("rtl": every ray write, result read and fill
// on the bus), so the performance models are read against the card. Each
// goes through the VuBackend door like any model, and its clocks come from
// the RunStats it returns.
std::string clocked_markdown(const RbcImage& img, const Table1Result& t, bool rtl) {
  if (rtl && !has_backend("rtl")) throw Error("table1 --rtl: this rbcvr was built without the Verilator models");
  std::string md = "\n## The board: clocked system model" + std::string(rtl ? ", co-simulated RTL" : "") +
                   " and transaction-level model (Manhattan cache, 33 MHz)\n\n"
                   "| view | VUs | clocks | clocked [ms] | clocked [Hz] | hit ratio | model [ms] | model [Hz] |" +
                   std::string(rtl ? " board RTL [ms] | RTL [Hz] | clocked / RTL |" : "") + "\n|---|---:|---:|---:|---:|---:|---:|---:|" +
                   std::string(rtl ? "---:|---:|---:|" : "") + "\n";
  for (const ViewResult& v : t.rows) {
    FrameRays fr = setup_rays(v.camera, img.nx, img.ny, img.nz, t.settings.rays);
    fr.frame.threshold = v.frame.threshold;
    fr.frame.landing_run = v.frame.landing_run;
    for (int m = 0; m < kMaterials; ++m) fr.frame.materials[m] = v.frame.materials[m];
    const CacheResult& model = v.cache(CacheKind::kManhattan);
    for (int vus = 1; vus <= 2; ++vus) {
      // A fresh back end: its cache starts invalid, as the model's does.
      const auto run = [&](const char* name) {
        auto backend = make_backend(name, {.vus = vus});
        std::vector<RayResult> results;
        return backend->run(FrameSetup{&img, weight_table().data(), fr.frame}, fr.rays, results);
      };
      const RunStats st = run("hls-system");
      const FrameTiming& ft = vus == 1 ? model.one_vu : model.two_vu;
      char row[256];
      std::snprintf(row, sizeof row, "| %s | %d | %llu | %.1f | %.2f | %.1f%% | %.1f | %.2f |", v.name.c_str(), vus,
                    static_cast<unsigned long long>(st.clocks), st.ns() * 1e-6, st.clocks ? 1e9 / st.ns() : 0.0,
                    100.0 * st.hit_ratio(), ft.ns * 1e-6, ft.frame_rate_hz());
      md += row;
      if (rtl) {
        const RunStats rt = run("rtl");
        std::snprintf(row, sizeof row, " %.1f | %.2f | %.3f |", rt.ns() * 1e-6, rt.clocks ? 1e9 / rt.ns() : 0.0,
                      rt.clocks ? st.ns() / rt.ns() : 0.0);
        md += row;
      }
      md += "\n";
    }
  }
  return md;
}

int run_table1_cmd(const Table1Args& a) {
  const auto t0 = std::chrono::steady_clock::now();
  // Both files or neither: they are renamed into place only when both are written.
  OutputTransaction outputs({a.source, a.classify.labels});
  if (!a.prefix.empty()) {
    check_output_path(a.prefix + ".json");
    check_output_path(a.prefix + ".md");
  }
  SceneSourceOptions so;
  so.preprocess.limits.max_voxels = a.max_voxels;
  so.rmax = a.rmax;
  apply_classify(a.classify, so.preprocess);
  so.preprocess.threads = a.threads;
  const LoadedScene scene = load_scene(a.source, so);
  const std::string source =
      scene.from_rbc ? a.source : a.source + " (default preprocessing, rmax " + std::to_string(a.rmax) + ")";
  Table1Settings s;
  s.rays.width = s.rays.height = a.size;
  s.rays.step = a.step;
  s.threshold = uint8_t(a.threshold);
  s.landing_run = uint16_t(a.landing);
  s.lines = a.lines;
  s.threads = a.threads;
  s.sweep_steps = a.sweep;
  validate_settings(s.rays);
  const Table1Result t = run_table1(scene.image, weight_table().data(), source, s);
  std::string md = table1_markdown(t);
  if (a.clocked || a.rtl) md += clocked_markdown(scene.image, t, a.rtl);
  std::fputs(md.c_str(), stdout);
  if (!a.prefix.empty()) {
    write_file_atomic(a.prefix + ".json", table1_json(t));
    write_file_atomic(a.prefix + ".md", md);
    outputs.commit();
    std::printf("\nwrote %s.json, %s.md\n", a.prefix.c_str(), a.prefix.c_str());
  }
  std::printf("time [s]    %.2f\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}

const Registration reg{
    "table1", "Reproduce the paper's Table 1: raypoints, cache misses/hits, times, for every cache organisation",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<Table1Args>();
      sub.add_option("source", a->source, "IN.rbc | IN.nii.gz | synthetic:NAME[:N] (NIfTI is preprocessed)")
          ->capture_default_str();
      sub.add_option("-o,--output", a->prefix, "write PREFIX.json and PREFIX.md");
      sub.add_option("--size", a->size, "rays per image side")->check(CLI::Range(16, 4096))->capture_default_str();
      sub.add_option("--step", a->step, "raypoint distance in grid units")->capture_default_str();
      add_rmax(sub, a->rmax);
      add_classify(sub, a->classify);
      add_threshold(sub, a->threshold);
      add_landing_run(sub, a->landing);
      sub.add_option("--lines", a->lines, "cache lines")->check(CLI::Range(1, 65536))->capture_default_str();
      sub.add_option("--sweep", a->sweep, "views in the far-to-walk-through sweep")
          ->check(CLI::Range(2, 64))
          ->capture_default_str();
      add_threads(sub, a->threads);
      sub.add_option("--max-voxels", a->max_voxels, "input budget: voxels of one input volume, checked from its header")
          ->check(CLI::Range(uint64_t(1), uint64_t(1) << 36))
          ->capture_default_str();
      sub.add_flag("--clocked", a->clocked,
                   "also run the clocked system back end (hls-system, 1 and 2 VUs) on both views, beside the "
                   "transaction-level model");
      sub.add_flag("--rtl", a->rtl,
                   "also co-simulate the board (rtl: the Verilog devices on the simulated PCI bus, 1 and 2 VUs) on "
                   "both views beside the clocked model (implies --clocked; minutes)");
      return [a] { return run_table1_cmd(*a); };
    }};

}  // namespace

}  // namespace rbcvr::cli
