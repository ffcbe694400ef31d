// rbcvr sweep: the speed-against-accuracy grid (docs/sweep.md) over the scene suite.
// Every axis flag takes a comma-separated list; the grid is their product.
// One JSON line a point is appended to -o; points already in the file are
// skipped, so an interrupted sweep resumes where it stopped. The library
// (host_sw/study/sweep.hpp) does the work; this file maps flags to it.
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "host_sw/cli/command.hpp"
#include "host_sw/cli/options.hpp"
#include "host_sw/study/sweep_ranks.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/scale/world.hpp"
#include "host_sw/study/sweep.hpp"

namespace rbcvr::cli {
namespace {

struct SweepArgs {
  std::string suite = "tests/data/suite/suite.json", scenes, out, images;
  std::map<std::string, std::string> axes;  // axis flag -> value text (sweep_axes())
  std::map<std::string, bool> switches;     // the axes that are flags without values
  int threads = 0;
  bool ref_offsets_4bit = false;
};

// The grid in a fixed order, every value checked before any work.
std::vector<SweepConfig> grid(const SweepArgs& a) {
  std::map<std::string, std::string> values = a.axes;
  for (const auto& [flag, on] : a.switches) values[flag] = on ? "1" : "0";
  if (a.ref_offsets_4bit) values["--offset-bits"] = "4";
  std::vector<SweepConfig> g = sweep_grid(values);
  for (const SweepConfig& c : g) check_models(c);
  return g;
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
    for (const auto& n : split_list(a.scenes)) scenes.push_back(find_scene(suite, n));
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
      // Every axis of the table (host_sw/study/sweep.hpp) is a flag of the same name.
      for (const SweepAxis& ax : sweep_axes()) {
        if (ax.kind == SweepAxis::kSwitch) {
          sub.add_flag(ax.flag, a->switches[ax.flag], ax.help);
          continue;
        }
        a->axes[ax.flag] = ax.default_value;
        sub.add_option(ax.flag + ax.aliases, a->axes[ax.flag], ax.help)->capture_default_str();
      }
      sub.add_flag("--ref-offsets-4bit", a->ref_offsets_4bit, "error budget: ref snaps offsets to the PROM's 4 bits "
                   "(= --offset-bits 4)");
      sub.add_option("--images", a->images, "also write each new point's golden and ref frames (PNG) into this directory");
      add_threads(sub, a->threads);
      return [a] { return run_sweep(*a); };
    });

}  // namespace
}  // namespace rbcvr::cli
