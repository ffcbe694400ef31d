// The layers, enforced (docs/architecture.md): every #include "..." in the
// project's C++ is written from the repository root and points into the
// including file's own layer or into one the layer may use. The allowed
// arrows are read from build/layers.txt, which CMakeLists.txt writes from the
// same rbcvr_layer() calls that give each library its link dependencies, so
// the include check and the link graph cannot disagree.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support.hpp"

namespace fs = std::filesystem;

namespace {

struct Layers {
  std::map<std::string, std::set<std::string>> uses;  // layer dir -> dirs it may include ("*": any)
  // The layer a repository path belongs to: the longest layer dir that prefixes it.
  std::string layer_of(const std::string& path) const {
    std::string best;
    for (const auto& kv : uses)
      if ((path == kv.first || path.rfind(kv.first + "/", 0) == 0) && kv.first.size() > best.size()) best = kv.first;
    return best;
  }
};

Layers read_layers(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  Layers l;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::istringstream deps(line.substr(colon + 1));
    std::set<std::string>& s = l.uses[line.substr(0, colon)];
    for (std::string d; deps >> d;) s.insert(d);
  }
  return l;
}

// Every violation under `root` (a checkout), as "file: include ...".
std::vector<std::string> check_includes(const fs::path& root, const Layers& layers) {
  std::vector<std::string> out;
  static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  for (const char* top : {"host_sw", "hls", "sim", "tables", "tests"}) {
    if (!fs::exists(root / top)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp" && ext != ".h") continue;
      const std::string rel = fs::relative(e.path(), root).generic_string();
      if (rel.rfind("tests/data/", 0) == 0) continue;
      const std::string layer = layers.layer_of(rel);
      if (layer.empty()) {
        out.push_back(rel + ": in no layer (add its folder to an rbcvr_layer() in CMakeLists.txt)");
        continue;
      }
      const std::set<std::string>& allowed = layers.uses.at(layer);
      std::ifstream in(e.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const std::string inc = m[1];
        const std::string where = rel + ":" + std::to_string(n) + ": \"" + inc + "\"";
        // Verilator's generated headers (V<top>.h) are found through its own
        // include path, by the harness and by the RTL suites that poke a unit.
        if ((layer == "sim/rtl" || rel.rfind("tests/rtl/", 0) == 0) && inc.rfind("V", 0) == 0 &&
            inc.find('/') == std::string::npos)
          continue;
        if (!fs::exists(root / inc)) {
          out.push_back(where + " is not a path from the repository root");
          continue;
        }
        const std::string target = layers.layer_of(inc);
        if (allowed.count("*") || target == layer || allowed.count(target)) continue;
        out.push_back(where + ": layer " + layer + " may not include layer " + (target.empty() ? "(none)" : target));
      }
    }
  }
  return out;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(Layers, EveryIncludeFollowsTheAllowedArrows) {
  const Layers layers = read_layers(RBCVR_LAYERS_FILE);
  // The file names the layers the architecture promises.
  for (const char* l : {"host_sw/common", "host_sw/formats", "host_sw/preprocess", "host_sw/backend", "host_sw/golden", "host_sw/render",
                        "host_sw/ref", "host_sw/perf", "host_sw/cli", "hls", "sim", "sim/hls", "sim/pci", "tables"})
    EXPECT_TRUE(layers.uses.count(l)) << l;
  EXPECT_TRUE(layers.uses.at("hls").empty()) << "hls/ includes nothing outside hls/";
  for (const auto& kv : layers.uses)
    if (kv.first.rfind("host_sw/", 0) == 0 && kv.first != "host_sw/cli") {
      EXPECT_FALSE(kv.second.count("hls")) << kv.first;
      for (const std::string& used : kv.second) EXPECT_NE(used.rfind("sim", 0), 0u) << kv.first << " uses " << used;
    }
  EXPECT_EQ(layers.uses.at("tables"), std::set<std::string>{"host_sw/common"});
  for (const std::string& v : check_includes(RBCVR_SOURCE_DIR, layers)) ADD_FAILURE() << v;
}

TEST(Layers, CheckCatchesPlantedViolations) {
  const fs::path root = rbcvr::test::temp_dir("layers");
  const Layers layers = read_layers(RBCVR_LAYERS_FILE);
  write(root / "host_sw/common/error.hpp", "#pragma once\n");
  write(root / "hls/vu.hpp", "#pragma once\n");
  write(root / "sim/clock_loop.hpp", "#include \"hls/vu.hpp\"\n#include \"host_sw/common/error.hpp\"\n");
  ASSERT_TRUE(check_includes(root, layers).empty());
  // A host library reaching up into sim/, hls/ reaching into host_sw/, a bare
  // include name, and common reaching up into render.
  write(root / "host_sw/render/camera.cpp", "#include \"sim/clock_loop.hpp\"\n");
  write(root / "hls/vu.cpp", "#include \"host_sw/common/error.hpp\"\n");
  write(root / "host_sw/golden/golden.cpp", "#include \"error.hpp\"\n");
  write(root / "host_sw/common/file_io.cpp", "#include \"host_sw/render/camera.cpp\"\n");
  const auto v = check_includes(root, layers);
  const std::string all = [&] {
    std::string s;
    for (const auto& x : v) s += x + "\n";
    return s;
  }();
  EXPECT_EQ(v.size(), 4u) << all;
  EXPECT_NE(all.find("host_sw/render/camera.cpp:1: \"sim/clock_loop.hpp\": layer host_sw/render may not include layer sim"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("hls/vu.cpp:1: \"host_sw/common/error.hpp\": layer hls may not include layer host_sw/common"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("host_sw/golden/golden.cpp:1: \"error.hpp\" is not a path from the repository root"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("layer host_sw/common may not include layer host_sw/render"), std::string::npos) << all;
}

}  // namespace
