// rbcvr view: writes the self-contained web page of docs/view.md over renders,
// a sweep, a co-simulation's timeline, the area and a walk-through. The page
// itself is web/; host_sw/view gathers, checks and writes the data.
#include <cstdio>
#include <filesystem>

#include "host_sw/cli/command.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/view/view_page.hpp"

namespace rbcvr::cli {
namespace {

struct ViewArgs {
  std::vector<std::string> inputs;
  std::string out_dir, results, plan, timeline, area, walk, volume, web;
  double target_psnr = 38;
  bool no_area = false;
};

int run_view(const ViewArgs& a) {
  ViewSpec s;
  std::vector<std::string> inputs{a.results, a.timeline, a.area, a.volume};
  for (const std::string& in : a.inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(in, ec)) {
      for (ViewRun& r : runs_in_dir(in)) s.runs.push_back(std::move(r));
    } else {
      s.runs.push_back(run_from_png(in));
    }
  }
  for (const ViewRun& r : s.runs)
    for (const std::string* p : {&r.png, &r.ref_png, &r.diff_png, &r.stats, &r.frames}) inputs.push_back(*p);
  OutputTransaction outputs(inputs);
  s.results = a.results;
  s.plan_scene = a.plan;
  s.target_psnr = a.target_psnr;
  s.timeline = a.timeline;
  s.area = a.no_area ? "" : (a.area.empty() ? default_area_file() : a.area);
  s.walk = a.walk;
  s.volume = a.volume;
  s.web_dir = find_web_dir(a.web, "");
  const ViewSummary v = write_view(s, a.out_dir);
  outputs.commit();
  std::printf("view: %zu runs, %zu sweep points%s, %s, %zu devices, %zu walk-through frames%s -> %s/index.html\n",
              v.runs, v.points, v.plan_key.empty() ? "" : (" (plan: " + v.plan_key + ")").c_str(),
              v.timeline ? "a timeline" : "no timeline", v.devices, v.walk_frames, v.volume ? ", a volume" : "",
              a.out_dir.c_str());
  return 0;
}

const Registration reg(
    "view", "Write a self-contained web page over renders, a sweep, a timeline, the area and a walk-through",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<ViewArgs>();
      sub.add_option("inputs", a->inputs,
                     "RUN (the PNG a render wrote with -o; NAME.ref.png, NAME.diff.png, NAME.json and NAME.frames "
                     "beside it are picked up) or DIR (every such run in it)");
      sub.add_option("-o,--output", a->out_dir, "directory of the page (index.html)")->required();
      sub.add_option("-i,--results", a->results, "JSON lines written by rbcvr sweep: the chart of the points");
      sub.add_option("--plan", a->plan, "scene of the suite: mark rbcvr plan's choice for it on the chart");
      sub.add_option("--target-psnr", a->target_psnr, "golden-vs-ref PSNR the plan must meet, dB")
          ->capture_default_str();
      sub.add_option("--timeline", a->timeline, "bus and VU timeline written by rbcvr cosim --timeline");
      sub.add_option("--area", a->area, "area JSON (default docs/area_baseline.json; or rbcvr area's PREFIX.json)");
      sub.add_flag("--no-area", a->no_area, "leave the area section out");
      sub.add_option("--walk", a->walk, "directory of frame_0000.png ... (render --orbit) played in the page");
      sub.add_option("--volume", a->volume, "a NIfTI volume (.nii, .nii.gz) shown in 3D with NiiVue beside the frames");
      sub.add_option("--web", a->web,
                     "the page's sources with node_modules (default: $RBCVR_WEB_DIR, PREFIX/share/rbcvr/web, "
                     "the source tree's web/)");
      return [a] { return run_view(*a); };
    });

}  // namespace
}  // namespace rbcvr::cli
