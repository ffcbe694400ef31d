#include "host_sw/study/sweep.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "host_sw/perf/table1.hpp"
#include "host_sw/perf/timing_model.hpp"
#include "host_sw/preprocess/shade.hpp"
#include "host_sw/preprocess/synthetic.hpp"
#include "host_sw/ref/metrics.hpp"
#include "host_sw/ref/ref_compare.hpp"
#include "host_sw/study/clip.hpp"
#include "host_sw/study/truth.hpp"
#include "tables/weight_table.hpp"

namespace rbcvr {

namespace {

using nlohmann::json;

double capped(double psnr) { return std::isfinite(psnr) ? std::min(psnr, kPsnrCap) : kPsnrCap; }

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// PSNR of golden against ref over the pixels that received a ray: a frame
// that is mostly background otherwise scores high for the background alone.
double psnr_over_rays(const Image8& a, const Image8& b, const std::vector<RayParams>& rays) {
  if (rays.empty()) return kPsnrCap;
  double se = 0;
  for (const RayParams& r : rays) {
    const double d = double(a.data[r.id]) - double(b.data[r.id]);
    se += d * d;
  }
  const double m = se / double(rays.size());
  return m == 0 ? kPsnrCap : capped(10 * std::log10(255.0 * 255.0 / m));
}

json scene_json(const SceneSpec& s) {
  return {{"name", s.name}, {"class", s.cls}, {"source", s.source}, {"labels", s.labels},
          {"materials", s.materials}, {"view", s.view}, {"mode", s.mode}, {"resample", s.resample},
          {"truth", s.truth}, {"truth_scale", s.truth_scale}};
}

SceneSpec scene_from(const json& j) {
  SceneSpec s;
  s.name = j.at("name").get<std::string>();
  s.source = j.at("source").get<std::string>();
  s.cls = j.value("class", s.cls);
  s.labels = j.value("labels", "");
  s.materials = j.value("materials", "");
  s.view = j.value("view", s.view);
  s.mode = j.value("mode", s.mode);
  s.resample = j.value("resample", false);
  s.truth = j.value("truth", "");
  s.truth_scale = j.value("truth_scale", 1);
  return s;
}

json config_json(const SweepConfig& c) {
  return {{"encoder", c.encoder}, {"rmax", c.rmax}, {"step", c.step}, {"cue", c.cue}, {"cache", c.cache},
          {"lines", c.lines}, {"block", c.block}, {"order", c.order}, {"vus", c.vus}, {"size", c.size}, {"landing", c.landing}, {"threshold", c.threshold},
          {"ref_cue_8bit", c.ref_cue_8bit}, {"offset_bits", c.offset_bits},
          {"weight_bits", c.weight_bits}, {"ramp", c.ramp}, {"smooth", c.smooth}, {"ambient", c.ambient}, {"clip", c.clip},
          {"clocked", c.clocked}, {"rtl", c.rtl}, {"truth", c.truth}};
}

SweepConfig config_from(const json& j) {
  SweepConfig c;
  c.encoder = j.value("encoder", c.encoder);
  c.rmax = j.value("rmax", c.rmax);
  c.step = j.value("step", c.step);
  c.cue = j.value("cue", c.cue);
  c.cache = j.value("cache", c.cache);
  c.lines = j.value("lines", c.lines);
  c.block = j.value("block", c.block);
  c.order = j.value("order", c.order);
  c.vus = j.value("vus", c.vus);
  c.size = j.value("size", c.size);
  c.landing = j.value("landing", c.landing);
  c.threshold = j.value("threshold", c.threshold);
  c.ref_cue_8bit = j.value("ref_cue_8bit", false);
  c.offset_bits = j.value("offset_bits", 0);
  c.weight_bits = j.value("weight_bits", 0);
  c.ramp = j.value("ramp", -1);
  c.smooth = j.value("smooth", 0);
  c.ambient = j.value("ambient", -1);
  c.clip = j.value("clip", false);
  c.clocked = j.value("clocked", false);
  c.rtl = j.value("rtl", false);
  c.truth = j.value("truth", false);
  return c;
}

FrameControls controls_for(const SceneSpec& s, const SweepConfig& c) {
  FrameControls fc = mode_defaults(parse_mode(s.mode));
  if (const int l = landing_for(c); l >= 0) fc.landing_run = uint16_t(l);
  if (c.threshold >= 0) fc.threshold = uint8_t(c.threshold);
  return fc;
}

}  // namespace

int landing_for(const SweepConfig& c) {
  if (c.landing != kLandingScaled) return c.landing;
  return int(std::clamp(std::lround(3.8 / c.step), 0L, 4094L));
}

std::vector<SceneSpec> load_suite(const std::string& path) {
  json j;
  try {
    const std::vector<uint8_t> bytes = read_file(path);
    j = json::parse(bytes.begin(), bytes.end());
  } catch (const json::exception& e) {
    throw Error("suite " + path + ": " + e.what());
  }
  std::vector<SceneSpec> out;
  try {
    for (const json& s : j.at("scenes")) out.push_back(scene_from(s));
  } catch (const json::exception& e) {
    throw Error("suite " + path + ": " + e.what());
  }
  if (out.empty()) throw Error("suite " + path + " has no scenes");
  return out;
}

const SceneSpec& find_scene(const std::vector<SceneSpec>& suite, const std::string& name) {
  for (const SceneSpec& s : suite)
    if (s.name == name) return s;
  std::string all;
  for (const SceneSpec& s : suite) all += (all.empty() ? "" : ", ") + s.name;
  throw Error("no scene '" + name + "' in the suite (" + all + ")");
}

Camera suite_camera(const std::string& view, int nx, int ny, int nz) {
  const Camera far = far_view(nx, ny, nz);
  const glm::dvec3 c = far.target;
  const double dist = glm::length(far.eye - far.target);
  if (view == "far") return far;
  if (view == "magnified") return magnified_view(nx, ny, nz);
  if (view == "walk") return sweep_views(nx, ny, nz, 8)[5];  // eye 0.16 of the far distance from the centre
  if (view == "grazing") {
    Camera g = far;
    g.eye = {c.x, c.y + dist, nz * 0.97};
    g.target = {c.x, c.y, nz * 0.80};
    g.fov_deg = 20;
    return g;
  }
  if (view == "side") {
    Camera s = far;
    s.eye = {c.x + dist, c.y, c.z};
    return s;
  }
  if (view == "corner") {
    Camera k = far;
    k.eye = {0, 0, 0};
    k.fov_deg = 60;
    return k;
  }
  if (view == "face" || view == "edge") {  // the eye on the +y face's centre / on the +y+z edge's midpoint
    Camera k = far;
    k.eye = {c.x, double(ny), view == "face" ? c.z : double(nz)};
    k.fov_deg = 60;
    return k;
  }
  if (view == "axis") {
    Camera a = far;
    a.fov_deg = 2;
    a.eye = c + (far.eye - c) * 8.0;
    return a;
  }
  throw Error("unknown view '" + view + "' (far, magnified, walk, grazing, side, corner, face, edge, axis)");
}

std::string point_key(const SceneSpec& s, const SweepConfig& c) {
  std::ostringstream k;
  k << s.name << "|" << c.encoder << "|r" << c.rmax << "|s" << fmt(c.step) << "|cue" << c.cue << "|" << c.cache << c.lines
    << "|b" << c.block << "|v" << c.vus << "|n" << c.size << "|L" << c.landing << "|q" << c.ref_cue_8bit;
  // Axes added later are spelled only when not at their default, so older
  // results files keep their keys.
  if (c.threshold >= 0) k << "|T" << c.threshold;
  if (c.offset_bits) k << "|ob" << c.offset_bits;
  if (c.weight_bits) k << "|wb" << c.weight_bits;
  if (c.ramp >= 0) k << "|ramp" << c.ramp;
  if (c.smooth) k << "|sm" << c.smooth;
  if (c.ambient >= 0) k << "|ka" << c.ambient;
  if (c.clip) k << "|clip";
  if (c.clocked) k << "|clocked";
  if (c.rtl) k << "|rtl";
  if (c.truth) k << "|truth";
  if (c.order != "blocks") k << "|" << c.order;
  return k.str();
}

std::string point_command(const std::string& suite_path, const SceneSpec& s, const SweepConfig& c) {
  std::ostringstream k;
  k << "rbcvr sweep --suite " << suite_path << " --scenes " << s.name << " --encoder " << c.encoder << " --rmax "
    << c.rmax << " --step " << fmt(c.step) << " --cue " << (c.cue ? "on" : "off") << " --cache " << c.cache
    << " --lines " << c.lines << " --block " << c.block << " --vus " << c.vus << " --size " << c.size;
  if (c.order != "blocks") k << " --order " << c.order;
  if (c.landing == kLandingScaled) k << " --landing-run scaled";
  else if (c.landing >= 0) k << " --landing-run " << c.landing;
  if (c.threshold >= 0) k << " --threshold " << c.threshold;
  if (c.ref_cue_8bit) k << " --ref-cue-8bit";
  if (c.offset_bits) k << " --offset-bits " << c.offset_bits;
  if (c.weight_bits) k << " --weight-bits " << c.weight_bits;
  if (c.ramp >= 0) k << " --ramp " << c.ramp;
  if (c.smooth) k << " --smooth " << c.smooth;
  if (c.ambient >= 0) k << " --ambient " << fmt(c.ambient / 100.0);
  if (c.clip) k << " --clip on";
  if (c.clocked) k << " --clocked";
  if (c.rtl) k << " --rtl";
  if (c.truth) k << " --truth";
  k << " -o point.jsonl";
  return k.str();
}

PreparedScene::PreparedScene(const SceneSpec& spec, int threads) : spec_(spec), threads_(threads) {}

PreparedScene::PreparedScene(const SceneSpec& spec, ShadedScene scene) : spec_(spec), in_memory_(true) {
  variants_["-1/0"].scene = std::move(scene);
}

namespace {
// The material spec the source is classified with when the scene names none.
std::string default_materials(const SceneSpec& s) {
  if (!s.materials.empty()) return s.materials;
  if (is_synthetic_source(s.source)) return make_synthetic(s.source).default_materials;
  return s.labels.empty() ? kDefaultMaterials : kDefaultMaterialsWithLabels;
}
}  // namespace

ShadedScene PreparedScene::preprocess_source(const std::string& source, int ramp, int smooth, int ambient) const {
  PreprocessOptions po;
  po.labels_path = spec_.labels;
  po.materials = spec_.materials;
  po.resample = spec_.resample;
  po.threads = threads_;
  if (smooth) po.smooth_order = smooth;
  if (ambient >= 0) po.ambient = ambient / 100.0;
  if (ramp >= 0) {  // every material's ramp replaced, the rest of the spec kept
    std::vector<MaterialDef> m = parse_material_spec(default_materials(spec_));
    for (MaterialDef& d : m) d.ramp = ramp;
    po.materials = format_material_spec(m);
  }
  return preprocess(source, po).scene;
}

PreparedScene::Variant& PreparedScene::variant(int ramp, int smooth, int ambient) {
  std::string key = std::to_string(ramp) + "/" + std::to_string(smooth);
  if (ambient >= 0) key += "/ka" + std::to_string(ambient);
  auto it = variants_.find(key);
  if (it != variants_.end()) return it->second;
  if (in_memory_) throw Error("scene " + spec_.name + " is built in memory: no ramp or smoothing variants");
  Variant& v = variants_[key];
  v.scene = preprocess_source(spec_.source, ramp, smooth, ambient);
  return v;
}

const ShadedScene& PreparedScene::scene(int ramp, int smooth, int ambient) {
  return variant(ramp, smooth, ambient).scene;
}

const RbcImage& PreparedScene::image(const std::string& encoder, int rmax, int threshold, int ramp, int smooth,
                                     int ambient) {
  Variant& v = variant(ramp, smooth, ambient);
  const std::string key = encoder + "/" + std::to_string(rmax) + "/" + std::to_string(threshold);
  auto& slot = v.images[key];
  if (!slot) {
    EncodeOptions eo;
    eo.encoder = parse_encoder(encoder);
    eo.threshold = threshold;
    slot = std::make_unique<RbcImage>(encode_rbc(v.scene, rmax, eo));
  }
  return *slot;
}

const ShadedScene& PreparedScene::truth(int ramp, int smooth) {
  if (spec_.truth.empty()) throw Error("scene " + spec_.name + " has no analytic truth");
  const std::string key = std::to_string(ramp) + "/" + std::to_string(smooth);
  auto it = truths_.find(key);
  if (it != truths_.end()) return it->second;
  std::vector<MaterialDef> m = parse_material_spec(default_materials(spec_));
  if (m.size() != 1) throw Error("truth: scene " + spec_.name + " must have one material");
  if (ramp >= 0) m[0].ramp = ramp;
  return truths_[key] = analytic_truth(spec_.source, spec_.truth_scale, m[0], smooth ? smooth : kSmoothOrder, threads_);
}

namespace {
double image_psnr(const Image8& a, const Image8& b) {
  return capped(psnr(plane_from_u8(a.data.data(), a.width, a.height), plane_from_u8(b.data.data(), b.width, b.height)));
}

}  // namespace

PointResult run_point(PreparedScene& scene, const SweepConfig& c, VuBackend& backend, int threads) {
  if (c.vus < 1 || c.vus > 2) throw Error("sweep: vus " + std::to_string(c.vus) + " must be 1 or 2");
  if (c.offset_bits < 0 || c.offset_bits > 8)
    throw Error("sweep: offset bits " + std::to_string(c.offset_bits) + " outside 0..8");
  if (c.weight_bits < 0 || c.weight_bits > 16)
    throw Error("sweep: weight bits " + std::to_string(c.weight_bits) + " outside 0..16");
  PointResult r;
  r.scene = scene.spec();
  r.config = c;
  r.key = point_key(r.scene, c);
  const FrameControls controls = controls_for(r.scene, c);
  if (c.truth && c.ambient >= 0) throw Error("sweep: --truth is defined for the default ambient only");
  const ShadedScene& shaded = scene.scene(c.ramp, c.smooth, c.ambient);
  const RbcImage& img = scene.image(c.encoder, c.rmax, controls.threshold, c.ramp, c.smooth, c.ambient);
  r.nx = img.nx;
  r.ny = img.ny;
  r.nz = img.nz;
  const Camera camera = suite_camera(r.scene.view, img.nx, img.ny, img.nz);
  RaySettings rs;
  rs.width = rs.height = c.size;
  rs.step = c.step;
  rs.block = c.block;
  rs.order = parse_ray_order(c.order);
  rs.threads = threads;
  if (!c.cue) rs.cue_near = rs.cue_far = 1.0;
  // render()'s steps, with the host's optional clipping between ray setup and the VU.
  RenderOutput out;
  setup_rays(camera, img.nx, img.ny, img.nz, rs, out.rays);
  FrameParams& f = out.rays.frame;
  f.threshold = controls.threshold;
  f.landing_run = controls.landing_run;
  std::copy(controls.materials, controls.materials + kMaterials, f.materials);
  const std::vector<RayParams> all_rays = out.rays.rays;
  if (c.clip) {
    out.rays.rays = clip_rays(all_rays, data_box(shaded.intensity));
    RayCounters unclipped;
    for (const RayResult& x : run_rays(img, f, all_rays, backend)) unclipped += x.count;
    r.raypoints_unclipped = unclipped.visited;
  }
  const auto t0 = std::chrono::steady_clock::now();
  out.results = run_rays(img, f, out.rays.rays, backend);
  out.seconds_vu = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const RayResult& x : out.results) out.totals += x.count;
  frames_from_results(c.size, c.size, out.results, out.frames);
  r.golden_seconds = out.seconds_vu;
  r.rays = out.rays.rays.size();
  r.raypoints = out.totals.visited;
  if (!c.clip) r.raypoints_unclipped = r.raypoints;
  RefOptions ro;
  ro.offset_bits = c.offset_bits;
  ro.weight_bits = c.weight_bits;
  ro.cue_8bit = c.ref_cue_8bit;
  const RefComparison cmp = compare_with_ref(shaded, out, ComposeOptions{}, threads, ro);
  r.psnr = capped(cmp.metric("composed").psnr);
  r.ssim = cmp.metric("composed").ssim;
  r.psnr_rays = psnr_over_rays(cmp.golden_image, cmp.ref_image, all_rays);
  r.golden_image = cmp.golden_image;
  r.ref_image = cmp.ref_image;
  if (c.offset_bits || c.weight_bits) {
    // What that PROM alone costs: the quantised ref against the exact one.
    const RefComparison exact = compare_with_ref(shaded, out, ComposeOptions{}, threads, RefOptions{});
    r.quant_psnr = image_psnr(cmp.ref_image, exact.ref_image);
  }
  if (c.truth) {
    const TruthComparison t =
        compare_with_truth(scene.truth(c.ramp, c.smooth), r.scene.truth_scale, out, cmp.ref_image, threads);
    r.truth_psnr_golden = capped(t.psnr_golden);
    r.truth_psnr_ref = capped(t.psnr_ref);
  }
  // The clocked models of the card (sim/, registered by the CLI and the
  // tests), each with its own Manhattan cache of kCacheLines, fresh per frame:
  // the HLS system model and the RTL card on its simulated PCI bus.
  const auto run_model = [&](const std::string& name, ModelRun& m) {
    if (!has_backend(name)) return;
    BackendOptions bo;
    bo.vus = c.vus;
    auto sys = make_backend(name, bo);
    std::vector<RayResult> results;
    const RunStats st = sys->run(FrameSetup{&img, weight_table().data(), f}, out.rays.rays, results);
    m.ns = st.ns();
    m.hit_ratio = st.hit_ratio();
    // The rays' records (the board's VU keeps only the counters a record carries).
    m.same = results.size() == out.results.size() &&
             std::equal(results.begin(), results.end(), out.results.begin(), same_record);
  };
  if (c.clocked) run_model("hls-system", r.clocked);
  if (c.rtl) run_model("rtl", r.rtl);
  const FrameTrace trace = trace_frame(img, weight_table().data(), f, out.rays.rays, threads);
  auto cache = make_cache(parse_cache_kind(c.cache), c.lines);
  cache->invalidate();
  const FrameTiming t = simulate_frame(trace, *cache, c.vus);
  r.hits = t.counts.hits;
  r.misses = t.counts.misses;
  r.hit_ratio = t.counts.hit_ratio();
  r.modeled_ns = t.ns;
  r.modeled_fps = t.frame_rate_hz();
  return r;
}

