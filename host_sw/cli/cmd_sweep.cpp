// rbcvr sweep: the speed-against-accuracy grid (docs/sweep.md) over the scene suite.
// Every axis flag takes a comma-separated list; the grid is their product.
// One JSON line a point is appended to -o; points already in the file are
// skipped, so an interrupted sweep resumes where it stopped. The library
// (host_sw/study/sweep.hpp) does the work; this file maps flags to it.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "host_sw/cli/command.hpp"
#include "host_sw/cli/options.hpp"
#include "host_sw/cli/sweep_ranks.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "host_sw/scale/world.hpp"
#include "host_sw/study/sweep.hpp"

namespace rbcvr::cli {
namespace {

struct SweepArgs {
  std::string suite = "tests/data/suite/suite.json", scenes, out, images;
  std::string encoder = "btc", rmax = "3", step = "0.95", cue = "on", cache = "manhattan", lines = "384",
              block = "8", order = "blocks", vus = "1";
  std::string offset_bits = "0", weight_bits = "0", ramp = "scene", smooth = "0", ambient = "default", clip = "off";
  std::string landing = "mode", threshold = "mode";
  int size = 128, threads = 0;
  bool ref_offsets_4bit = false, ref_cue_8bit = false, clocked = false, rtl = false, truth = false;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int to_int(const std::string& flag, const std::string& v) {
  size_t used = 0;
  int x = 0;
  try { x = std::stoi(v, &used); } catch (const std::exception&) { used = 0; }
  if (used != v.size() || v.empty()) throw Error(flag + " '" + v + "' is not an integer");
  return x;
}

double to_double(const std::string& flag, const std::string& v) {
  size_t used = 0;
  double x = 0;
  try { x = std::stod(v, &used); } catch (const std::exception&) { used = 0; }
  if (used != v.size() || v.empty()) throw Error(flag + " '" + v + "' is not a number");
  return x;
}

int in_range(const std::string& flag, const std::string& v, int lo, int hi) {
  const int x = to_int(flag, v);
  if (x < lo || x > hi) throw Error(flag + " " + v + " out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  return x;
}

// --ambient is the shading's ambient term as encode and render take it (0..1);
// a point keeps it in whole percent (its key and the preprocessing variant).
int ambient_percent(const std::string& v) {
  const double x = to_double("--ambient", v);
  const long pct = std::lround(x * 100);
  if (!(x >= 0 && x <= 1)) throw Error("--ambient " + v + " out of range 0..1");
  if (std::fabs(x * 100 - double(pct)) > 1e-6) throw Error("--ambient " + v + " is not a whole percent (0.01 steps)");
  return int(pct);
}

// The study-only axes (PROM precision, preprocessing, clipping), each value checked.
struct ExtraAxis {
  int offset_bits, weight_bits, ramp, smooth, ambient;
  bool clip;
  int landing, threshold;
};
std::vector<ExtraAxis> extra_axes(const SweepArgs& a) {
  std::vector<ExtraAxis> out;
  const std::string offsets = a.ref_offsets_4bit ? "4" : a.offset_bits;
  for (const auto& ob : split(offsets))
    for (const auto& wb : split(a.weight_bits))
      for (const auto& ra : split(a.ramp))
        for (const auto& sm : split(a.smooth))
         for (const auto& ka : split(a.ambient))
          for (const auto& cl : split(a.clip))
            for (const auto& la : split(a.landing))
              for (const auto& th : split(a.threshold)) {
            ExtraAxis e{};
            e.offset_bits = in_range("--offset-bits", ob, 0, 8);
            e.weight_bits = in_range("--weight-bits", wb, 0, 16);
            e.ramp = ra == "scene" ? -1 : in_range("--ramp", ra, 0, 255);
            e.smooth = in_range("--smooth", sm, 0, 14);
            if (e.smooth != 0 && (e.smooth < 2 || e.smooth % 2))
              throw Error("--smooth " + sm + " is not 0 (the default) or even in 2..14");
            if (cl != "on" && cl != "off") throw Error("--clip '" + cl + "' is not on or off");
            e.clip = cl == "on";
            e.ambient = ka == "default" ? -1 : ambient_percent(ka);
            e.landing = la == "mode" ? -1 : la == "scaled" ? kLandingScaled : in_range("--landing-run", la, 0, 4095);
            e.threshold = th == "mode" ? -1 : in_range("--threshold", th, 0, 255);
            out.push_back(e);
          }
  return out;
}

// The grid in a fixed order, every value checked before any work.
std::vector<SweepConfig> grid(const SweepArgs& a) {
  std::vector<SweepConfig> out;
  const std::vector<ExtraAxis> extras = extra_axes(a);
  for (const auto& enc : split(a.encoder)) {
    parse_encoder(enc);
    for (const auto& r : split(a.rmax))
      for (const auto& st : split(a.step))
        for (const auto& cu : split(a.cue))
          for (const auto& ca : split(a.cache))
            for (const auto& li : split(a.lines))
              for (const auto& bl : split(a.block))
               for (const auto& ord : split(a.order))
                for (const auto& vu : split(a.vus))
                  for (const ExtraAxis& e : extras) {
                  SweepConfig c;
                  c.encoder = enc;
                  c.rmax = to_int("--rmax", r);
                  if (c.rmax < 0 || c.rmax > kMaxRmax) throw Error("--rmax " + r + " out of range 0..7");
                  c.step = to_double("--step", st);
                  if (cu != "on" && cu != "off") throw Error("--cue '" + cu + "' is not on or off");
                  c.cue = cu == "on";
                  parse_cache_kind(ca);
                  c.cache = ca;
                  c.lines = to_int("--lines", li);
                  c.block = to_int("--block", bl);
                  parse_ray_order(ord);
                  c.order = ord;
                  c.vus = to_int("--vus", vu);
                  c.size = a.size;
                  c.landing = e.landing;
                  c.threshold = e.threshold;
                  c.ref_cue_8bit = a.ref_cue_8bit;
                  c.offset_bits = e.offset_bits;
                  c.weight_bits = e.weight_bits;
                  c.ramp = e.ramp;
                  c.smooth = e.smooth;
                  c.ambient = e.ambient;
                  c.clip = e.clip;
                  c.clocked = a.clocked;
                  c.rtl = a.rtl;
                  c.truth = a.truth;
                  out.push_back(c);
                }
  }
  return out;
}

void progress(size_t done, size_t total, const std::string& what) {
  constexpr int kWidth = 30;
  const int filled = total ? int(kWidth * done / total) : kWidth;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu %-40.40s", std::string(size_t(filled), '#').c_str(),
               std::string(size_t(kWidth - filled), '.').c_str(), done, total, what.c_str());
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

// DIR/<point key>.golden.png and .ref.png: a point's frames, to look at.
void write_point_images(const std::string& dir, const PointResult& r) {
  std::string name;
  for (char ch : r.key) name += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' ? ch : '_';
  write_png(dir + "/" + name + ".golden.png", r.golden_image);
  write_png(dir + "/" + name + ".ref.png", r.ref_image);
}

int run_sweep(const SweepArgs& a) {
  const std::vector<SceneSpec> suite = load_suite(a.suite);
  std::vector<SceneSpec> scenes;
  if (a.scenes.empty()) scenes = suite;
  else
    for (const auto& n : split(a.scenes)) scenes.push_back(find_scene(suite, n));
  const std::vector<SweepConfig> configs = grid(a);
  std::set<std::string> done;
  for (const PointResult& p : read_points(a.out)) done.insert(p.key);
  // Under mpirun: the same points over the ranks, the same file (docs/scale.md).
  if (scale::size() > 1)
    return sweep_over_ranks(a.suite, a.out, scenes, configs, done, a.threads, [&a](const PointResult& r) {
      if (!a.images.empty()) write_point_images(a.images, r);  // on the rank that ran the point
    });
  std::ofstream out(a.out, std::ios::app);
  if (!out) throw Error("cannot write " + a.out);
  BackendOptions bo;
  bo.threads = a.threads;
  auto backend = make_backend("golden", bo);
  const size_t total = scenes.size() * configs.size();
  size_t n = 0, skipped = 0;
  for (const SceneSpec& s : scenes) {
    std::unique_ptr<PreparedScene> prepared;  // preprocessed only if a point of it is still to do
    for (const SweepConfig& c : configs) {
      if (done.count(point_key(s, c))) {
        ++skipped;
        progress(++n, total, s.name + " (done)");
        continue;
      }
      if (!prepared) prepared = std::make_unique<PreparedScene>(s, a.threads);
      PointResult r = run_point(*prepared, c, *backend, a.threads);
      r.command = point_command(a.suite, s, c);
      if (!a.images.empty()) write_point_images(a.images, r);
      out << point_json(r) << '\n';
      out.flush();  // a killed sweep keeps every finished point
      progress(++n, total, s.name);
    }
  }
  std::printf("sweep: %zu points, %zu already in %s, %zu new\n", total, skipped, a.out.c_str(), total - skipped);
  return 0;
}

const Registration reg(
    "sweep", "Speed against accuracy over the scene suite: golden vs ref PSNR/SSIM and modeled time per point (JSON lines)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<SweepArgs>();
      sub.add_option("--suite", a->suite, "scene suite JSON")->capture_default_str();
      sub.add_option("--scenes", a->scenes, "comma-separated scene names (default: every scene of the suite)");
      sub.add_option("-o,--output", a->out, "JSON-lines results file (appended; points already there are skipped)")
          ->required();
      add_encoder(sub, a->encoder);
      sub.add_option("--rmax", a->rmax, "skip radii 0..7, comma-separated")->capture_default_str();
      sub.add_option("--step", a->step, "ray steps, comma-separated")->capture_default_str();
      sub.add_option("--cue", a->cue, "depth cueing: on, off, or on,off")->capture_default_str();
      sub.add_option("--cache", a->cache, "cache organisations: none, manhattan, address, lru, hash (direct mapped by XOR-folded block coordinates)")->capture_default_str();
      sub.add_option("--lines", a->lines, "cache lines, comma-separated")->capture_default_str();
      sub.add_option("--block", a->block, "screen block edges, comma-separated")->capture_default_str();
      sub.add_option("--order", a->order, "ray issue orders: blocks (square screen blocks), hilbert, comma-separated")
          ->capture_default_str();
      sub.add_option("--vus", a->vus, "Visualization Units: 1, 2 or 1,2")->capture_default_str();
      sub.add_option("--size", a->size, "rays per side")->check(CLI::Range(8, 1024))->capture_default_str();
      sub.add_option("--landing-run,--landing", a->landing,
                     "landing runs L: 'mode' (its default), 0..4095, or 'scaled' (L = round(3.8 / step): the "
                     "paper's 4 raypoints at step 0.95 kept as a depth), comma-separated")
          ->capture_default_str();
      sub.add_option("--threshold", a->threshold, "thresholds T: 'mode' (its default) or 0..255, comma-separated")
          ->capture_default_str();
      sub.add_flag("--ref-offsets-4bit", a->ref_offsets_4bit, "error budget: ref snaps offsets to the PROM's 4 bits "
                   "(= --offset-bits 4)");
      sub.add_option("--offset-bits", a->offset_bits,
                     "study-only PROM model: ref snaps offsets to b bits (0 = exact; golden stays 4), e.g. 3,4,5")
          ->capture_default_str();
      sub.add_option("--weight-bits", a->weight_bits,
                     "study-only PROM model: ref rounds compound weights to w bits (0 = exact; golden stays 8)")
          ->capture_default_str();
      sub.add_option("--ramp", a->ramp, "opacity ramp width of every material, or 'scene' (its spec)")
          ->capture_default_str();
      sub.add_option("--smooth", a->smooth, "binomial smoothing order before the gradient (0 = default 6; even 2..14)")
          ->capture_default_str();
      sub.add_option("--ambient", a->ambient, "ambient terms of the shading, 0..1 as encode and render take them (e.g. 0.2), or 'default' (0.15)")
          ->capture_default_str();
      sub.add_option("--clip", a->clip, "rays clipped to the bounding box of non-empty data: on, off, or off,on")
          ->capture_default_str();
      sub.add_flag("--clocked", a->clocked, "also run the clocked system model (hls-system) for a second modeled time");
      sub.add_flag("--rtl", a->rtl,
                   "also run the Verilog card on its simulated PCI bus (rtl, 450 ns fills, rays and results on the "
                   "bus) for a third modeled time");
      sub.add_flag("--truth", a->truth, "also measure golden and ref against the scene's analytic truth");
      sub.add_flag("--ref-cue-8bit", a->ref_cue_8bit, "error budget: ref quantises the depth cue as golden does");
      sub.add_option("--images", a->images, "also write each new point's golden and ref frames (PNG) into this directory");
      add_threads(sub, a->threads);
      return [a] { return run_sweep(*a); };
    });

}  // namespace
}  // namespace rbcvr::cli
