#include "host_sw/view/view_page.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/frame_store.hpp"
#include "host_sw/formats/image_io.hpp"
#include "host_sw/formats/nifti_io.hpp"
#include "host_sw/ref/metrics.hpp"
#include "host_sw/ref/ref_compare.hpp"
#include "host_sw/study/plan.hpp"
#include "host_sw/study/sweep.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace rbcvr {

namespace {

bool is_file(const std::string& p) {
  std::error_code ec;
  return !p.empty() && fs::is_regular_file(p, ec);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string stem_of_png(const std::string& png) { return ends_with(png, ".png") ? png.substr(0, png.size() - 4) : png; }

// The page's own files and the libraries it loads, relative to the web dir.
const char* const kPageFiles[] = {"index.html", "view.js", "view.css"};
struct LibFile {
  const char *from, *to;
};
const LibFile kLibFiles[] = {{"node_modules/uplot/dist/uPlot.iife.min.js", "lib/uPlot.iife.min.js"},
                             {"node_modules/uplot/dist/uPlot.min.css", "lib/uPlot.min.css"}};

// Only with --volume: NiiVue's browser bundle (a UMD script, which file://
// loads; its ES module build would need a server).
const LibFile kNiivue = {"node_modules/@niivue/niivue/dist/niivue.umd.js", "lib/niivue.umd.js"};

json parse_json_file(const std::string& path) {
  const std::vector<uint8_t> b = read_file(path);
  try {
    return json::parse(b.begin(), b.end());
  } catch (const json::exception& e) {
    throw Error(path + ": not JSON: " + e.what());
  }
}

void copy_file(const std::string& from, const std::string& to) { write_file_atomic(to, read_file(from)); }

// One part's budget (the paper's parts) and the gate rbcvr area --check applies.
struct PartBudget {
  const char* name;
  int clbs, io;
};
constexpr PartBudget kParts[] = {{"XC4013", 576, 160}, {"XC3195A", 484, 176}};
constexpr double kAreaGate = 0.80;

json area_json(const std::string& path) {
  const json j = parse_json_file(path);
  if (!j.is_object() || !j.contains("devices"))
    throw Error(path + ": field 'devices' missing (expected docs/area_baseline.json or rbcvr area's JSON)");
  json devices = json::array();
  auto add = [&](const std::string& name, const json& d) {
    try {
      const std::string part = d.at("part").get<std::string>();
      const int clb = d.at("clb").get<int>(), io = d.at("io").get<int>();
      if (std::none_of(std::begin(kParts), std::end(kParts), [&](const PartBudget& p) { return part == p.name; }))
        throw Error(path + ": device '" + name + "' field 'part' is '" + part + "', expected XC4013 or XC3195A");
      if (clb < 0 || io < 0)
        throw Error(path + ": device '" + name + "' has a negative 'clb' or 'io'");
      devices.push_back({{"name", name}, {"part", part}, {"clb", clb}, {"io", io}});
    } catch (const json::exception& e) {
      throw Error(path + ": device '" + name + "': " + e.what());
    }
  };
  const json& d = j.at("devices");
  if (d.is_object()) {
    for (auto it = d.begin(); it != d.end(); ++it) add(it.key(), it.value());
  } else if (d.is_array()) {
    for (const json& e : d) add(e.value("name", std::string("?")), e);
  } else {
    throw Error(path + ": field 'devices' is neither an object nor an array");
  }
  json parts = json::object();
  for (const PartBudget& p : kParts) parts[p.name] = {{"clbs", p.clbs}, {"io", p.io}};
  return {{"source", path}, {"devices", devices}, {"parts", parts}, {"gate", kAreaGate}};
}

// Frame sequence frame_0000.png, frame_0001.png, ... without gaps.
std::vector<std::string> walk_frames(const std::string& dir) {
  std::vector<std::string> out;
  for (int i = 0;; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", i);
    const std::string p = (fs::path(dir) / name).string();
    if (!is_file(p)) break;
    out.push_back(p);
  }
  if (out.empty()) throw Error(dir + ": no frame_0000.png (expected the frames of render --orbit)");
  return out;
}

std::string js_assign(const std::string& var, const json& value) {
  return "// Written by rbcvr view; the page reads it as a script (file:// forbids fetching JSON).\nwindow." + var +
         " = " + value.dump(-1, ' ', false, json::error_handler_t::replace) + ";\n";
}

json image_metrics(const std::string& png, const std::string& ref) {
  const Image8 a = read_png(png), b = read_png(ref);
  if (a.width != b.width || a.height != b.height || a.channels != 1 || b.channels != 1) return nullptr;
  const Plane pa = plane_from_u8(a.data.data(), a.width, a.height);
  const Plane pb = plane_from_u8(b.data.data(), b.width, b.height);
  const double p = psnr(pa, pb);
  json m = {{"ssim", ssim(pa, pb)}, {"width", a.width}, {"height", a.height}};
  m["psnr"] = std::isfinite(p) ? json(p) : json("inf");
  return m;
}

}  // namespace

std::string base64(const std::vector<uint8_t>& b) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((b.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < b.size(); i += 3) {
    const uint32_t v = uint32_t(b[i]) << 16 | uint32_t(b[i + 1]) << 8 | b[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i + 1 == b.size()) {
    const uint32_t v = uint32_t(b[i]) << 16;
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == b.size()) {
    const uint32_t v = uint32_t(b[i]) << 16 | uint32_t(b[i + 1]) << 8;
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

ViewRun run_from_png(const std::string& png) {
  if (!is_file(png)) throw Error(png + ": no such PNG (a RUN is the PNG a render wrote with -o)");
  ViewRun r;
  r.png = png;
  r.name = fs::path(stem_of_png(png)).filename().string();
  const std::string stem = stem_of_png(png);
  auto beside = [](const std::string& p) { return is_file(p) ? p : std::string(); };
  r.ref_png = beside(ref_png_path(png));
  r.diff_png = beside(diff_png_path(png));
  r.stats = beside(stem + ".json");
  r.frames = beside(stem + ".frames");
  return r;
}

std::vector<ViewRun> runs_in_dir(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": not a directory");
  std::vector<std::string> pngs;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string p = e.path().string();
    if (!e.is_regular_file() || !ends_with(p, ".png") || ends_with(p, ".ref.png") || ends_with(p, ".diff.png"))
      continue;
    const std::string stem = stem_of_png(p);
    if (is_file(stem + ".frames") || is_file(stem + ".ref.png")) pngs.push_back(p);
  }
  std::sort(pngs.begin(), pngs.end());
  std::vector<ViewRun> out;
  for (const auto& p : pngs) out.push_back(run_from_png(p));
  if (out.empty())
    throw Error(dir + ": no render in it (a NAME.png with NAME.frames or NAME.ref.png beside it)");
  return out;
}

std::string default_area_file() {
#ifdef RBCVR_VIEW_SOURCE_DIR
  const std::string p = std::string(RBCVR_VIEW_SOURCE_DIR) + "/docs/area_baseline.json";
  if (is_file(p)) return p;
#endif
  return "";
}

std::string find_web_dir(const std::string& explicit_dir, const std::string& executable) {
  std::vector<std::string> tried;
  const char* env = std::getenv("RBCVR_WEB_DIR");
  // A directory asked for (--web, or $RBCVR_WEB_DIR) is the only one tried.
  if (!explicit_dir.empty()) {
    tried.push_back(explicit_dir);
  } else if (env && *env) {
    tried.push_back(env);
  } else {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec && !executable.empty()) exe = fs::absolute(executable, ec);
    if (!exe.empty()) tried.push_back((exe.parent_path().parent_path() / "share/rbcvr/web").string());
#ifdef RBCVR_VIEW_SOURCE_DIR
    tried.push_back(std::string(RBCVR_VIEW_SOURCE_DIR) + "/web");
#endif
  }
  for (const std::string& d : tried) {
    if (!is_file(d + "/index.html")) continue;
    for (const char* f : kPageFiles)
      if (!is_file(d + "/" + f)) throw Error(d + ": page source " + f + " is missing");
    for (const LibFile& l : kLibFiles)
      if (!is_file(d + "/" + l.from))
        throw Error(d + "/" + l.from + " is missing: install the page's libraries with scripts/setup.sh (npm ci in " +
                    d + ")");
    return d;
  }
  std::string list;
  for (const auto& d : tried) list += (list.empty() ? "" : ", ") + d;
  throw Error("view: no page sources (index.html) in " + (list.empty() ? std::string("any directory") : list) +
              "; give --web DIR or set RBCVR_WEB_DIR");
}

std::string read_timeline(const std::string& path) {
  const json j = parse_json_file(path);
  auto bad = [&](const std::string& field, const std::string& why) -> Error {
    return Error(path + ": timeline field '" + field + "' " + why);
  };
  if (!j.is_object()) throw Error(path + ": a timeline is a JSON object");
  if (!j.contains("format") || j["format"] != "rbcvr-timeline-1")
    throw bad("format", "is " + (j.contains("format") ? j["format"].dump() : std::string("missing")) +
                            ", expected \"rbcvr-timeline-1\"");
  auto positive = [&](const char* f) -> double {
    if (!j.contains(f) || !j[f].is_number() || !(j[f].get<double>() > 0))
      throw bad(f, "is " + (j.contains(f) ? j[f].dump() : std::string("missing")) + ", expected a positive number");
    return j[f].get<double>();
  };
  positive("clock_ns");
  const double bucket = positive("bucket_clocks");
  positive("clocks");
  if (!j["bucket_clocks"].is_number_integer() || !j["clocks"].is_number_integer())
    throw bad("bucket_clocks", "and 'clocks' must be integers");
  const int vus = j.contains("vus") && j["vus"].is_number_integer() ? j["vus"].get<int>() : 0;
  if (vus < 1 || vus > 2) throw bad("vus", "is " + (j.contains("vus") ? j["vus"].dump() : "missing") + ", expected 1 or 2");
  size_t buckets = 0;
  bool first = true;
  auto series = [&](const std::string& name, const json& a) {
    if (!a.is_array() || a.empty()) throw bad(name, "is not a non-empty array of integers");
    if (first) buckets = a.size(), first = false;
    if (a.size() != buckets)
      throw bad(name, "has " + std::to_string(a.size()) + " buckets, the first series has " + std::to_string(buckets));
    for (size_t i = 0; i < a.size(); ++i)
      if (!a[i].is_number_integer() || a[i].get<long long>() < 0 || double(a[i].get<long long>()) > bucket)
        throw bad(name, "bucket " + std::to_string(i) + " is " + a[i].dump() + ", expected an integer 0.." +
                            j["bucket_clocks"].dump());
  };
  if (!j.contains("bus") || !j["bus"].is_object()) throw bad("bus", "is missing");
  for (const char* k : {"fill", "ray", "result", "status", "other", "idle"}) {
    if (!j["bus"].contains(k)) throw bad(std::string("bus.") + k, "is missing");
    series(std::string("bus.") + k, j["bus"][k]);
  }
  if (!j.contains("vu") || !j["vu"].is_array() || j["vu"].size() != size_t(vus))
    throw bad("vu", "must be an array of 'vus' = " + std::to_string(vus) + " objects");
  for (int v = 0; v < vus; ++v)
    for (const char* k : {"busy", "wait", "idle"}) {
      const std::string name = "vu[" + std::to_string(v) + "]." + k;
      if (!j["vu"][v].is_object() || !j["vu"][v].contains(k)) throw bad(name, "is missing");
      series(name, j["vu"][v][k]);
    }
  return j.dump();
}

ViewSummary write_view(const ViewSpec& s, const std::string& out_dir) {
  ViewSummary sum;
  if (s.web_dir.empty()) throw Error("view: no web directory");
  if (!s.plan_scene.empty() && s.results.empty()) throw Error("view: --plan needs --results (the sweep's JSON lines)");
  json data = {{"format", "rbcvr-view-1"}, {"runs", json::array()}};
  std::string frames_js = "// Written by rbcvr view: each run's result file (render --save-frames), base64.\n"
                          "window.RBCVR_FRAMES = [\n";
  int frames_count = 0;
  std::vector<std::pair<std::string, std::string>> copies;  // from, to (relative to out_dir)

  for (size_t i = 0; i < s.runs.size(); ++i) {
    const ViewRun& r = s.runs[i];
    const std::string dir = "runs/" + std::to_string(i);
    json run = {{"name", r.name}, {"png", dir + "/frame.png"}, {"source", r.png}};
    copies.push_back({r.png, dir + "/frame.png"});
    if (!r.ref_png.empty()) {
      run["ref"] = dir + "/ref.png";
      copies.push_back({r.ref_png, dir + "/ref.png"});
      run["metrics"] = image_metrics(r.png, r.ref_png);
    }
    if (!r.diff_png.empty()) {
      run["diff"] = dir + "/diff.png";
      copies.push_back({r.diff_png, dir + "/diff.png"});
    }
    if (!r.stats.empty()) run["stats"] = parse_json_file(r.stats);
    if (!r.frames.empty()) {
      const std::vector<uint8_t> bytes = read_file(r.frames);
      const MaterialFrames f = parse_frames(bytes, r.frames);  // refuses a bad file here, not in the page
      run["frames"] = frames_count++;
      run["frames_file"] = r.frames;
      run["frames_size"] = {f.width, f.height};
      run["meta"] = json::parse(f.meta);
      // Appended piecewise: GCC 12 warns (-Wrestrict, falsely) on "..." + std::string&&.
      frames_js += '"';
      frames_js += base64(bytes);
      frames_js += "\",\n";
    }
    data["runs"].push_back(run);
  }
  frames_js += "];\n";
  sum.runs = s.runs.size();

  if (!s.results.empty()) {
    json points = json::array();
    std::vector<PointResult> parsed;
    std::ifstream in(s.results);
    if (!in) throw Error(s.results + ": cannot read");
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (line.empty()) continue;
      try {
        parsed.push_back(point_from_json(line));
      } catch (const Error& e) {
        throw Error(s.results + ":" + std::to_string(n) + ": " + e.what());
      }
      points.push_back(json::parse(line));
    }
    if (points.empty()) throw Error(s.results + ": no sweep points in it");
    json sweep = {{"source", s.results}, {"points", points}};
    if (!s.plan_scene.empty()) {
      // The plan over the sweep's own picture: the rays a side its points of
      // that scene were rendered at (the page shows a sweep, not a new one).
      PlanFilter filter;
      for (const PointResult& r : parsed)
        if (r.scene.name == s.plan_scene) {
          filter.size = r.config.size;
          break;
        }
      const Plan p = make_plan(parsed, s.plan_scene, s.target_psnr, filter);
      if (p.considered == 0) throw Error("view: --plan " + s.plan_scene + ": no point of that scene in " + s.results);
      json plan = {{"scene", s.plan_scene},
                   {"target_psnr", s.target_psnr},
                   {"ranked_by", rank_model_name(p.ranked_by)},
                   {"text", describe_plan(p, s.plan_scene, s.target_psnr)}};
      plan["chosen"] = p.chosen ? json(p.chosen->point.key) : json(nullptr);
      if (p.chosen) sum.plan_key = p.chosen->point.key;
      sweep["plan"] = plan;
    }
    data["sweep"] = sweep;
    sum.points = points.size();
  }

