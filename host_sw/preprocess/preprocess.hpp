// The paper's preprocessing (section 2), before encoding: a scene source (a
// NIfTI volume or a synthetic scene) is windowed to 8 bits, classified into up
// to four materials, and gradient shaded into one 8-bit intensity per voxel.
// docs/preprocessing.md documents every option and the synthetic scenes.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "host_sw/preprocess/material_spec.hpp"
#include "host_sw/common/params.hpp"
#include "host_sw/formats/nifti_io.hpp"
#include "host_sw/formats/volume.hpp"
#include "host_sw/preprocess/window.hpp"

namespace rbcvr {

struct PreprocessOptions {
  std::string labels_path;   // optional label volume on the same grid
  std::string materials;     // classification spec (docs/preprocessing.md); "" = default for the source
  double window_lo_pct = 0.5, window_hi_pct = 99.5;  // percentile window to 8 bits
  bool resample = false;     // allow (and perform) downsampling of axes over 256
  bool ignore_spacing = false;  // take the NIfTI grid as cubic voxels, whatever its pixdim (--ignore-spacing)
  int lights = 6;            // directional lights at infinity
  double ambient = 0.15;     // ambient term of the shading
  int smooth_order = 6;      // binomial smoothing before the gradient (shade.hpp kSmoothOrder; a sweep axis)
  int threads = 0;           // 0 = all cores; results do not depend on it
  InputLimits limits;        // resource budget of each input volume (--max-voxels)
};

struct Preprocessed {
  ShadedScene scene;             // what encode_rbc takes
  Volume8 windowed;              // the 8-bit input before classification (for ref and tests)
  float spacing[3] = {1, 1, 1};  // voxel size after resampling
  std::string source;            // what was loaded
  double seconds_load = 0, seconds_classify = 0, seconds_shade = 0;
  // What was done, for the log and tests.
  std::vector<MaterialDef> materials;     // as parsed (default spec if none given)
  std::string materials_spec;             // canonical spelling of `materials`
  Window window;                          // stored values mapped to 0 and 255
  std::array<int, 3> input_dims{0, 0, 0};  // before resampling
  bool resampled = false;                 // the grid was changed (isotropic and/or downsampled)
  bool made_isotropic = false;            // anisotropic pixdim resampled to cubic voxels
  std::array<double, 3> source_spacing_mm{1, 1, 1};  // pixdim in mm as read (1 with ignore_spacing)
  NiftiGeometry geometry;                 // the source's qform/sform (none for synthetic or resampled)
  double seconds_resample = 0, seconds_window = 0;
  size_t material_voxels[kMaterials] = {0, 0, 0, 0};
  size_t removed_voxels = 0;
};

// `source` is a NIfTI path or a synthetic scene "synthetic:NAME[:N]"
// (NAME = marschner-lobb | shepp-logan | spheres, N = grid size).
Preprocessed preprocess(const std::string& source, const PreprocessOptions& options);

// The --materials used when none is given, for a NIfTI source with or without labels.
inline constexpr const char* kDefaultMaterials = "head:range=40-255:surface:ramp=20";
inline constexpr const char* kDefaultMaterialsWithLabels =
    "labelled:labels=1-65535:surface,head:range=40-255:surface:ramp=20";

}  // namespace rbcvr