std::string point_json(const PointResult& r) {
  json j = {{"key", r.key}, {"command", r.command}, {"scene", scene_json(r.scene)},
                  {"config", config_json(r.config)}, {"dims", {r.nx, r.ny, r.nz}}, {"psnr", r.psnr},
                  {"ssim", r.ssim}, {"psnr_rays", r.psnr_rays}, {"rays", r.rays}, {"raypoints", r.raypoints},
                  {"hits", r.hits}, {"misses", r.misses}, {"hit_ratio", r.hit_ratio}, {"modeled_ns", r.modeled_ns},
                  {"modeled_fps", r.modeled_fps}, {"golden_seconds", r.golden_seconds},
                  {"quant_psnr", r.quant_psnr}, {"raypoints_unclipped", r.raypoints_unclipped},
                  {"truth_psnr_golden", r.truth_psnr_golden}, {"truth_psnr_ref", r.truth_psnr_ref}};
  // A model's fields are flat in the record: clocked_ns, clocked_hit_ratio, clocked_same, rtl_...
  for (const auto& [prefix, m] : {std::pair<std::string, const ModelRun&>{"clocked", r.clocked}, {"rtl", r.rtl}}) {
    j[prefix + "_ns"] = m.ns;
    j[prefix + "_hit_ratio"] = m.hit_ratio;
    j[prefix + "_same"] = m.same;
  }
  return j.dump();
}

