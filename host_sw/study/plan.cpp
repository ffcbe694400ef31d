#include "host_sw/study/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <nlohmann/json.hpp>

#include "host_sw/common/error.hpp"
#include "host_sw/preprocess/material_spec.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/preprocess/synthetic.hpp"
#include "host_sw/render/render.hpp"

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

const std::vector<std::string>& picture_axes() {
  static const std::vector<std::string> a = {"size", "smooth", "ambient", "threshold", "ramp"};
  return a;
}

bool is_study_only(const SweepConfig& c) { return c.offset_bits || c.weight_bits || c.ref_cue_8bit; }

std::vector<std::string> picture_changes(const SweepConfig& c, int size) {
  std::vector<std::string> out;
  const SweepConfig d;
  if (c.size != size) out.push_back("size " + std::to_string(c.size) + " (asked " + std::to_string(size) + ")");
  if (c.smooth != d.smooth)
    out.push_back("smooth " + std::to_string(c.smooth) + " (default " + std::to_string(PreprocessOptions{}.smooth_order) + ")");
  if (c.ambient != d.ambient) {
    char b[96];
    std::snprintf(b, sizeof b, "ambient %g (default %g)", c.ambient / 100.0, PreprocessOptions{}.ambient);
    out.push_back(b);
  }
  if (c.threshold != d.threshold) out.push_back("threshold " + std::to_string(c.threshold) + " (default: the mode's)");
  if (c.ramp != d.ramp) out.push_back("ramp " + std::to_string(c.ramp) + " (default: the scene's)");
  return out;
}

namespace {

// The picture axis a change names ("smooth 10 (default 6)" -> "smooth").
std::string change_axis(const std::string& change) { return change.substr(0, change.find(' ')); }

std::string ms(double ns) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f ms", ns * 1e-6);
  return b;
}

// Sort key: lower is better. Among those meeting the target the objective,
// then the other cost, then the PROM and SRAM bits, then accuracy; among the
// others how far they miss.
// The last key, for exact ties (clipping that saves nothing): the fewer
// axes away from their defaults.
using Rank = std::tuple<int, double, double, double, double, int>;
int changed_axes(const SweepConfig& c) {
  static const SweepConfig d;
  int n = 0;
  for (const SweepAxis& ax : sweep_axes())
    if (ax.flag != "--size" && ax.value(c) != ax.value(d)) ++n;
  return n;
}
Rank rank_of(const Candidate& c, const Plan& p) {
  const double clbs = c.hw.clbs, bits = double(c.hw.prom_bits + c.hw.sram_bits);
  const int changed = changed_axes(c.point.config);
  if (c.meets)
    return p.minimise == Objective::kClbs ? Rank{0, clbs, c.ns, bits, -c.point.psnr, changed}
                                          : Rank{0, c.ns, clbs, bits, -c.point.psnr, changed};
  const double deficit = std::max(0.0, p.target_psnr - c.point.psnr);
  const double over = p.max_ns > 0 ? std::max(0.0, c.ns / p.max_ns - 1) : 0.0;
  return Rank{1, (c.hw.fits ? 0 : 1000) + deficit + 10 * over, p.minimise == Objective::kClbs ? clbs : c.ns,
              p.minimise == Objective::kClbs ? c.ns : clbs, -c.point.psnr, changed};
}

Candidate weigh(const PointResult& r, const Plan& p, const PlanFilter& f) {
  Candidate c;
  c.point = r;
  c.ns = ranking_ns(r, p.ranked_by);
  if (!f.area.empty()) c.hw = hardware_of(r.config, f.area);
  else c.hw.vus = r.config.vus;
  std::vector<std::string> miss;
  if (r.psnr < p.target_psnr) {
    char b[96];
    std::snprintf(b, sizeof b, "%.2f dB short of %.2f", p.target_psnr - r.psnr, p.target_psnr);
    miss.push_back(b);
  }
  if (p.max_ns > 0 && c.ns > p.max_ns) miss.push_back(ms(c.ns - p.max_ns) + " over " + ms(p.max_ns));
  if (!c.hw.fits) miss.push_back("does not fit the board's parts");
  c.meets = miss.empty();
  for (const std::string& m : miss) c.miss += (c.miss.empty() ? "" : ", ") + m;
  return c;
}

