// What `rbcvr render` renders: an encoded .rbc file, or a NIfTI volume or a
// synthetic scene that is preprocessed (preprocess.hpp) and encoded on the fly.
#pragma once
#include <optional>
#include <string>

#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/formats/rbc_format.hpp"

namespace rbcvr {

struct SceneSourceOptions {
  PreprocessOptions preprocess;  // used for NIfTI and synthetic sources
  int rmax = kDefaultRmax;       // distance-coding radius for on-the-fly encoding
  EncodeOptions encode;          // which encoder fills the non-empty elements
};

struct LoadedScene {
  std::string source;
  RbcImage image;
  bool from_rbc = false;                  // the source was an .rbc file (image read, not encoded)
  std::optional<Preprocessed> preprocessed;  // the uncompressed scene, when encoded here (for ref)
  double seconds_load = 0, seconds_encode = 0;
};

bool is_rbc_path(const std::string& source);

// Throws rbcvr::Error naming the source when it cannot be read.
LoadedScene load_scene(const std::string& source, const SceneSourceOptions& options);

}  // namespace rbcvr
