#include "host_sw/render/render.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <sstream>

#include <nlohmann/json.hpp>

#include "host_sw/common/error.hpp"
#include "tables/weight_table.hpp"

namespace rbcvr {

using nlohmann::json;

RenderMode parse_mode(const std::string& name) {
  if (name == "surface") return RenderMode::kSurface;
  if (name == "mip") return RenderMode::kMip;
  if (name == "translucent") return RenderMode::kTranslucent;
  throw Error("mode '" + name + "' is not one of surface, mip, translucent");
}

FrameControls mode_defaults(RenderMode mode) {
  FrameControls c;
  switch (mode) {
    case RenderMode::kSurface:
      c.threshold = kSurfaceThreshold;
      c.landing_run = kSurfaceLandingRun;
      break;
    case RenderMode::kMip:
      c.threshold = 0;
      c.landing_run = kInfiniteLanding;
      break;
    case RenderMode::kTranslucent:
      c.threshold = 0;
      c.landing_run = 0;
      std::fill(std::begin(c.materials), std::end(c.materials), uint8_t(kTranslucent));
      break;
  }
  return c;
}

void parse_materials(const std::string& spec, uint8_t out[kMaterials]) {
  std::stringstream ss(spec);
  std::string item;
  int t = 0;
  uint8_t p[kMaterials];
  while (std::getline(ss, item, ',')) {
    std::string s;
    for (char ch : item) s += char(std::tolower(static_cast<unsigned char>(ch)));
    if (t >= kMaterials) throw Error("materials: '" + spec + "' has more than 4 entries");
    if (s == "invalid" || s == "i" || s == "0") p[t] = kInvalid;
    else if (s == "opaque" || s == "o" || s == "1") p[t] = kOpaque;
    else if (s == "translucent" || s == "t" || s == "2") p[t] = kTranslucent;
    else if (s == "3") p[t] = kReserved;
    else throw Error("materials: entry " + std::to_string(t) + " '" + item + "' is not invalid, opaque or translucent");
    ++t;
  }
  if (t != kMaterials)
    throw Error("materials: '" + spec + "' has " + std::to_string(t) +
                " entries, expected 4 (properties of materials 0..3)");
  std::copy(p, p + kMaterials, out);
}

std::vector<RayResult> run_rays(const RbcImage& image, const FrameParams& frame, const std::vector<RayParams>& rays,
                                VuBackend& backend) {
  FrameSetup setup{&image, weight_table().data(), frame};
  std::vector<RayResult> results;
  backend.run(setup, rays, results);
  if (results.size() != rays.size())
    throw Error("backend " + backend.name() + " returned " + std::to_string(results.size()) + " results for " +
                std::to_string(rays.size()) + " rays");
  return results;
}

static json camera_json(const Camera& c) {
  return {{"eye", {c.eye.x, c.eye.y, c.eye.z}},
          {"target", {c.target.x, c.target.y, c.target.z}},
          {"up", {c.up.x, c.up.y, c.up.z}},
          {"fov", c.fov_deg}};
}

void render(const RbcImage& image, const RenderRequest& req, VuBackend& backend, RenderOutput& out) {
  using clock = std::chrono::steady_clock;
  weight_table();  // the PROM, built on a process's first use: timed neither as setup nor as render
  const auto t0 = clock::now();
  setup_rays(req.camera, image.nx, image.ny, image.nz, req.rays, out.rays);
  FrameParams& f = out.rays.frame;
  f.threshold = req.controls.threshold;
  f.landing_run = req.controls.landing_run;
  std::copy(req.controls.materials, req.controls.materials + kMaterials, f.materials);
  if (req.before_run) req.before_run(out.rays);
  const auto t1 = clock::now();
  out.run = backend.run(FrameSetup{&image, weight_table().data(), f}, out.rays.rays, out.results);
  if (out.results.size() != out.rays.rays.size())
    throw Error("backend " + backend.name() + " returned " + std::to_string(out.results.size()) + " results for " +
                std::to_string(out.rays.rays.size()) + " rays");
  const auto t2 = clock::now();
  out.seconds_setup = std::chrono::duration<double>(t1 - t0).count();
  out.seconds_vu = std::chrono::duration<double>(t2 - t1).count();
  out.totals = RayCounters{};
  for (const auto& r : out.results) out.totals += r.count;
  frames_from_results(req.rays.width, req.rays.height, out.results, out.frames);
  out.frames.meta = json{{"volume", {image.nx, image.ny, image.nz}},
                         {"camera", camera_json(req.camera)},
                         {"step", req.rays.step},
                         {"block", req.rays.block},
                         {"order", ray_order_name(req.rays.order)},
                         {"cue", {req.rays.cue_near, req.rays.cue_far}},
                         {"threshold", f.threshold},
                         {"landing_run", f.landing_run},
                         {"materials", {f.materials[0], f.materials[1], f.materials[2], f.materials[3]}},
                         {"mdrp", {f.mdrp[0], f.mdrp[1], f.mdrp[2]}},
                         {"backend", backend.name()},
                         {"rays", out.rays.rays.size()}}
                        .dump();
}

RenderOutput render(const RbcImage& image, const RenderRequest& req, VuBackend& backend) {
  RenderOutput out;
  render(image, req, backend, out);
  return out;
}

RenderTiming render_timed(const RbcImage& image, const RenderRequest& req, VuBackend& backend, int frames,
                         RenderOutput& out) {
  if (frames < 1 || frames > 1000) throw Error("repeat: " + std::to_string(frames) + " frames is outside 1..1000");
  RenderTiming t;
  t.frames = frames;
  render(image, req, backend, out);
  t.cold_setup = t.median_setup = out.seconds_setup;
  t.cold_vu = t.median_vu = out.seconds_vu;
  std::vector<double> setup, vu;
  for (int i = 1; i < frames; ++i) {
    render(image, req, backend, out);
    setup.push_back(out.seconds_setup);
    vu.push_back(out.seconds_vu);
  }
  auto median = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
  };
  if (!vu.empty()) {
    t.median_setup = median(setup);
    t.median_vu = median(vu);
  }
  return t;
}

std::string stats_json(const RenderOutput& out, const std::string& backend_name, const RenderTiming* timing) {
  const RayCounters& c = out.totals;
  const double setup = timing ? timing->median_setup : out.seconds_setup;
  const double vu = timing ? timing->median_vu : out.seconds_vu;
  json j{{"backend", backend_name},
         {"width", out.rays.frame.width},
         {"height", out.rays.frame.height},
         {"rays", out.rays.rays.size()},
         {"raypoints", {{"visited", c.visited}, {"empty", c.empty}, {"discarded", c.discarded},
                        {"below_threshold", c.below}, {"full", c.full}}},
         {"seconds_setup", setup},
         {"seconds_render", vu},
         {"raypoints_per_second", vu > 0 ? double(c.visited) / vu : 0.0}};
  if (out.run.clocked) {
    // The modelled hardware's own account of the frame (clocked back ends).
    j["modeled"] = {{"clocks", out.run.clocks},       {"ms_at_33mhz", out.run.ns() * 1e-6},
                    {"fetches", out.run.fetches},     {"hits", out.run.hits},
                    {"misses", out.run.misses},       {"hit_ratio", out.run.hit_ratio()},
                    {"bus_cycles", out.run.bus_cycles}};
  }
  if (timing) {
    j["frames_timed"] = timing->frames;
    j["cold_first_frame"] = {{"seconds_setup", timing->cold_setup}, {"seconds_render", timing->cold_vu}};
  }
  return j.dump(1) + "\n";
}

}  // namespace rbcvr
