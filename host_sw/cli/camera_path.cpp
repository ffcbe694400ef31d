#include "host_sw/cli/camera_path.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "host_sw/common/error.hpp"

namespace rbcvr::cli {

namespace {

std::string where(const std::string& path, int line) { return path + ":" + std::to_string(line); }

// A finite number filling the whole token (strtod accepts "nan" and "inf", refused here).
bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

glm::dvec3 parse_xyz(const std::string& at, const char* field, const std::string& tok) {
  glm::dvec3 v;
  std::stringstream ss(tok);
  std::string part;
  int n = 0;
  while (std::getline(ss, part, ',')) {
    double d;
    if (n >= 3 || !parse_number(part, d)) { n = -1; break; }
    v[n++] = d;
  }
  if (n != 3 || tok.back() == ',')
    throw Error(at + ": field " + field + " '" + tok + "' is not X,Y,Z (three finite numbers) or -");
  return v;
}

}  // namespace

std::vector<PathEntry> read_camera_path(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the camera path");
  std::vector<PathEntry> out;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (const size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    std::stringstream ss(text);
    std::vector<std::string> tok;
    for (std::string t; ss >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    const std::string at = where(path, line);
    if (tok.size() != 4)
      throw Error(at + ": " + std::to_string(tok.size()) + " fields, expected 4: eye target up fov (X,Y,Z X,Y,Z X,Y,Z DEG, "
                  "each or -)");
    PathEntry e;
    e.line = line;
    if (tok[0] != "-") { e.has_eye = true; e.given.eye = parse_xyz(at, "eye", tok[0]); }
    if (tok[1] != "-") { e.has_target = true; e.given.target = parse_xyz(at, "target", tok[1]); }
    if (tok[2] != "-") { e.has_up = true; e.given.up = parse_xyz(at, "up", tok[2]); }
    if (tok[3] != "-") {
      e.has_fov = true;
      if (!parse_number(tok[3], e.given.fov_deg))
        throw Error(at + ": field fov '" + tok[3] + "' is not a number of degrees or -");
    }
    if (out.size() == size_t(kMaxPathFrames))
      throw Error(at + ": more than " + std::to_string(kMaxPathFrames) + " cameras");
    out.push_back(e);
  }
  if (in.bad()) throw Error(path + ": read error");
  if (out.empty()) throw Error(path + ": no camera in the path (one a line: eye target up fov)");
  return out;
}

std::vector<Camera> resolve_camera_path(const std::string& path, const std::vector<PathEntry>& entries,
                                        const Camera& base) {
  std::vector<Camera> out;
  out.reserve(entries.size());
  for (const PathEntry& e : entries) {
    Camera c = base;
    if (e.has_eye) c.eye = e.given.eye;
    if (e.has_target) c.target = e.given.target;
    if (e.has_up) c.up = e.given.up;
    if (e.has_fov) c.fov_deg = e.given.fov_deg;
    try {
      validate_camera(c);
    } catch (const Error& err) {
      throw Error(where(path, e.line) + ": " + err.what());
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace rbcvr::cli