bool dominates(const Candidate& a, const Candidate& b) {
  const bool ge = a.point.psnr >= b.point.psnr && a.ns <= b.ns && a.hw.clbs <= b.hw.clbs;
  const bool gt = a.point.psnr > b.point.psnr || a.ns < b.ns || a.hw.clbs < b.hw.clbs;
  return ge && gt;
}

// What the plan can measure of why a point misses the target.
std::vector<std::string> causes_of(const Candidate& c, const Plan& p) {
  std::vector<std::string> out;
  const PointResult& r = c.point;
  const FrameControls mode = mode_defaults(parse_mode(r.scene.mode));
  const int T = r.config.threshold >= 0 ? r.config.threshold : mode.threshold;
  const double ambient = r.config.ambient >= 0 ? r.config.ambient / 100.0 : PreprocessOptions{}.ambient;
  if (r.psnr < p.target_psnr) {
    if (T > 0) {
      const std::string w = ambient_floor_warning(ambient, T);
      if (!w.empty()) out.push_back(w);
    }
    const int L = landing_for(r.config) >= 0 ? landing_for(r.config) : mode.landing_run;
    if (r.scene.mode == "surface" && L < kInfiniteLanding && L * r.config.step < 3.8 - 1e-9) {
      char b[256];
      std::snprintf(b, sizeof b,
                    "the landing run covers too little depth at that step: L %d x step %g = %.2f voxels (the "
                    "paper's 4 x 0.95 = 3.8; --landing-run scaled keeps it)",
                    L, r.config.step, L * r.config.step);
      out.push_back(b);
    }
  }
  if (!c.hw.fits)
    for (const std::string& n : c.hw.notes)
      if (n.find(" has ") != std::string::npos) out.push_back(n);
  return out;
}

}  // namespace


