#include "host_sw/preprocess/scene_source.hpp"

#include <chrono>

#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/error.hpp"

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
  Preprocessed pre = preprocess(source, options.preprocess);
  const auto t1 = clock::now();
  out.image = encode_rbc(pre.scene, options.rmax, options.encode);
  out.seconds_load = std::chrono::duration<double>(t1 - t0).count();
  out.seconds_encode = std::chrono::duration<double>(clock::now() - t1).count();
  out.preprocessed = std::move(pre);
  return out;
}

}  // namespace rbcvr
