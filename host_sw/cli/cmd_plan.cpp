// rbcvr plan SCENE --target-psnr X: the cheapest configuration (hardware, then
// frame time; --minimise time the other way round) that meets X on a scene.
// It searches by running the points it needs through the sweep engine
// (host_sw/study/plan.hpp), reusing the points it has; with -i alone it
// chooses among the points a sweep measured. Exit 2 when nothing meets X.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "host_sw/cli/command.hpp"
#include "host_sw/cli/options.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/preprocess/scene_source.hpp"
#include "host_sw/preprocess/synthetic.hpp"
#include "host_sw/study/plan.hpp"

namespace rbcvr::cli {
namespace {

struct PlanArgs {
  std::string scene, results, mode, clip, suite = "tests/data/suite/suite.json", view = "far";
  std::string eye, target_at, up, fov;  // a source's camera: the view's with these replaced
  std::string budget = "board", allow, points = "plan_points.jsonl", out, minimise = "clbs";
  double target = 38, target_ms = 0, target_fps = 0;
  int size = 128, threads = 0;
  bool study = false, search = false, clocked = false, rtl = false;
};

std::set<std::string> parse_allow(const std::string& text) {
  std::set<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const auto& names = picture_axes();
    if (std::find(names.begin(), names.end(), item) == names.end())
      throw Error("--allow " + item + ": not a picture axis (size, smooth, ambient, threshold, ramp)");
    out.insert(item);
  }
  return out;
}

// SCENE is a scene of the suite, or any source render takes from which the
// float reference can be made (a NIfTI volume or synthetic:NAME[:N]), seen
// from a named view.
SceneSpec resolve_scene(const PlanArgs& a, bool& in_suite) {
  in_suite = false;
  if (std::filesystem::exists(a.suite)) {
    for (const SceneSpec& s : load_suite(a.suite))
      if (s.name == a.scene) {
        if (!a.eye.empty() || !a.target_at.empty() || !a.up.empty() || !a.fov.empty())
          throw Error("plan: --eye, --target, --up and --fov place a source's camera; " + a.scene +
                      " is a scene of " + a.suite + " with its own view");
        in_suite = true;
        return s;
      }
  }
  if (is_rbc_path(a.scene))
    throw Error("plan: " + a.scene + " is an .rbc; the plan measures against the float reference, which needs the "
                "uncompressed scene (give the NIfTI volume or synthetic:NAME)");
  if (!is_synthetic_source(a.scene) && !std::filesystem::exists(a.scene))
    throw Error("plan: " + a.scene + " is neither a scene of " + a.suite + " nor a file or synthetic:NAME");
  SceneSpec s;
  s.source = a.scene;
  s.view = a.view;
  s.mode = s.cls = a.mode.empty() ? "surface" : a.mode;
  for (const auto& [what, v] : {std::pair<const char*, const std::string&>{"eye", a.eye}, {"target", a.target_at},
                                 {"up", a.up}, {"fov", a.fov}})
    if (!v.empty()) s.camera += (s.camera.empty() ? "" : ";") + std::string(what) + "=" + v;
  s.name = a.scene + "@" + a.view + (s.camera.empty() ? "" : "[" + s.camera + "]") +
           (s.mode == "surface" ? "" : "/" + s.mode);
  suite_camera(s.view, 8, 8, 8);  // a bad view fails before any work
  return s;
}

int run_plan(const PlanArgs& a) {
  if (a.target_ms > 0 && a.target_fps > 0) throw Error("plan: --target-ms and --target-fps name the same limit; give one");
  PlanFilter f;
  f.mode = a.mode;
  f.clip = a.clip;
  f.study = a.study;
  f.allow = parse_allow(a.allow);
  f.size = a.size;
  f.max_ns = a.target_ms > 0 ? a.target_ms * 1e6 : a.target_fps > 0 ? 1e9 / a.target_fps : 0;
  f.minimise = a.minimise == "time" ? Objective::kTime : Objective::kClbs;
  // "board": the committed baseline, from the repository root as the suite's default path is.
  if (a.budget == "board" && !std::filesystem::exists("docs/area_baseline.json"))
    throw Error("plan: --budget board reads docs/area_baseline.json from the repository root; run there or give "
                "--budget FILE (the area flow's JSON)");
  f.area = read_area(a.budget == "board" ? "docs/area_baseline.json" : a.budget);

  std::vector<PointResult> known;
  if (!a.results.empty()) {
    known = read_points(a.results);
    if (known.empty() && !a.search) throw Error("plan: no sweep results in " + a.results);
  }
  if (!a.results.empty() && !a.search) {
    // The points a sweep measured, nothing run.
    const Plan p = make_plan(known, a.scene, a.target, f);
    std::fputs(describe_plan(p, a.scene, a.target).c_str(), stdout);
    if (p.chosen) {
      const Reproduction rep = reproduce_commands(p.chosen->point, p.ranked_by);
      std::printf("  encode:    %s\n  render:    %s\n", rep.encode.c_str(), rep.render.c_str());
    }
    if (!a.out.empty()) {
      SearchResult measured;
      measured.plan = p;
      measured.reused = p.considered;
      write_file_atomic(a.out, plan_json(measured, a.scene));
    }
    return p.chosen ? 0 : 2;
  }

  bool in_suite = false;
  const SceneSpec spec = resolve_scene(a, in_suite);
  if (a.points != a.results)
    for (PointResult& r : read_points(a.points)) known.push_back(std::move(r));
  std::ofstream points(a.points, std::ios::app);
  if (!points) throw Error("plan: cannot write " + a.points);
  SearchOptions o;
  o.filter = f;
  o.target_psnr = a.target;
  o.clocked = a.clocked;
  o.rtl = a.rtl;
  o.suite_path = in_suite ? a.suite : "";  // a source's points have no sweep command
  o.known = std::move(known);
  o.threads = a.threads;
  o.on_new_point = [&points](const PointResult& r) {
    points << point_json(r) << '\n';
    points.flush();  // a killed plan keeps every point it ran: the next one resumes
  };
  o.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  PreparedScene prepared(spec, a.threads);
  BackendOptions bo;
  bo.threads = a.threads;
  auto backend = make_backend("golden", bo);
  const SearchResult s = search_plan(prepared, o, *backend);
  std::fputs(describe_plan(s.plan, spec.name, a.target).c_str(), stdout);
  std::printf("search: %zu points run, %zu reused, of a full grid of %zu over %zu axes; points in %s\n", s.ran,
              s.reused, s.full_grid, s.axes.size(), a.points.c_str());
  if (s.plan.chosen) {
    const Reproduction rep = reproduce_commands(s.plan.chosen->point, s.plan.ranked_by);
    std::printf("  encode:    %s\n  render:    %s\n", rep.encode.c_str(), rep.render.c_str());
  }
  if (!a.out.empty()) write_file_atomic(a.out, plan_json(s, spec.name));
  return s.plan.chosen ? 0 : 2;
}

const Registration reg(
    "plan",
    "The cheapest configuration (CLBs, then frame time) that meets a PSNR target on a scene: searched through the "
    "sweep engine, or chosen among sweep results (-i)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<PlanArgs>();
      sub.add_option("scene", a->scene,
                     "scene of the suite, or a source render takes (NIfTI path, synthetic:NAME[:N]) seen from --view")
          ->required();
      sub.add_option("--target-psnr", a->target, "golden-vs-ref PSNR to meet, dB")->capture_default_str();
      sub.add_option("--target-ms", a->target_ms, "frame time to meet, ms (the best model the points have)");
      sub.add_option("--target-fps", a->target_fps, "frame rate to meet, frames/s");
      sub.add_option("--budget", a->budget,
                     "area figures: 'board' (docs/area_baseline.json) or the area flow's JSON (rbcvr area)")
          ->capture_default_str();
      sub.add_option("--minimise", a->minimise, "clbs (least CLBs, then time) or time (least time, then CLBs)")
          ->check(CLI::IsMember({"clbs", "time"}))
          ->capture_default_str();
      sub.add_flag("--study", a->study, "study-only variants (PROM precision models) may be chosen, labelled so");
      sub.add_option("--allow", a->allow,
                     "picture axes that may change, comma-separated: size, smooth, ambient, threshold, ramp");
      sub.add_option("--mode", a->mode, "surface | mip | translucent: only points of that scene class (a source is rendered in it; default surface)")
          ->check(CLI::IsMember({"surface", "mip", "translucent"}));
      sub.add_option("--clip", a->clip,
                     "on | off: only points whose rays were (not) clipped to the data's bounding box; default both")
          ->check(CLI::IsMember({"on", "off"}));
      sub.add_option("-i,--results", a->results,
                     "JSON lines written by rbcvr sweep: alone, choose among them; with --search, reuse them");
      sub.add_flag("--search", a->search, "search even with -i (the default without it)");
      sub.add_option("--points", a->points, "JSON lines file the search reads and appends its points to (resumable)")
          ->capture_default_str();
      sub.add_option("-o,--output", a->out, "write the plan as JSON (chosen, nearest, front, commands)");
      sub.add_option("--suite", a->suite, "scene suite JSON")->capture_default_str();
      sub.add_option("--view", a->view, "named view for a source: far, magnified, walk, grazing, side, corner, ...")
          ->capture_default_str();
      sub.add_option("--eye", a->eye, "a source's eye position X,Y,Z in voxel coordinates (replaces the view's)");
      sub.add_option("--target", a->target_at, "a source's point looked at, X,Y,Z");
      sub.add_option("--up", a->up, "a source's up direction X,Y,Z");
      sub.add_option("--fov", a->fov, "a source's vertical field of view in degrees");
      sub.add_option("--size", a->size, "rays per side of the picture asked for")
          ->check(CLI::Range(8, 1024))
          ->capture_default_str();
      sub.add_flag("--clocked", a->clocked, "time every point by the clocked system model too (the board's cache only)");
      sub.add_flag("--rtl", a->rtl, "time every point on the co-simulated board too (slow; the board's cache only)");
      add_threads(sub, a->threads);
      return [a] { return run_plan(*a); };
    });

}  // namespace
}  // namespace rbcvr::cli
