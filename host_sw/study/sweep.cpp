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
#include "host_sw/preprocess/encoders_variants.hpp"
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
  json j = {{"name", s.name}, {"class", s.cls}, {"source", s.source}, {"labels", s.labels},
            {"materials", s.materials}, {"view", s.view}, {"mode", s.mode}, {"resample", s.resample},
            {"truth", s.truth}, {"truth_scale", s.truth_scale}};
  if (!s.camera.empty()) j["camera"] = s.camera;
  return j;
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
  s.camera = j.value("camera", "");
  return s;
}

json config_json(const SweepConfig& c) {
  json j = json::object();
  for (const SweepAxis& ax : sweep_axes()) ax.to_json(c, j);
  return j;
}

SweepConfig config_from(const json& j) {
  SweepConfig c;
  for (const SweepAxis& ax : sweep_axes()) ax.from_json(j, c);
  return c;
}

FrameControls controls_for(const SceneSpec& s, const SweepConfig& c) {
  FrameControls fc = mode_defaults(parse_mode(s.mode));
  if (const int l = landing_for(c); l >= 0) fc.landing_run = uint16_t(l);
  if (c.threshold >= 0) fc.threshold = uint8_t(c.threshold);
  return fc;
}

}  // namespace

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

namespace {

int to_int(const std::string& flag, const std::string& v) {
  size_t used = 0;
  int x = 0;
  try { x = std::stoi(v, &used); } catch (const std::exception&) { used = 0; }
  if (used != v.size() || v.empty()) throw Error(flag + " '" + v + "' is not an integer");
  return x;
}

double to_double(const std::string& flag, const std::string& v) {
  size_t used = 0;
  double x = 0;
  try { x = std::stod(v, &used); } catch (const std::exception&) { used = 0; }
  if (used != v.size() || v.empty()) throw Error(flag + " '" + v + "' is not a number");
  return x;
}

int in_range(const std::string& flag, const std::string& v, int lo, int hi) {
  const int x = to_int(flag, v);
  if (x < lo || x > hi) throw Error(flag + " " + v + " out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  return x;
}

bool on_off(const std::string& flag, const std::string& v) {
  if (v != "on" && v != "off") throw Error(flag + " '" + v + "' is not on or off");
  return v == "on";
}

// --ambient is the shading's ambient term as encode and render take it (0..1);
// a point keeps it in whole percent (its key and the preprocessing variant).
int ambient_percent(const std::string& v) {
  const double x = to_double("--ambient", v);
  const long pct = std::lround(x * 100);
  if (!(x >= 0 && x <= 1)) throw Error("--ambient " + v + " out of range 0..1");
  if (std::fabs(x * 100 - double(pct)) > 1e-6) throw Error("--ambient " + v + " is not a whole percent (0.01 steps)");
  return int(pct);
}

// An axis whose config field is `field` (int, double, bool or string) and whose
// JSON field is `json_key`: the JSON side is the same for all of them.
template <typename T>
SweepAxis field_axis(std::string flag, std::string json_key, T SweepConfig::*field, std::string help,
                     std::string default_value, int key_rank, int command_rank) {
  SweepAxis a;
  a.flag = std::move(flag);
  a.help = std::move(help);
  a.default_value = std::move(default_value);
  a.key_rank = key_rank;
  a.command_rank = command_rank;
  a.to_json = [json_key, field](const SweepConfig& c, json& j) { j[json_key] = c.*field; };
  a.from_json = [json_key, field](const json& j, SweepConfig& c) {
    if (j.contains(json_key)) c.*field = j.at(json_key).get<T>();
  };
  return a;
}

std::string ambient_text(int pct) { return pct < 0 ? "default" : fmt(pct / 100.0); }
std::string landing_text(int l) { return l == kLandingScaled ? "scaled" : l < 0 ? "mode" : std::to_string(l); }

std::vector<SweepAxis> make_axes() {
  using C = SweepConfig;
  const std::string n = std::to_string(kCacheLines);
  std::vector<SweepAxis> t;
  // Spelled always, in keys and commands (the first axes of the sweep).
  const auto always = [](std::string token, std::function<std::string(const C&)> value) {
    return [token, value](const C& c) { return token + value(c); };
  };
  const auto word = [](std::string flag, std::function<std::string(const C&)> value) {
    return [flag, value](const C& c) { return " " + flag + " " + value(c); };
  };
  // Spelled only off its default: axes added after the first results files.
  const auto unless = [](std::function<bool(const C&)> dflt, std::function<std::string(const C&)> text) {
    return [dflt, text](const C& c) { return dflt(c) ? std::string() : text(c); };
  };

  {
    SweepAxis a = field_axis("--encoder", "encoder", &C::encoder, "", "btc", 1, 1);
    a.help = "encoders, comma-separated: btc (the paper's), mse, threshold, interp, interp-search";
    a.apply = [](C& c, const std::string& v) {
      parse_encoder(v);
      c.encoder = v;
    };
    a.value = [](const C& c) { return c.encoder; };
    a.key = always("|", a.value);
    a.command = word("--encoder", a.value);
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--rmax", "rmax", &C::rmax, "skip radii 0..7, comma-separated",
                             std::to_string(kDefaultRmax), 2, 2);
    a.apply = [](C& c, const std::string& v) {
      c.rmax = to_int("--rmax", v);
      if (c.rmax < 0 || c.rmax > kMaxRmax) throw Error("--rmax " + v + " out of range 0..7");
    };
    a.value = [](const C& c) { return std::to_string(c.rmax); };
    a.key = always("|r", a.value);
    a.command = word("--rmax", a.value);
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--step", "step", &C::step, "ray steps, comma-separated", "0.95", 3, 3);
    a.apply = [](C& c, const std::string& v) { c.step = to_double("--step", v); };
    a.value = [](const C& c) { return fmt(c.step); };
    a.key = always("|s", a.value);
    a.command = word("--step", a.value);
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--cue", "cue", &C::cue, "depth cueing: on, off, or on,off", "on", 4, 4);
    a.apply = [](C& c, const std::string& v) { c.cue = on_off("--cue", v); };
    a.value = [](const C& c) { return std::string(c.cue ? "on" : "off"); };
    a.key = [](const C& c) { return "|cue" + std::to_string(int(c.cue)); };
    a.command = word("--cue", a.value);
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--cache", "cache", &C::cache,
                             "cache organisations: none, manhattan, address, lru, hash (direct mapped by XOR-folded "
                             "block coordinates)",
                             "manhattan", 5, 5);
    a.apply = [](C& c, const std::string& v) {
      parse_cache_kind(v);
      c.cache = v;
    };
    a.value = [](const C& c) { return c.cache; };
    a.key = always("|", a.value);  // the line count follows without a separator: "|manhattan384"
    a.command = word("--cache", a.value);
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--lines", "lines", &C::lines, "cache lines, comma-separated", n, 6, 6);
    a.apply = [](C& c, const std::string& v) { c.lines = to_int("--lines", v); };
    a.value = [](const C& c) { return std::to_string(c.lines); };
    a.key = a.value;
    a.command = word("--lines", a.value);
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--block", "block", &C::block, "screen block edges, comma-separated", "8", 7, 7);
    a.apply = [](C& c, const std::string& v) { c.block = to_int("--block", v); };
    a.value = [](const C& c) { return std::to_string(c.block); };
    a.key = always("|b", a.value);
    a.command = word("--block", a.value);
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--order", "order", &C::order,
                             "ray issue orders: blocks (square screen blocks), hilbert, comma-separated", "blocks", 22,
                             10);
    a.apply = [](C& c, const std::string& v) {
      parse_ray_order(v);
      c.order = v;
    };
    a.value = [](const C& c) { return c.order; };
    const auto dflt = [](const C& c) { return c.order == "blocks"; };
    a.key = unless(dflt, always("|", a.value));
    a.command = unless(dflt, word("--order", a.value));
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--vus", "vus", &C::vus, "Visualization Units: 1, 2 or 1,2", "1", 8, 8);
    a.apply = [](C& c, const std::string& v) { c.vus = to_int("--vus", v); };
    a.value = [](const C& c) { return std::to_string(c.vus); };
    a.key = always("|v", a.value);
    a.command = word("--vus", a.value);
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--offset-bits", "offset_bits", &C::offset_bits,
                             "study-only PROM model: ref snaps offsets to b bits (0 = exact; golden stays 4), e.g. 3,4,5",
                             "0", 13, 14);
    a.apply = [](C& c, const std::string& v) { c.offset_bits = in_range("--offset-bits", v, 0, 8); };
    a.value = [](const C& c) { return std::to_string(c.offset_bits); };
    const auto dflt = [](const C& c) { return c.offset_bits == 0; };
    a.key = unless(dflt, always("|ob", a.value));
    a.command = unless(dflt, word("--offset-bits", a.value));
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--weight-bits", "weight_bits", &C::weight_bits,
                             "study-only PROM model: ref rounds compound weights to w bits (0 = exact; golden stays 8)",
                             "0", 14, 15);
    a.apply = [](C& c, const std::string& v) { c.weight_bits = in_range("--weight-bits", v, 0, 16); };
    a.value = [](const C& c) { return std::to_string(c.weight_bits); };
    const auto dflt = [](const C& c) { return c.weight_bits == 0; };
    a.key = unless(dflt, always("|wb", a.value));
    a.command = unless(dflt, word("--weight-bits", a.value));
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--ramp", "ramp", &C::ramp, "opacity ramp width of every material, or 'scene' (its spec)",
                             "scene", 15, 16);
    a.apply = [](C& c, const std::string& v) { c.ramp = v == "scene" ? -1 : in_range("--ramp", v, 0, 255); };
    a.value = [](const C& c) { return c.ramp < 0 ? std::string("scene") : std::to_string(c.ramp); };
    const auto dflt = [](const C& c) { return c.ramp < 0; };
    a.key = unless(dflt, always("|ramp", a.value));
    a.command = unless(dflt, word("--ramp", a.value));
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--smooth", "smooth", &C::smooth,
                             "binomial smoothing order before the gradient (0 = default 6; even 2..14)", "0", 16, 17);
    a.apply = [](C& c, const std::string& v) {
      c.smooth = in_range("--smooth", v, 0, 14);
      if (c.smooth != 0 && (c.smooth < 2 || c.smooth % 2))
        throw Error("--smooth " + v + " is not 0 (the default) or even in 2..14");
    };
    a.value = [](const C& c) { return std::to_string(c.smooth); };
    const auto dflt = [](const C& c) { return c.smooth == 0; };
    a.key = unless(dflt, always("|sm", a.value));
    a.command = unless(dflt, word("--smooth", a.value));
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--ambient", "ambient", &C::ambient,
                             "ambient terms of the shading, 0..1 as encode and render take them (e.g. 0.2), or "
                             "'default' (0.15)",
                             "default", 17, 18);
    a.apply = [](C& c, const std::string& v) { c.ambient = v == "default" ? -1 : ambient_percent(v); };
    a.value = [](const C& c) { return ambient_text(c.ambient); };
    const auto dflt = [](const C& c) { return c.ambient < 0; };
    a.key = unless(dflt, [](const C& c) { return "|ka" + std::to_string(c.ambient); });
    a.command = unless(dflt, word("--ambient", a.value));
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--clip", "clip", &C::clip,
                             "rays clipped to the bounding box of non-empty data: on, off, or off,on", "off", 18, 19);
    a.apply = [](C& c, const std::string& v) { c.clip = on_off("--clip", v); };
    a.value = [](const C& c) { return std::string(c.clip ? "on" : "off"); };
    const auto dflt = [](const C& c) { return !c.clip; };
    a.key = unless(dflt, [](const C&) { return std::string("|clip"); });
    a.command = unless(dflt, [](const C&) { return std::string(" --clip on"); });
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--landing-run", "landing", &C::landing,
                             "landing runs L: 'mode' (its default), 0..4095, or 'scaled' (L = round(3.8 / step): the "
                             "paper's 4 raypoints at step 0.95 kept as a depth), comma-separated",
                             "mode", 10, 11);
    a.aliases = ",--landing";
    a.apply = [](C& c, const std::string& v) {
      c.landing = v == "mode" ? -1 : v == "scaled" ? kLandingScaled : in_range("--landing-run", v, 0, 4095);
    };
    a.value = [](const C& c) { return landing_text(c.landing); };
    a.key = [](const C& c) { return "|L" + std::to_string(c.landing); };
    a.command = unless([](const C& c) { return c.landing < 0 && c.landing != kLandingScaled; },
                       word("--landing-run", a.value));
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--threshold", "threshold", &C::threshold,
                             "thresholds T: 'mode' (its default) or 0..255, comma-separated", "mode", 12, 12);
    a.apply = [](C& c, const std::string& v) { c.threshold = v == "mode" ? -1 : in_range("--threshold", v, 0, 255); };
    a.value = [](const C& c) { return c.threshold < 0 ? std::string("mode") : std::to_string(c.threshold); };
    const auto dflt = [](const C& c) { return c.threshold < 0; };
    a.key = unless(dflt, always("|T", a.value));
    a.command = unless(dflt, word("--threshold", a.value));
    t.push_back(a);
  }
  {
    SweepAxis a = field_axis("--size", "size", &C::size, "rays per side", "128", 9, 9);
    a.kind = SweepAxis::kSingle;
    a.apply = [](C& c, const std::string& v) { c.size = in_range("--size", v, 8, 1024); };
    a.value = [](const C& c) { return std::to_string(c.size); };
    a.key = always("|n", a.value);
    a.command = word("--size", a.value);
    t.push_back(a);
  }
  // Switches: "1" on, "0" off.
  const auto switch_axis = [&](std::string flag, std::string json_key, bool C::*field, std::string help,
                               std::string token, int key_rank, int command_rank, bool key_always) {
    SweepAxis a = field_axis(flag, json_key, field, std::move(help), "0", key_rank, command_rank);
    a.kind = SweepAxis::kSwitch;
    a.apply = [flag, field](C& c, const std::string& v) {
      if (v != "0" && v != "1") throw Error(flag + " '" + v + "' is not 0 or 1");
      c.*field = v == "1";
    };
    a.value = [field](const C& c) { return std::string(c.*field ? "1" : "0"); };
    if (key_always)
      a.key = [token, field](const C& c) { return token + std::to_string(int(c.*field)); };
    else
      a.key = [token, field](const C& c) { return c.*field ? token : std::string(); };
    a.command = [flag, field](const C& c) { return c.*field ? " " + flag : std::string(); };
    t.push_back(a);
  };
  switch_axis("--ref-cue-8bit", "ref_cue_8bit", &C::ref_cue_8bit,
              "error budget: ref quantises the depth cue as golden does", "|q", 11, 13, true);
  switch_axis("--clocked", "clocked", &C::clocked,
              "also run the clocked system model (hls-system) for a second modeled time", "|clocked", 19, 20, false);
  switch_axis("--rtl", "rtl", &C::rtl,
              "also run the Verilog card on its simulated PCI bus (rtl, 450 ns fills, rays and results on the bus) "
              "for a third modeled time",
              "|rtl", 20, 21, false);
  switch_axis("--truth", "truth", &C::truth, "also measure golden and ref against the scene's analytic truth",
              "|truth", 21, 22, false);
  return t;
}

}  // namespace

