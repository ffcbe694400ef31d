#include "host_sw/perf/table1.hpp"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "host_sw/common/error.hpp"

namespace rbcvr {

const CacheResult& ViewResult::cache(CacheKind k) const {
  for (const auto& c : caches)
    if (c.kind == k) return c;
  throw Error("table1: view '" + name + "' has no result for cache " + cache_kind_name(k));
}

ViewResult measure_view(const RbcImage& img, const uint8_t* weights, const std::string& name, const Camera& cam,
                        const Table1Settings& s) {
  FrameRays fr = setup_rays(cam, img.nx, img.ny, img.nz, s.rays);
  fr.frame.threshold = s.threshold;
  fr.frame.landing_run = s.landing_run;
  for (auto& m : fr.frame.materials) m = kOpaque;  // a thresholded surface of every material
  ViewResult v;
  v.name = name;
  v.camera = cam;
  v.frame = fr.frame;
  v.rays = fr.rays.size();
  const FrameTrace trace = trace_frame(img, weights, fr.frame, fr.rays, s.threads);
  for (CacheKind k : kAllCacheKinds) {
    CacheResult r;
    r.kind = k;
    auto one = make_cache(k, s.lines);
    one->invalidate();  // a freshly loaded volume
    r.one_vu = simulate_frame(trace, *one, 1, s.timing);
    r.warm_hit_ratio = simulate_frame(trace, *one, 1, s.timing).counts.hit_ratio();
    auto two = make_cache(k, s.lines);
    two->invalidate();
    r.two_vu = simulate_frame(trace, *two, 2, s.timing);
    v.caches.push_back(r);
  }
  v.counts = v.caches.front().one_vu.counts;
  return v;
}

Table1Result run_table1(const RbcImage& img, const uint8_t* weights, const std::string& source,
                        const Table1Settings& s) {
  Table1Result t;
  t.source = source;
  t.nx = img.nx;
  t.ny = img.ny;
  t.nz = img.nz;
  t.settings = s;
  t.rows.push_back(measure_view(img, weights, "far (Figure 14a)", far_view(img.nx, img.ny, img.nz), s));
  t.rows.push_back(measure_view(img, weights, "magnified (Figure 14b)", magnified_view(img.nx, img.ny, img.nz), s));
  const auto views = sweep_views(img.nx, img.ny, img.nz, s.sweep_steps);
  const glm::dvec3 centre = far_view(img.nx, img.ny, img.nz).target;
  for (size_t i = 0; i < views.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "eye %.0f from centre", glm::length(views[i].eye - centre));
    t.sweep.push_back(measure_view(img, weights, name, views[i], s));
  }
  return t;
}

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string num(uint64_t v) {
  // Thousands separated by commas, as the paper's (European) points.
  std::string s = std::to_string(v), out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

nlohmann::json timing_json(const FrameTiming& t) {
  return {{"vus", t.vus},
          {"hits", t.counts.hits},
          {"misses", t.counts.misses},
          {"hit_ratio", t.counts.hit_ratio()},
          {"seconds", t.seconds()},
          {"frame_rate_hz", t.frame_rate_hz()},
          {"cycles_33mhz", t.cycles()},
          {"bus_busy_seconds", t.bus_busy_ns * 1e-9},
          {"pci_bound_seconds", t.pci_bound_ns * 1e-9}};
}

nlohmann::json view_json(const ViewResult& v) {
  nlohmann::json caches = nlohmann::json::object();
  for (const auto& c : v.caches)
    caches[cache_kind_name(c.kind)] = {{"one_vu", timing_json(c.one_vu)},
                                       {"two_vu", timing_json(c.two_vu)},
                                       {"warm_hit_ratio", c.warm_hit_ratio}};
  return {{"name", v.name},
          {"eye", {v.camera.eye.x, v.camera.eye.y, v.camera.eye.z}},
          {"target", {v.camera.target.x, v.camera.target.y, v.camera.target.z}},
          {"fov_deg", v.camera.fov_deg},
          {"mdrp", {v.frame.mdrp[0], v.frame.mdrp[1], v.frame.mdrp[2]}},
          {"rays", v.rays},
          {"raypoints", v.counts.raypoints},
          {"empty", v.counts.empty},
          {"discarded", v.counts.discarded},
          {"below", v.counts.below},
          {"full", v.counts.full},
          {"caches", caches}};
}

}  // namespace

