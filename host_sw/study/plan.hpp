// `rbcvr plan`: the least model a scene needs, read off the sweep's measured
// points: the configuration of least frame time whose golden-vs-ref PSNR
// meets the target, and why (what was faster but missed it). The frame time
// is the best one every point of the scene has: the co-simulated board's
// (sweep --rtl), else the board's clocked model's (--clocked), else the
// transaction-level model's, the paper's VU (docs/rtl.md measures how far
// each is from the board).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "host_sw/study/sweep.hpp"

namespace rbcvr {

enum class RankModel { kTransaction, kClocked, kRtl };
const char* rank_model_name(RankModel m);
// A point's frame time by that model (0 if the point lacks it).
double ranking_ns(const PointResult& r, RankModel m);

struct Plan {
  std::optional<PointResult> chosen;     // none when no point meets the target
  std::optional<PointResult> fastest;    // the fastest point of the scene, met or not
  std::optional<PointResult> best_psnr;  // the most accurate point of the scene
  size_t considered = 0, meeting = 0;    // points of the scene (and mode), and those meeting the target
  RankModel ranked_by = RankModel::kTransaction;
};

// Which points a plan may choose among besides the scene: `mode` (if not
// empty) the scene class; `clip` "on" / "off" only points with rays clipped to
// the data's bounding box or without, "" both (the cheaper wins).
struct PlanFilter {
  std::string mode, clip;
};

// Points of `scene` that pass `filter`, from `points`.
Plan make_plan(const std::vector<PointResult>& points, const std::string& scene, double target_psnr,
               const PlanFilter& filter = {});

// What was chosen and why, in a few lines for the terminal.
std::string describe_plan(const Plan& p, const std::string& scene, double target_psnr);

}  // namespace rbcvr