const std::vector<SweepAxis>& sweep_axes() {
  static const std::vector<SweepAxis> axes = make_axes();
  return axes;
}

const SweepAxis& sweep_axis(const std::string& flag) {
  for (const SweepAxis& a : sweep_axes())
    if (a.flag == flag) return a;
  throw Error("sweep: no axis " + flag);
}

std::vector<SweepConfig> sweep_grid(const std::map<std::string, std::string>& values) {
  const std::vector<SweepAxis>& axes = sweep_axes();
  for (const auto& [flag, v] : values) sweep_axis(flag);  // a misspelt axis is an error, not a default
  // Each axis's values, parsed once: every value is checked before any point exists.
  std::vector<std::vector<std::string>> lists;
  for (const SweepAxis& a : axes) {
    const auto it = values.find(a.flag);
    const std::string text = it == values.end() ? a.default_value : it->second;
    std::vector<std::string> l = a.kind == SweepAxis::kList ? split_list(text) : std::vector<std::string>{text};
    SweepConfig probe;
    for (const std::string& v : l) a.apply(probe, v);
    lists.push_back(std::move(l));
  }
  std::vector<SweepConfig> out;
  for (const auto& l : lists)
    if (l.empty()) return out;
  // The product, the first axis outermost.
  std::vector<size_t> at(axes.size(), 0);
  for (;;) {
    SweepConfig c;
    for (size_t i = 0; i < axes.size(); ++i) axes[i].apply(c, lists[i][at[i]]);
    out.push_back(c);
    size_t i = axes.size();
    while (i > 0 && ++at[i - 1] == lists[i - 1].size()) at[--i] = 0;
    if (i == 0) break;
  }
  return out;
}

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