std::string table1_json(const Table1Result& t) {
  nlohmann::json paper = nlohmann::json::array();
  for (const auto& p : kPaperTable1)
    paper.push_back({{"name", p.name}, {"raypoints", p.raypoints}, {"misses", p.misses}, {"hits", p.hits},
                     {"hit_ratio_pct", p.hit_ratio_pct}, {"empty", p.empty}, {"seconds", p.seconds},
                     {"frame_rate", p.frame_rate}});
  nlohmann::json rows = nlohmann::json::array(), sweep = nlohmann::json::array();
  for (const auto& v : t.rows) rows.push_back(view_json(v));
  for (const auto& v : t.sweep) sweep.push_back(view_json(v));
  const auto& s = t.settings;
  return nlohmann::json{{"source", t.source},
                        {"dims", {t.nx, t.ny, t.nz}},
                        {"settings",
                         {{"width", s.rays.width}, {"height", s.rays.height}, {"step", s.rays.step},
                          {"screen_block", s.rays.block}, {"threshold", s.threshold},
                          {"landing_run", s.landing_run}, {"cache_lines", s.lines},
                          {"ns", {{"empty", s.timing.ns_empty}, {"below", s.timing.ns_below},
                                  {"full", s.timing.ns_full}, {"hit", s.timing.ns_hit},
                                  {"fill", s.timing.ns_fill}}}}},
                        {"paper", paper},
                        {"rows", rows},
                        {"sweep", sweep}}
             .dump(2) + "\n";
}

std::string table1_markdown(const Table1Result& t) {
  std::string md;
  md += "# Table 1 (paper section 7), reproduced\n\n";
  md += "Source: `" + t.source + "` (" + std::to_string(t.nx) + "x" + std::to_string(t.ny) + "x" +
        std::to_string(t.nz) + "), " + std::to_string(t.settings.rays.width) + "x" +
        std::to_string(t.settings.rays.height) + " rays, step " + fmt("%g", t.settings.rays.step) +
        ", threshold " + std::to_string(t.settings.threshold) + ", landing run " +
        std::to_string(t.settings.landing_run) + ", " + std::to_string(t.settings.lines) +
        "-line cache. Times from the paper's per-raypoint assumptions (one VU, as the paper's "
        "simulator; two VUs sharing the bus, event driven).\n\n";
  md += "| view | cache | raypoints | misses | hits | hit ratio [%] | empty cells | time 1 VU [s] | "
        "rate 1 VU [Hz] | time 2 VUs [s] | rate 2 VUs [Hz] | PCI bound [s] |\n";
  md += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& p : kPaperTable1)
    md += std::string("| paper ") + p.name + " | Manhattan | " + num(p.raypoints) + " | " + num(p.misses) + " | " +
          num(p.hits) + " | " + fmt("%.1f", p.hit_ratio_pct) + " | " + num(p.empty) + " | " +
          fmt("%.3f", p.seconds) + " | " + fmt("%.2f", 1 / p.seconds) + " | | " + p.frame_rate +
          " (estimate) | " + fmt("%.3f", p.misses * 450e-9) + " |\n";
  for (const auto& v : t.rows)
    for (const auto& c : v.caches)
      md += "| " + v.name + " | " + cache_kind_name(c.kind) + " | " + num(c.one_vu.counts.raypoints) + " | " +
            num(c.one_vu.counts.misses) + " | " + num(c.one_vu.counts.hits) + " | " +
            fmt("%.1f", 100 * c.one_vu.counts.hit_ratio()) + " | " + num(v.counts.empty) + " | " +
            fmt("%.3f", c.one_vu.seconds()) + " | " + fmt("%.2f", c.one_vu.frame_rate_hz()) + " | " +
            fmt("%.3f", c.two_vu.seconds()) + " | " + fmt("%.2f", c.two_vu.frame_rate_hz()) + " | " +
            fmt("%.3f", c.one_vu.pci_bound_ns * 1e-9) + " |\n";
  md += "\n## Hit ratio from a far view to a walk-through\n\n";
  md += "Paper: 35% for large viewing distances to close to 98% for walk-throughs. One VU, cold cache "
        "(warm: the same frame again without clearing the valid bits).\n\n";
  md += "| view | rays | raypoints | empty | none | manhattan | manhattan warm | address | lru | "
        "time 1 VU [s] | time 2 VUs [s] |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& v : t.sweep) {
    const auto& m = v.cache(CacheKind::kManhattan);
    md += "| " + v.name + " | " + num(v.rays) + " | " + num(v.counts.raypoints) + " | " + num(v.counts.empty) +
          " | " + fmt("%.1f", 100 * v.cache(CacheKind::kNone).one_vu.counts.hit_ratio()) + " | " +
          fmt("%.1f", 100 * m.one_vu.counts.hit_ratio()) + " | " + fmt("%.1f", 100 * m.warm_hit_ratio) + " | " +
          fmt("%.1f", 100 * v.cache(CacheKind::kDirectAddress).one_vu.counts.hit_ratio()) + " | " +
          fmt("%.1f", 100 * v.cache(CacheKind::kLru).one_vu.counts.hit_ratio()) + " | " +
          fmt("%.3f", m.one_vu.seconds()) + " | " + fmt("%.3f", m.two_vu.seconds()) + " |\n";
  }
  return md;
}

}  // namespace rbcvr
