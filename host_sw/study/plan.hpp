// `rbcvr plan`: the least hardware and time a scene needs for an accuracy
// target. A point's cost is its hardware (hardware.hpp: CLBs and pins per
// device, PROM and SRAM bits, VUs) and its frame time by the best model every
// compared point has: the co-simulated board's (sweep --rtl), else the
// board's clocked model's (--clocked), else the transaction-level model's,
// the paper's VU (docs/rtl.md measures how far each is from the board).
//
// Only what the card runs is chosen: study-only variants (PROM precision
// models, reference variants) need `study`, and points with another picture
// (rays a side, smoothing, ambient, threshold, opacity ramp) need the axis in
// `allow`; each such change is printed. make_plan() chooses among measured
// points; search_plan() runs the points it needs through the sweep engine.
#pragma once
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "host_sw/study/hardware.hpp"
#include "host_sw/study/sweep.hpp"

namespace rbcvr {

enum class RankModel { kTransaction, kClocked, kRtl };
const char* rank_model_name(RankModel m);
// A point's frame time by that model (0 if the point lacks it).
double ranking_ns(const PointResult& r, RankModel m);

enum class Objective { kClbs, kTime };  // least CLBs then time, or least time then CLBs

// Which points a plan may choose among and what it asks of them.
struct PlanFilter {
  std::string mode, clip;          // scene class (empty: any); "on" / "off" clipped rays only ("" both)
  bool study = false;              // study-only variants may be chosen (then labelled "study-only")
  std::set<std::string> allow;     // picture axes that may change: size, smooth, ambient, threshold, ramp
  int size = 128;                  // rays a side of the picture asked for (another needs allow "size")
  double max_ns = 0;               // frame time limit (0 = none)
  Objective minimise = Objective::kClbs;
  std::map<std::string, DeviceArea> area;  // empty: hardware not costed (CLBs 0, every point fits)
};

// The axes that change the picture, by the name --allow takes.
const std::vector<std::string>& picture_axes();
// Study-only: a point the card does not run as measured (ref made to share a
// quantisation, a PROM precision modelled on the ref side).
bool is_study_only(const SweepConfig& c);
// The picture changes of `c` against the default picture at `size` rays,
// each "NAME VALUE (default D)", in picture_axes() order.
std::vector<std::string> picture_changes(const SweepConfig& c, int size);

// One point as the plan weighs it.
struct Candidate {
  PointResult point;
  Hardware hw;
  double ns = 0;
  bool meets = false;  // PSNR, time and the devices' capacity
  std::string miss;    // why not, when it does not
};

struct Plan {
  std::optional<Candidate> chosen;     // none when no point meets the target
  std::optional<Candidate> nearest;    // no point meets it: the one that misses it least
  std::optional<PointResult> fastest;  // the fastest point of the scene, met or not
  std::optional<PointResult> best_psnr;  // the most accurate point of the scene
  size_t considered = 0, meeting = 0;  // points of the scene that may be chosen, and those meeting the target
  size_t excluded_study = 0, excluded_picture = 0;  // left out for want of --study / --allow
  RankModel ranked_by = RankModel::kTransaction;
  Objective minimise = Objective::kClbs;
  double target_psnr = 0, max_ns = 0;
  int size = 128;                      // rays a side asked for
  std::vector<Candidate> front;        // Pareto front of PSNR, time and CLBs over the points considered
  std::vector<std::string> causes;     // what it measured of why the target is missed
};

// Points of `scene` that pass `filter`, from `points`.
Plan make_plan(const std::vector<PointResult>& points, const std::string& scene, double target_psnr,
               const PlanFilter& filter = {});

// What was chosen and why, in a few lines for the terminal.
std::string describe_plan(const Plan& p, const std::string& scene, double target_psnr);

// The encode and render commands that reproduce a point outside the sweep
// (render --compare-ref prints its PSNR); `source` as the scene names it.
struct Reproduction {
  std::string encode, render;
};
// With a clocked model, render runs on it too (--backend hls-system / rtl
// --vus N) and prints that model's frame time.
Reproduction reproduce_commands(const PointResult& r, RankModel model = RankModel::kTransaction);

// Whether the surface threshold sits on the shading's ambient floor: a
// surface lit by the ambient term only is shaded about ambient x 255, and
// within a few levels of T the compressed levels move such surfaces across T
// (docs/sweep.md, the walk-through). Returns the warning, "" when clear.
std::string ambient_floor_warning(double ambient, int threshold);
inline constexpr int kAmbientFloorMargin = 4;  // grey levels

// The search: coarse to fine over the axes that matter, from the default
// configuration, moving to the best neighbour until every neighbour on every
// axis is measured and worse or misses the target.
struct SearchAxis {
  std::string flag;                 // a sweep axis (sweep_axes())
  std::vector<std::string> values;  // value texts in order
  bool ordered = true;              // neighbours are the values beside; else every other value
};
struct SearchOptions {
  PlanFilter filter;
  double target_psnr = 38;
  bool clocked = false, rtl = false;  // run the clocked system model / the co-simulated board too
  std::string suite_path;             // for the points' sweep commands ("": the scene is not a suite's)
  std::vector<SearchAxis> axes;       // the axes to search (empty: search_axes())
  std::vector<PointResult> known;     // points already measured (reused by key)
  std::function<void(const PointResult&)> on_new_point;  // append it to the points file
  std::function<void(const std::string&)> progress;      // a line for stderr
  int threads = 0;
};
// The axes searched for these options: the card's axes, the picture axes the
// filter allows, the study-only ones with `study`; clocked and rtl models
// run only the board's cache (Manhattan, kCacheLines lines).
std::vector<SearchAxis> search_axes(const SearchOptions& o, const SceneSpec& scene);

struct SearchResult {
  Plan plan;
  size_t ran = 0, reused = 0;  // points run by the search, and found among the known ones
  size_t full_grid = 0;        // points of the full grid over the same axes
  std::vector<SearchAxis> axes;
};
SearchResult search_plan(PreparedScene& scene, const SearchOptions& o, VuBackend& backend);

// The plan as JSON (plan -o).
std::string plan_json(const SearchResult& s, const std::string& scene);

}  // namespace rbcvr