Plan make_plan(const std::vector<PointResult>& points, const std::string& scene, double target_psnr,
               const PlanFilter& filter) {
  Plan p;
  p.target_psnr = target_psnr;
  p.max_ns = filter.max_ns;
  p.minimise = filter.minimise;
  p.size = filter.size;
  std::vector<const PointResult*> scene_points;
  for (const PointResult& r : points) {
    if (r.scene.name != scene || (!filter.mode.empty() && r.scene.cls != filter.mode)) continue;
    if (!filter.clip.empty() && r.config.clip != (filter.clip == "on")) continue;
    if (is_study_only(r.config) && !filter.study) {
      ++p.excluded_study;
      continue;
    }
    bool allowed = true;
    for (const std::string& ch : picture_changes(r.config, filter.size))
      allowed = allowed && filter.allow.count(change_axis(ch));
    if (!allowed) {
      ++p.excluded_picture;
      continue;
    }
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
  std::vector<Candidate> all;
  for (const PointResult* rp : scene_points) {
    const PointResult& r = *rp;
    ++p.considered;
    if (!p.fastest || ns(r) < ns(*p.fastest)) p.fastest = r;
    if (!p.best_psnr || r.psnr > p.best_psnr->psnr) p.best_psnr = r;
    Candidate c = weigh(r, p, filter);
    if (c.meets) {
      ++p.meeting;
      if (!p.chosen || rank_of(c, p) < rank_of(*p.chosen, p)) p.chosen = c;
    } else if (!p.nearest || rank_of(c, p) < rank_of(*p.nearest, p)) {
      p.nearest = c;
    }
    all.push_back(std::move(c));
  }
  if (p.chosen) p.nearest.reset();
  for (const Candidate& c : all) {
    bool dominated = false;
    for (const Candidate& d : all) dominated = dominated || dominates(d, c);
    if (!dominated) p.front.push_back(c);
  }
  std::sort(p.front.begin(), p.front.end(),
            [](const Candidate& a, const Candidate& b) { return a.point.psnr < b.point.psnr; });
  if (p.nearest) p.causes = causes_of(*p.nearest, p);
  return p;
}

namespace {
std::string hw_text(const Hardware& h) {
  if (h.devices.empty()) return "";
  std::string s = ", " + std::to_string(h.clbs) + " CLBs (";
  for (size_t i = 0; i < h.devices.size(); ++i) {
    const Hardware::Device& d = h.devices[i];
    s += (i ? ", " : "") + d.name + " " + std::to_string(d.clb) + "/" + std::to_string(d.io) + " pins";
  }
  char b[128];
  std::snprintf(b, sizeof b, "), PROM %.0f kbit, cache SRAM %.0f kbit", h.prom_bits / 1024.0, h.sram_bits / 1024.0);
  return s + b;
}

std::string line(const char* what, const PointResult& r, RankModel m, const Hardware* hw = nullptr) {
  const double ns = ranking_ns(r, m);
  char b[640];
  std::snprintf(b, sizeof b,
                "%s: %sencoder %s, rmax %d, step %g, landing run %s, cue %s, cache %s/%d, %s, %d VU%s%s -> %.2f dB, "
                "%.1f frames/s modeled (%.2f ms), hit ratio %.1f%%, %llu raypoints",
                what, is_study_only(r.config) ? "[study-only] " : "", r.config.encoder.c_str(), r.config.rmax,
                r.config.step, sweep_axis("--landing-run").value(r.config).c_str(), r.config.cue ? "on" : "off",
                r.config.cache.c_str(), r.config.lines,
                r.config.order == "blocks" ? ("block " + std::to_string(r.config.block)).c_str() : "hilbert order",
                r.config.vus, r.config.vus > 1 ? "s" : "", r.config.clip ? ", rays clipped to the data" : "", r.psnr,
                ns > 0 ? 1e9 / ns : 0.0, ns * 1e-6, 100 * r.hit_ratio, static_cast<unsigned long long>(r.raypoints));
  std::string s = b;
  if (hw) s += hw_text(*hw);
  if (is_study_only(r.config)) {
    s += " (study-only:";
    if (r.config.offset_bits) s += " ref at " + std::to_string(r.config.offset_bits) + " offset bits";
    if (r.config.weight_bits) s += " ref at " + std::to_string(r.config.weight_bits) + "-bit weights";
    if (r.config.ref_cue_8bit) s += " ref with golden's 8-bit depth cue";
    s += "; the card does not run it as measured)";
  }
  return s + "\n";
}

std::string changes_text(const PointResult& r, int size) {
  std::string s;
  for (const std::string& ch : picture_changes(r.config, size)) s += "  another picture (allowed): " + ch + "\n";
  return s;
}

// What clipping the rays to the bounding box of the non-empty data did for the chosen point.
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
  char head[320];
  std::snprintf(head, sizeof head, "plan for %s at PSNR >= %.2f dB%s: %zu measured points, %zu meet the target\n",
                scene.c_str(), target_psnr, p.max_ns > 0 ? (" and " + ms(p.max_ns)).c_str() : "", p.considered,
                p.meeting);
  std::string s = head;
  if (p.excluded_study)
    s += "  " + std::to_string(p.excluded_study) + " study-only points left out (--study lets the plan choose them)\n";
  if (p.excluded_picture)
    s += "  " + std::to_string(p.excluded_picture) +
         " points with another picture left out (--size asks for another size; --allow "
         "size,smooth,ambient,threshold,ramp names what may change)\n";
  if (p.considered == 0) return s + "no points: run `rbcvr sweep --scenes " + scene + " ...` first\n";
  s += std::string("frame times by ") + rank_model_name(p.ranked_by) + "; cheapest = least " +
       (p.minimise == Objective::kClbs ? "CLBs, then time" : "time, then CLBs") + "\n";
  if (p.chosen) {
    const PointResult& c = p.chosen->point;
    s += line("chosen", c, p.ranked_by, &p.chosen->hw);
    s += changes_text(c, p.size);
    for (const std::string& n : p.chosen->hw.notes) s += "  hardware: " + n + "\n";
    s += clip_line(c);
    if (!c.command.empty()) s += "  reproduce: " + c.command + "\n";
    if (p.fastest && p.fastest->key != c.key)
      s += line(p.fastest->psnr >= target_psnr ? "  faster, with more hardware or over the time limit"
                                               : "  faster but too inaccurate",
                *p.fastest, p.ranked_by);
    else
      s += "  it is also the fastest point measured: the target costs nothing\n";
  } else {
    s += "no measured configuration meets the target\n";
    if (p.nearest) {
      s += line("  nearest", p.nearest->point, p.ranked_by, &p.nearest->hw);
      s += changes_text(p.nearest->point, p.size);
      s += "  it misses by " + p.nearest->miss + "\n";
    }
    for (const std::string& c : p.causes) s += "  cause: " + c + "\n";
    if (p.best_psnr && (!p.nearest || p.best_psnr->key != p.nearest->point.key))
      s += line("  most accurate", *p.best_psnr, p.ranked_by);
  }
  return s;
}

namespace {
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string vec3(const glm::dvec3& v) { return num(v.x) + "," + num(v.y) + "," + num(v.z); }
}  // namespace

Reproduction reproduce_commands(const PointResult& r, RankModel model) {
  const SceneSpec& s = r.scene;
  const SweepConfig& c = r.config;
  const FrameControls mode = mode_defaults(parse_mode(s.mode));
  const int T = c.threshold >= 0 ? c.threshold : mode.threshold;
  const int L = landing_for(c) >= 0 ? landing_for(c) : mode.landing_run;
  std::string scene_words = s.source;
  if (!s.labels.empty()) scene_words += " --labels " + s.labels;
  std::string materials = s.materials;
  if (c.ramp >= 0) {
    std::string spec = s.materials;
    if (spec.empty())
      spec = is_synthetic_source(s.source) ? make_synthetic(s.source).default_materials
                                           : s.labels.empty() ? kDefaultMaterials : kDefaultMaterialsWithLabels;
    std::vector<MaterialDef> m = parse_material_spec(spec);
    for (MaterialDef& d : m) d.ramp = c.ramp;
    materials = format_material_spec(m);
  }
  if (!materials.empty()) scene_words += " --materials '" + materials + "'";
  if (s.resample) scene_words += " --resample";
  scene_words += " --encoder " + c.encoder + " --rmax " + std::to_string(c.rmax);
  if (c.smooth) scene_words += " --smooth " + std::to_string(c.smooth);
  if (c.ambient >= 0) scene_words += " --ambient " + sweep_axis("--ambient").value(c);
  Reproduction out;
  out.encode = "rbcvr encode " + scene_words + " -o plan.rbc";
  const Camera cam = scene_camera(s, r.nx, r.ny, r.nz);
  out.render = "rbcvr render " + scene_words + " --mode " + s.mode + " --threshold " + std::to_string(T) +
               " --landing-run " + std::to_string(L) + " --size " + std::to_string(c.size) + " --step " +
               sweep_axis("--step").value(c) + " --block " + std::to_string(c.block) + " --order " + c.order +
               (c.cue ? "" : " --depth-cue 1,1") + (c.clip ? " --clip on" : "") + " --eye " + vec3(cam.eye) +
               " --target " + vec3(cam.target) + " --up " + vec3(cam.up) + " --fov " + num(cam.fov_deg) +
               " --upscale 1 --compare-ref" +
               (model == RankModel::kTransaction
                    ? std::string()
                    : std::string(" --backend ") + (model == RankModel::kRtl ? "rtl" : "hls-system") + " --vus " +
                          std::to_string(c.vus)) +
               " -o plan.png";
  return out;
}

std::string ambient_floor_warning(double ambient, int threshold) {
  const double floor = ambient * 255;
  if (std::fabs(floor - threshold) > kAmbientFloorMargin) return "";
  char b[400];
  std::snprintf(b, sizeof b,
                "the threshold T %d sits on the shading's ambient floor (ambient %g x 255 = %.1f, within %d levels): "
                "surfaces lit by the ambient term only straddle T, and the compressed levels move them across it "
                "(docs/sweep.md); another --ambient (e.g. 0.2) or --threshold moves it off",
                threshold, ambient, floor, kAmbientFloorMargin);
  return b;
}

std::vector<SearchAxis> search_axes(const SearchOptions& o, const SceneSpec& scene) {
  std::vector<SearchAxis> a;
  const bool surface = scene.mode == "surface";
  a.push_back({"--encoder", {"btc", "mse", "interp", "interp-search"}, false});
  a.push_back({"--rmax", {"0", "1", "2", "3", "4", "5", "6", "7"}, true});
  a.push_back({"--step", {"0.5", "0.65", "0.8", "0.95", "1.1", "1.25"}, true});
  if (surface) a.push_back({"--landing-run", {"mode", "scaled"}, false});
  // The clocked models and the board run the board's cache only.
  if (!o.clocked && !o.rtl) {
    a.push_back({"--cache", {"manhattan", "address", "lru", "hash", "none"}, false});
    a.push_back({"--lines", {"96", "192", "384", "768"}, true});
  }
  a.push_back({"--order", {"blocks", "hilbert"}, false});
  a.push_back({"--vus", {"1", "2"}, true});
  if (o.filter.clip.empty()) a.push_back({"--clip", {"off", "on"}, false});  // --clip on|off fixes it
  const auto allowed = [&](const char* n) { return o.filter.allow.count(n) > 0; };
  if (allowed("smooth")) a.push_back({"--smooth", {"0", "10", "14"}, true});
  if (allowed("ambient")) a.push_back({"--ambient", {"default", "0.2", "0.25"}, true});
  if (allowed("threshold") && surface) a.push_back({"--threshold", {"mode", "30", "36", "44"}, false});
  if (allowed("ramp")) a.push_back({"--ramp", {"scene", "20", "40"}, false});
  if (o.filter.study) {
    a.push_back({"--offset-bits", {"0", "3"}, false});
    a.push_back({"--weight-bits", {"0", "6"}, false});
  }
  return a;
}

namespace {
// The causes a missed target has, measured: the nearest configuration run
// again with one suspect moved (another picture, so never a candidate), and
// what that gained. Replaces the suspicions causes_of() reads off the
// configuration alone.
template <typename Eval>
void probe_causes(Plan& p, const Candidate& nearest, Eval& eval) {
  std::vector<std::string> out;
  const PointResult& r = nearest.point;
  const FrameControls mode = mode_defaults(parse_mode(r.scene.mode));
  const int T = r.config.threshold >= 0 ? r.config.threshold : mode.threshold;
  const double ambient = r.config.ambient >= 0 ? r.config.ambient / 100.0 : PreprocessOptions{}.ambient;
  char b[512];
  if (T > 0 && !ambient_floor_warning(ambient, T).empty()) {
    // The floor moved clear of T: up by 2 margins' worth of levels, in whole percent.
    SweepConfig c = r.config;
    c.ambient = int(std::lround((T + 3.0 * kAmbientFloorMargin) / 255 * 100));
    const Candidate m = eval(c);
    const double gain = m.point.psnr - r.psnr;
    if (gain > 0.5)
      std::snprintf(b, sizeof b,
                    "the threshold T %d sits on the shading's ambient floor (ambient %g x 255 = %.1f): measured, the "
                    "same configuration with --ambient %g (floor %.1f) gives %.2f dB (%+.2f dB); --allow ambient lets "
                    "the plan choose another shading",
                    T, ambient, ambient * 255, c.ambient / 100.0, c.ambient / 100.0 * 255, m.point.psnr, gain);
    else
      std::snprintf(b, sizeof b,
                    "not the ambient floor: T %d is within %d levels of it (ambient %g x 255 = %.1f), but moving the "
                    "floor off T (--ambient %g) gives %.2f dB (%+.2f dB)",
                    T, kAmbientFloorMargin, ambient, ambient * 255, c.ambient / 100.0, m.point.psnr, gain);
    out.push_back(b);
  }
  const int L = landing_for(r.config) >= 0 ? landing_for(r.config) : mode.landing_run;
  if (r.scene.mode == "surface" && L < kInfiniteLanding && L * r.config.step < 3.8 - 1e-9) {
    SweepConfig c = r.config;
    c.landing = kLandingScaled;
    const Candidate m = eval(c);
    std::snprintf(b, sizeof b,
                  "the landing run covers %.2f voxels of depth (L %d x step %g; the paper's 4 x 0.95 = 3.8): with "
                  "--landing-run scaled, %.2f dB (%+.2f dB)",
                  L * r.config.step, L, r.config.step, m.point.psnr, m.point.psnr - r.psnr);
    out.push_back(b);
  }
  if (r.psnr < p.target_psnr && p.best_psnr) {
    std::snprintf(b, sizeof b, "the most accurate configuration the search measured reaches %.2f dB on the axes searched",
                  p.best_psnr->psnr);
    out.push_back(b);
  }
  for (const std::string& c : p.causes)
    if (c.find("ambient floor") == std::string::npos && c.find("landing run") == std::string::npos) out.push_back(c);
  p.causes = out;
}
}  // namespace

SearchResult search_plan(PreparedScene& scene, const SearchOptions& o, VuBackend& backend) {
  SearchResult res;
  res.axes = o.axes.empty() ? search_axes(o, scene.spec()) : o.axes;
  res.full_grid = 1;
  for (const SearchAxis& a : res.axes) res.full_grid *= a.values.size();
  std::map<std::string, const PointResult*> known;
  for (const PointResult& r : o.known) known[r.key] = &r;
  std::map<std::string, PointResult> measured;  // this search's points, by key
  Plan rules;
  rules.target_psnr = o.target_psnr;
  rules.max_ns = o.filter.max_ns;
  rules.minimise = o.filter.minimise;
  rules.ranked_by = o.rtl ? RankModel::kRtl : o.clocked ? RankModel::kClocked : RankModel::kTransaction;
  const auto eval = [&](const SweepConfig& c) -> Candidate {
    const std::string key = point_key(scene.spec(), c);
    auto it = measured.find(key);
    if (it == measured.end()) {
      if (const auto k = known.find(key); k != known.end()) {
        ++res.reused;
        it = measured.emplace(key, *k->second).first;
      } else {
        PointResult r = run_point(scene, c, backend, o.threads);
        if (!o.suite_path.empty()) r.command = point_command(o.suite_path, scene.spec(), c);
        r.golden_image = r.ref_image = Image8{};
        if (o.on_new_point) o.on_new_point(r);
        ++res.ran;
        it = measured.emplace(key, std::move(r)).first;
      }
    }
    return weigh(it->second, rules, o.filter);
  };
  SweepConfig cur;
  cur.size = o.filter.size;
  cur.clocked = o.clocked;
  cur.rtl = o.rtl;
  cur.clip = o.filter.clip == "on";
  Candidate best = eval(cur);
  const auto say = [&](const std::string& what) {
    if (!o.progress) return;
    char b[256];
    std::snprintf(b, sizeof b, "plan: %zu run, %zu reused; %s %.2f dB, %s, %d CLBs%s", res.ran, res.reused,
                  what.c_str(), best.point.psnr, ms(best.ns).c_str(), best.hw.clbs,
                  best.meets ? "" : (" (misses: " + best.miss + ")").c_str());
    o.progress(b);
  };
  say("start");
  // Coarse (every other value of an ordered axis) then fine (the values beside).
  for (const size_t stride : {size_t(2), size_t(1)}) {
    for (;;) {
      Candidate next = best;
      for (const SearchAxis& a : res.axes) {
        const SweepAxis& ax = sweep_axis(a.flag);
        const std::string now = ax.value(best.point.config);
        const auto at = std::find(a.values.begin(), a.values.end(), now);
        if (at == a.values.end()) throw Error("plan: " + a.flag + " " + now + " is not among the searched values");
        const size_t i = size_t(at - a.values.begin());
        std::vector<size_t> nb;
        if (a.ordered) {
          if (i >= stride) nb.push_back(i - stride);
          if (i + stride < a.values.size()) nb.push_back(i + stride);
        } else {
          for (size_t j = 0; j < a.values.size(); ++j)
            if (j != i) nb.push_back(j);
        }
        for (const size_t j : nb) {
          SweepConfig c = best.point.config;
          ax.apply(c, a.values[j]);
          Candidate n = eval(c);
          if (rank_of(n, rules) < rank_of(next, rules)) next = n;
        }
      }
      if (next.point.key == best.point.key) break;
      best = next;
      say(stride == 2 ? "coarse" : "fine");
    }
  }
  std::vector<PointResult> pts;
  for (const auto& [k, r] : measured) pts.push_back(r);
  res.plan = make_plan(pts, scene.spec().name, o.target_psnr, o.filter);
  if (!res.plan.chosen && res.plan.nearest) probe_causes(res.plan, *res.plan.nearest, eval);
  say("done:");
  return res;
}

std::string plan_json(const SearchResult& s, const std::string& scene) {
  using nlohmann::json;
  const Plan& p = s.plan;
  const auto cand = [&](const Candidate& c) {
    json devices = json::array();
    for (const Hardware::Device& d : c.hw.devices)
      devices.push_back({{"name", d.name}, {"part", d.part}, {"clb", d.clb}, {"io", d.io}});
    const Reproduction rep = reproduce_commands(c.point, p.ranked_by);
    return json{{"key", c.point.key},       {"psnr", c.point.psnr},        {"ns", c.ns},
                {"clbs", c.hw.clbs},         {"devices", devices},          {"prom_bits", c.hw.prom_bits},
                {"sram_bits", c.hw.sram_bits}, {"vus", c.hw.vus},           {"fits", c.hw.fits},
                {"meets", c.meets},          {"miss", c.miss},              {"study_only", is_study_only(c.point.config)},
                {"picture_changes", picture_changes(c.point.config, c.point.config.size)},
                {"sweep_command", c.point.command}, {"encode", rep.encode}, {"render", rep.render},
                {"hardware_notes", c.hw.notes}};
  };
  json j = {{"scene", scene},
            {"target_psnr", p.target_psnr},
            {"max_ns", p.max_ns},
            {"minimise", p.minimise == Objective::kClbs ? "clbs" : "time"},
            {"model", rank_model_name(p.ranked_by)},
            {"points_run", s.ran},
            {"points_reused", s.reused},
            {"full_grid", s.full_grid},
            {"considered", p.considered},
            {"meeting", p.meeting},
            {"causes", p.causes}};
  if (p.chosen) j["chosen"] = cand(*p.chosen);
  if (p.nearest) j["nearest"] = cand(*p.nearest);
  json front = json::array();
  for (const Candidate& c : p.front) front.push_back(cand(c));
  j["front"] = front;
  json axes = json::array();
  for (const SearchAxis& a : s.axes) axes.push_back({{"flag", a.flag}, {"values", a.values}});
  j["axes"] = axes;
  return j.dump(1);
}

}  // namespace rbcvr