Camera scene_camera(const SceneSpec& s, int nx, int ny, int nz) {
  Camera cam = suite_camera(s.view, nx, ny, nz);
  std::stringstream in(s.camera);
  std::string item;
  while (std::getline(in, item, ';')) {
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    const std::string what = item.substr(0, eq), v = eq == std::string::npos ? "" : item.substr(eq + 1);
    double x[3];
    char tail = 0;
    if (what == "fov") {
      if (std::sscanf(v.c_str(), "%lf%c", &x[0], &tail) != 1) throw Error("scene " + s.name + ": camera fov '" + v + "' is not a number");
      cam.fov_deg = x[0];
      continue;
    }
    if (std::sscanf(v.c_str(), "%lf,%lf,%lf%c", &x[0], &x[1], &x[2], &tail) != 3)
      throw Error("scene " + s.name + ": camera " + what + " '" + v + "' is not X,Y,Z");
    const glm::dvec3 p{x[0], x[1], x[2]};
    if (what == "eye") cam.eye = p;
    else if (what == "target") cam.target = p;
    else if (what == "up") cam.up = p;
    else throw Error("scene " + s.name + ": camera '" + what + "' is not eye, target, up or fov");
  }
  validate_camera(cam);
  return cam;
}

namespace {
std::vector<const SweepAxis*> axes_by(int SweepAxis::*rank) {
  std::vector<const SweepAxis*> out;
  for (const SweepAxis& ax : sweep_axes()) out.push_back(&ax);
  std::stable_sort(out.begin(), out.end(), [rank](const SweepAxis* x, const SweepAxis* y) { return x->*rank < y->*rank; });
  return out;
}
}  // namespace

