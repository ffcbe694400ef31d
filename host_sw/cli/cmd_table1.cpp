// rbcvr table1: the paper's Table 1 (section 7) for a volume: a far and a
// magnified view, the paper's columns for every cache organisation beside the
// paper's own rows, and a hit-ratio sweep from far to walk-through.
#include <chrono>
#include <cstdio>
#include <string>

#include "command.hpp"
#include "encoder.hpp"
#include "error.hpp"
#include "file_io.hpp"
#include "preprocess.hpp"
#include "table1.hpp"
#include "vu_system.hpp"
#include "weight_table.hpp"

namespace rbcvr::cli {

namespace {

struct Table1Args {
  std::string source = "/usr/share/mricron/templates/ch2.nii.gz";
  std::string rbc, prefix;
  int size = 256, rmax = kDefaultRmax, threshold = 40, landing = 4, sweep = 8, lines = kCacheLines, threads = 0;
  double step = 0.95;
  bool clocked = false;
};

// The clocked HLS system (hls/vu_system.hpp: one or two clocked VUs, the
// Manhattan cache, PCI burst fills) on the same views, beside the paper's
// transaction-level model, so the two performance models can be compared.
std::string clocked_markdown(const RbcImage& img, const Table1Result& t) {
  std::string md = "\n## Clocked HLS system vs transaction-level model (Manhattan cache, 33 MHz)\n\n"
                   "| view | VUs | clocks | clocked [ms] | clocked [Hz] | hit ratio | model [ms] | model [Hz] |\n"
                   "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ViewResult& v : t.rows) {
    FrameRays fr = setup_rays(v.camera, img.nx, img.ny, img.nz, t.settings.rays);
    fr.frame.threshold = v.frame.threshold;
    fr.frame.landing_run = v.frame.landing_run;
    for (int m = 0; m < kMaterials; ++m) fr.frame.materials[m] = v.frame.materials[m];
    const CacheResult& model = v.cache(CacheKind::kManhattan);
    for (int vus = 1; vus <= 2; ++vus) {
      hls::SystemConfig cfg;
      cfg.vus = vus;
      auto cache = make_cache(CacheKind::kManhattan, t.settings.lines);
      cache->invalidate();
      const hls::SystemStats st = hls::run_system(img, weight_table().data(), fr.frame, fr.rays, *cache, cfg);
      if (st.errors) throw Error("clocked system: a VU raised its error flag on view " + v.name);
      const FrameTiming& ft = vus == 1 ? model.one_vu : model.two_vu;
      char row[256];
      std::snprintf(row, sizeof row, "| %s | %d | %llu | %.1f | %.2f | %.1f%% | %.1f | %.2f |\n", v.name.c_str(), vus,
                    static_cast<unsigned long long>(st.clocks), st.ns() * 1e-6, st.frame_rate_hz(),
                    100.0 * st.hit_ratio(), ft.ns * 1e-6, ft.frame_rate_hz());
      md += row;
    }
  }
  return md;
}

int run_table1_cmd(const Table1Args& a) {
  // Everything the user typed is checked before any work or output.
  if (a.size < 16 || a.size > 4096) throw Error("--size " + std::to_string(a.size) + " out of range 16..4096");
  if (a.rmax < 0 || a.rmax > kMaxRmax)
    throw Error("--rmax " + std::to_string(a.rmax) + " out of range 0.." + std::to_string(kMaxRmax));
  if (a.threshold < 0 || a.threshold > 255) throw Error("--threshold " + std::to_string(a.threshold) + " out of range 0..255");
  if (a.landing < 0 || a.landing > kInfiniteLanding)
    throw Error("--landing-run " + std::to_string(a.landing) + " out of range 0..4095");
  if (a.lines < 1 || a.lines > 65536) throw Error("--lines " + std::to_string(a.lines) + " out of range 1..65536");
  if (a.sweep < 2 || a.sweep > 64) throw Error("--sweep " + std::to_string(a.sweep) + " out of range 2..64");

  const auto t0 = std::chrono::steady_clock::now();
  RbcImage img;
  std::string source;
  if (!a.rbc.empty()) {
    img = read_rbc(a.rbc);
    source = a.rbc;
  } else {
    PreprocessOptions po;
    po.threads = a.threads;
    img = encode_rbc(preprocess(a.source, po).scene, a.rmax);
    source = a.source + " (default preprocessing, rmax " + std::to_string(a.rmax) + ")";
  }
  Table1Settings s;
  s.rays.width = s.rays.height = a.size;
  s.rays.step = a.step;
  s.threshold = uint8_t(a.threshold);
  s.landing_run = uint16_t(a.landing);
  s.lines = a.lines;
  s.threads = a.threads;
  s.sweep_steps = a.sweep;
  const Table1Result t = run_table1(img, weight_table().data(), source, s);
  std::string md = table1_markdown(t);
  if (a.clocked) md += clocked_markdown(img, t);
  std::fputs(md.c_str(), stdout);
  if (!a.prefix.empty()) {
    write_file_atomic(a.prefix + ".json", table1_json(t));
    write_file_atomic(a.prefix + ".md", md);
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
      sub.add_option("input", a->source, "NIfTI volume or synthetic:NAME[:N], preprocessed with the defaults")
          ->capture_default_str();
      sub.add_option("--rbc", a->rbc, "render this .rbc file instead of preprocessing INPUT");
      sub.add_option("-o,--output", a->prefix, "write PREFIX.json and PREFIX.md");
      sub.add_option("--size", a->size, "rays per image side")->capture_default_str();
      sub.add_option("--step", a->step, "raypoint distance in grid units")->capture_default_str();
      sub.add_option("--rmax", a->rmax, "largest skip radius when encoding INPUT")->capture_default_str();
      sub.add_option("--threshold", a->threshold, "surface threshold T")->capture_default_str();
      sub.add_option("--landing-run", a->landing, "landing run L")->capture_default_str();
      sub.add_option("--lines", a->lines, "cache lines")->capture_default_str();
      sub.add_option("--sweep", a->sweep, "views in the far-to-walk-through sweep")->capture_default_str();
      sub.add_option("--threads", a->threads, "worker threads (0 = all cores)")->capture_default_str();
      sub.add_flag("--clocked", a->clocked,
                   "also run the clocked HLS system (1 and 2 VUs) on both views, beside the transaction-level model");
      return [a] { return run_table1_cmd(*a); };
    }};

}  // namespace

}  // namespace rbcvr::cli