PointResult point_from_json(const std::string& line) {
  PointResult r;
  try {
    const json j = json::parse(line);
    r.key = j.at("key").get<std::string>();
    r.command = j.value("command", "");
    r.scene = scene_from(j.at("scene"));
    r.config = config_from(j.at("config"));
    r.nx = j.at("dims")[0];
    r.ny = j.at("dims")[1];
    r.nz = j.at("dims")[2];
    r.psnr = j.at("psnr");
    r.ssim = j.at("ssim");
    r.psnr_rays = j.at("psnr_rays");
    r.rays = j.at("rays");
    r.raypoints = j.at("raypoints");
    r.hits = j.at("hits");
    r.misses = j.at("misses");
    r.hit_ratio = j.at("hit_ratio");
    r.modeled_ns = j.at("modeled_ns");
    r.modeled_fps = j.at("modeled_fps");
    r.golden_seconds = j.at("golden_seconds");
    r.quant_psnr = j.value("quant_psnr", 0.0);
    r.raypoints_unclipped = j.value("raypoints_unclipped", r.raypoints);
    for (const auto& [prefix, m] : {std::pair<std::string, ModelRun&>{"clocked", r.clocked}, {"rtl", r.rtl}}) {
      m.ns = j.value(prefix + "_ns", 0.0);
      m.hit_ratio = j.value(prefix + "_hit_ratio", 0.0);
      m.same = j.value(prefix + "_same", false);
    }
    r.truth_psnr_golden = j.value("truth_psnr_golden", 0.0);
    r.truth_psnr_ref = j.value("truth_psnr_ref", 0.0);
  } catch (const json::exception& e) {
    throw Error(std::string("sweep record: ") + e.what());
  }
  return r;
}

std::vector<PointResult> read_points(const std::string& path) {
  std::vector<PointResult> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(point_from_json(line));
  return out;
}

}  // namespace rbcvr