std::string point_key(const SceneSpec& s, const SweepConfig& c) {
  static const std::vector<const SweepAxis*> order = axes_by(&SweepAxis::key_rank);
  std::string k = s.name;
  for (const SweepAxis* ax : order) k += ax->key(c);
  return k;
}

std::string point_command(const std::string& suite_path, const SceneSpec& s, const SweepConfig& c) {
  static const std::vector<const SweepAxis*> order = axes_by(&SweepAxis::command_rank);
  std::string k = "rbcvr sweep --suite " + suite_path + " --scenes " + s.name;
  for (const SweepAxis* ax : order) k += ax->command(c);
  return k + " -o point.jsonl";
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

void check_models(const SweepConfig& c) {
  if (!c.clocked && !c.rtl) return;
  const std::string model = c.rtl ? "--rtl" : "--clocked";
  if (c.cache != "manhattan")
    throw Error("sweep: " + model + " runs the board's Manhattan cache only, not --cache " + c.cache);
  if (c.lines != kCacheLines)
    throw Error("sweep: " + model + " runs the board's " + std::to_string(kCacheLines) + "-line cache only, not --lines " +
                std::to_string(c.lines));
}

PointResult run_point(PreparedScene& scene, const SweepConfig& c, VuBackend& backend, int threads) {
  check_models(c);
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
  const Camera camera = scene_camera(r.scene, img.nx, img.ny, img.nz);
  RenderRequest req;
  req.camera = camera;
  req.rays.width = req.rays.height = c.size;
  req.rays.step = c.step;
  req.rays.block = c.block;
  req.rays.order = parse_ray_order(c.order);
  req.rays.threads = threads;
  if (!c.cue) req.rays.cue_near = req.rays.cue_far = 1.0;
  req.controls = controls;
  // The host's optional clipping between ray setup and the VU; the rays
  // before it are kept (the PSNR over the rays, the unclipped count).
  std::vector<RayParams> all_rays;
  req.before_run = [&](FrameRays& fr) {
    all_rays = fr.rays;
    if (c.clip) {
      fr.rays = clip_rays(all_rays, data_box(shaded.intensity));
      RayCounters unclipped;
      for (const RayResult& x : run_rays(img, fr.frame, all_rays, backend)) unclipped += x.count;
      r.raypoints_unclipped = unclipped.visited;
    }
  };
  const RenderOutput out = render(img, req, backend);
  const FrameParams& f = out.rays.frame;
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