  if (!s.timeline.empty()) {
    json t = json::parse(read_timeline(s.timeline));
    t["source"] = s.timeline;
    data["timeline"] = t;
    sum.timeline = true;
  }
  if (!s.area.empty()) {
    data["area"] = area_json(s.area);
    sum.devices = data["area"]["devices"].size();
  }
  if (!s.walk.empty()) {
    json frames = json::array();
    const auto w = walk_frames(s.walk);
    for (size_t i = 0; i < w.size(); ++i) {
      const std::string to = "walk/" + fs::path(w[i]).filename().string();
      copies.push_back({w[i], to});
      frames.push_back(to);
    }
    data["walk"] = {{"source", s.walk}, {"frames", frames}};
    sum.walk_frames = w.size();
  }

  std::string volume_js;
  if (!s.volume.empty()) {
    if (!is_file(s.web_dir + "/" + kNiivue.from))
      throw Error(s.web_dir + "/" + kNiivue.from + " is missing: install the page's libraries with scripts/setup.sh");
    const std::vector<uint8_t> bytes = read_file(s.volume);
    const RawVolume v = parse_nifti(bytes, s.volume, true);  // refuses what is not a NIfTI volume, naming it
    const std::string name = fs::path(s.volume).filename().string();
    data["volume"] = {{"name", name}, {"source", s.volume}, {"dims", {v.nx, v.ny, v.nz}}};
    volume_js = "// Written by rbcvr view: the NIfTI file, base64, for NiiVue's loadFromArrayBuffer.\n"
                "window.RBCVR_VOLUME = \"";
    volume_js += base64(bytes);
    volume_js += "\";\n";
    copies.push_back({s.web_dir + "/" + kNiivue.from, kNiivue.to});
    sum.volume = true;
  }

  // Everything read and checked; now the files.
  make_dirs(out_dir);
  std::set<std::string> dirs;
  for (const auto& c : copies) dirs.insert(fs::path(c.second).parent_path().string());
  dirs.insert("lib");
  dirs.insert("data");
  for (const auto& d : dirs) make_dirs(out_dir + "/" + d);
  for (const char* f : kPageFiles) copies.push_back({s.web_dir + "/" + f, f});
  for (const LibFile& l : kLibFiles) copies.push_back({s.web_dir + "/" + l.from, l.to});
  for (const auto& c : copies) copy_file(c.first, out_dir + "/" + c.second);
  write_file_atomic(out_dir + "/data/data.js", js_assign("RBCVR_DATA", data));
  write_file_atomic(out_dir + "/data/frames.js", frames_js);
  if (!volume_js.empty()) write_file_atomic(out_dir + "/data/volume.js", volume_js);
  sum.files = copies.size() + 2 + (volume_js.empty() ? 0 : 1);
  return sum;
}

}  // namespace rbcvr
