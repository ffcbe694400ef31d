// The paper's preprocessing (section 2), before encoding: a scene source (a
// NIfTI volume or a synthetic scene) is windowed to 8 bits, classified into up
// to four materials, and gradient shaded into one 8-bit intensity per voxel.
// docs/preprocessing.md documents every option and the synthetic scenes.
#pragma once
#include <string>

#include "params.hpp"
#include "volume.hpp"

namespace rbcvr {

struct PreprocessOptions {
  std::string labels_path;   // optional label volume on the same grid
  std::string materials;     // classification spec (docs/preprocessing.md); "" = default for the source
  double window_lo_pct = 0.5, window_hi_pct = 99.5;  // percentile window to 8 bits
  bool resample = false;     // allow (and perform) downsampling of axes over 256
  int lights = 6;            // directional lights at infinity
  double ambient = 0.15;     // ambient term of the shading
};

struct Preprocessed {
  ShadedScene scene;             // what encode_rbc takes
  Volume8 windowed;              // the 8-bit input before classification (for ref and tests)
  float spacing[3] = {1, 1, 1};  // voxel size after resampling
  std::string source;            // what was loaded
  double seconds_load = 0, seconds_classify = 0, seconds_shade = 0;
};

// `source` is a NIfTI path or a synthetic scene "synthetic:NAME[:N]"
// (NAME = marschner-lobb | shepp-logan | spheres, N = grid size).
Preprocessed preprocess(const std::string& source, const PreprocessOptions& options);

}  // namespace rbcvr
