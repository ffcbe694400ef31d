#include "scene_source.hpp"

#include <chrono>

#include "encoder.hpp"
#include "error.hpp"

namespace rbcvr {

bool is_rbc_path(const std::string& s) { return s.size() > 4 && s.compare(s.size() - 4, 4, ".rbc") == 0; }

LoadedScene load_scene(const std::string& source, const SceneSourceOptions& options) {
  using clock = std::chrono::steady_clock;
  LoadedScene out;
  out.source = source;
  const auto t0 = clock::now();
  if (is_rbc_path(source)) {
    out.image = read_rbc(source);
    out.from_rbc = true;
    out.seconds_load = std::chrono::duration<double>(clock::now() - t0).count();
    return out;
  }
  if (options.rmax < 0 || options.rmax > kMaxRmax)
    throw Error("rmax " + std::to_string(options.rmax) + " is outside 0..7");
  throw Error(source + ": only .rbc input is supported until preprocess() lands");
}

}  // namespace rbcvr
