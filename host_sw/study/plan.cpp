#include "host_sw/study/plan.hpp"

#include <cstdio>

namespace rbcvr {

const char* rank_model_name(RankModel m) {
  switch (m) {
    case RankModel::kRtl: return "the co-simulated board (sweep --rtl)";
    case RankModel::kClocked: return "the board's clocked system model (sweep --clocked)";
    case RankModel::kTransaction: break;
  }
  return "the transaction-level model (the paper's VU)";
}

double ranking_ns(const PointResult& r, RankModel m) {
  switch (m) {
    case RankModel::kRtl: return r.rtl.ns;
    case RankModel::kClocked: return r.clocked.ns;
    case RankModel::kTransaction: break;
  }
  return r.modeled_ns;
}

Plan make_plan(const std::vector<PointResult>& points, const std::string& scene, double target_psnr,
               const PlanFilter& filter) {
  Plan p;
  std::vector<const PointResult*> scene_points;
  for (const PointResult& r : points) {
    if (r.scene.name != scene || (!filter.mode.empty() && r.scene.cls != filter.mode)) continue;
    if (!filter.clip.empty() && r.config.clip != (filter.clip == "on")) continue;
    scene_points.push_back(&r);
  }
  // The best model every point has: times of two models are never compared.
  bool all_rtl = !scene_points.empty(), all_clocked = !scene_points.empty();
  for (const PointResult* r : scene_points) {
    all_rtl = all_rtl && r->rtl.ns > 0;
    all_clocked = all_clocked && r->clocked.ns > 0;
  }
  p.ranked_by = all_rtl ? RankModel::kRtl : all_clocked ? RankModel::kClocked : RankModel::kTransaction;
  const auto ns = [&](const PointResult& r) { return ranking_ns(r, p.ranked_by); };
  for (const PointResult* rp : scene_points) {
    const PointResult& r = *rp;
    ++p.considered;
    if (!p.fastest || ns(r) < ns(*p.fastest)) p.fastest = r;
    if (!p.best_psnr || r.psnr > p.best_psnr->psnr) p.best_psnr = r;
    if (r.psnr < target_psnr) continue;
    ++p.meeting;
    // Ties in time go to the more accurate point.
    if (!p.chosen || ns(r) < ns(*p.chosen) || (ns(r) == ns(*p.chosen) && r.psnr > p.chosen->psnr)) p.chosen = r;
  }
  return p;
}

namespace {
std::string line(const char* what, const PointResult& r, RankModel m) {
  const double ns = ranking_ns(r, m);
  char b[512];
  std::snprintf(b, sizeof b,
                "%s: encoder %s, rmax %d, step %g, cue %s, cache %s/%d, %s, %d VU%s%s -> %.2f dB, "
                "%.1f frames/s modeled (%.2f ms), hit ratio %.1f%%, %llu raypoints\n",
                what, r.config.encoder.c_str(), r.config.rmax, r.config.step, r.config.cue ? "on" : "off",
                r.config.cache.c_str(), r.config.lines,
                r.config.order == "blocks" ? ("block " + std::to_string(r.config.block)).c_str() : "hilbert order",
                r.config.vus, r.config.vus > 1 ? "s" : "",
                r.config.clip ? ", rays clipped to the data" : "", r.psnr, ns > 0 ? 1e9 / ns : 0.0, ns * 1e-6,
                100 * r.hit_ratio, static_cast<unsigned long long>(r.raypoints));
  return b;
}

// What clipping the rays to the data's bounding box did for the chosen point.
std::string clip_line(const PointResult& r) {
  if (!r.config.clip || r.raypoints_unclipped == 0) return "";
  char b[256];
  const double saved = 1.0 - double(r.raypoints) / double(r.raypoints_unclipped);
  std::snprintf(b, sizeof b,
                "  clipping the rays to the bounding box of the non-empty data: %llu of %llu raypoints (%.1f%% saved), "
                "the same frame\n",
                static_cast<unsigned long long>(r.raypoints), static_cast<unsigned long long>(r.raypoints_unclipped),
                100 * saved);
  return b;
}
}  // namespace

std::string describe_plan(const Plan& p, const std::string& scene, double target_psnr) {
  char head[256];
  std::snprintf(head, sizeof head, "plan for %s at PSNR >= %.2f dB: %zu measured points, %zu meet the target\n",
                scene.c_str(), target_psnr, p.considered, p.meeting);
  std::string s = head;
  if (p.considered == 0) return s + "no points: run `rbcvr sweep --scenes " + scene + " ...` first\n";
  s += std::string("frame times by ") + rank_model_name(p.ranked_by) + "\n";
  if (p.chosen) {
    s += line("chosen", *p.chosen, p.ranked_by);
    s += clip_line(*p.chosen);
    s += "  reproduce: " + p.chosen->command + "\n";
    if (p.fastest && p.fastest->key != p.chosen->key)
      s += line("  faster but too inaccurate", *p.fastest, p.ranked_by);
    else
      s += "  it is also the fastest point measured: the target costs nothing\n";
  } else {
    s += "no measured configuration meets the target\n";
    if (p.best_psnr) s += line("  most accurate", *p.best_psnr, p.ranked_by);
  }
  return s;
}

}  // namespace rbcvr
