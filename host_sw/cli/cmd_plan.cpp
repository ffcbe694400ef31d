// rbcvr plan SCENE --target-psnr X: the cheapest measured configuration
// (modeled frame time) meeting X on that scene, from `rbcvr sweep` results.
#include <cstdio>

#include "host_sw/cli/command.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/study/plan.hpp"

namespace rbcvr::cli {
namespace {

struct PlanArgs {
  std::string scene, results, mode, clip;
  double target = 38;
};

int run_plan(const PlanArgs& a) {
  const auto points = read_points(a.results);
  if (points.empty()) throw Error("plan: no sweep results in " + a.results);
  const Plan p = make_plan(points, a.scene, a.target, PlanFilter{a.mode, a.clip});
  std::fputs(describe_plan(p, a.scene, a.target).c_str(), stdout);
  return p.chosen ? 0 : 1;
}

const Registration reg(
    "plan", "The cheapest configuration (modeled frame time) that meets a PSNR target on a scene, from sweep results",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<PlanArgs>();
      sub.add_option("scene", a->scene, "scene name of the suite")->required();
      sub.add_option("--target-psnr", a->target, "golden-vs-ref PSNR to meet, dB")->capture_default_str();
      sub.add_option("--mode", a->mode, "surface | mip | translucent: only points of that scene class")
          ->check(CLI::IsMember({"surface", "mip", "translucent"}));
      sub.add_option("--clip", a->clip,
                     "on | off: only points whose rays were (not) clipped to the data's bounding box; default both")
          ->check(CLI::IsMember({"on", "off"}));
      sub.add_option("-i,--results", a->results, "JSON lines written by rbcvr sweep")->required();
      return [a] { return run_plan(*a); };
    });

}  // namespace
}  // namespace rbcvr::cli
