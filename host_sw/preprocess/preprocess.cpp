#include "host_sw/preprocess/preprocess.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "host_sw/preprocess/classify.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/formats/nifti_io.hpp"
#include "host_sw/preprocess/resample.hpp"
#include "host_sw/preprocess/shade.hpp"
#include "host_sw/preprocess/synthetic.hpp"

namespace rbcvr {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string dims_text(int x, int y, int z) {
  return std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z);
}

// Label values must be integers the classification tables can index.
std::vector<uint16_t> to_labels(const std::vector<float>& values, const std::string& what) {
  std::vector<uint16_t> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const float f = values[i];
    if (!(f >= 0 && f <= float(kMaxLabelValue)) || f != std::floor(f))
      throw Error(what + ": voxel " + std::to_string(i) + " value " + std::to_string(f) +
                  " is not an integer label in 0.." + std::to_string(kMaxLabelValue));
    out[i] = uint16_t(f);
  }
  return out;
}

}  // namespace

Preprocessed preprocess(const std::string& source, const PreprocessOptions& opt) {
  Preprocessed p;
  p.source = source;
  // Options are checked before any work, so a typo fails at once.
  ShadingOptions sh;
  sh.lights = opt.lights;
  sh.ambient = opt.ambient;
  sh.smooth_order = opt.smooth_order;
  sh.threads = opt.threads;
  (void)light_directions(sh);
  if (!(opt.window_lo_pct >= 0 && opt.window_hi_pct <= 100 && opt.window_lo_pct < opt.window_hi_pct))
    throw Error("window percentiles " + std::to_string(opt.window_lo_pct) + ", " +
                std::to_string(opt.window_hi_pct) + " must satisfy 0 <= lo < hi <= 100");
  if (!opt.materials.empty()) p.materials = parse_material_spec(opt.materials);

  auto t0 = std::chrono::steady_clock::now();
  std::vector<float> label_values;  // on the final grid
  std::string default_spec;
  if (is_synthetic_source(source)) {
    SyntheticScene s = make_synthetic(source);
    p.input_dims = {s.n, s.n, s.n};
    p.windowed = std::move(s.volume);  // defined in 8 bits: the window is the identity
    p.window = {0, 255};
    label_values = std::move(s.labels);
    default_spec = s.default_materials;
    p.seconds_load = seconds_since(t0);
  } else {
    RawVolume raw = read_nifti(source, opt.resample, opt.limits);
    p.geometry = raw.geometry;
    p.input_dims = {raw.nx, raw.ny, raw.nz};
    p.seconds_load = seconds_since(t0);
    if (!opt.labels_path.empty()) {
      t0 = std::chrono::steady_clock::now();
      RawVolume lab = read_nifti(opt.labels_path, opt.resample, opt.limits);
      if (lab.nx != raw.nx || lab.ny != raw.ny || lab.nz != raw.nz)
        throw Error(opt.labels_path + ": label grid " + dims_text(lab.nx, lab.ny, lab.nz) +
                    " does not match volume " + source + " grid " + dims_text(raw.nx, raw.ny, raw.nz));
      label_values = std::move(lab.data);
      p.seconds_load += seconds_since(t0);
    }
    // The VU and the RBC format address a cubic grid; anisotropic voxels are
    // made cubic here, so every model renders the same grid unchanged.
    std::array<int, 3> grid = p.input_dims;
    if (!opt.ignore_spacing) {
      p.source_spacing_mm = voxel_spacing_mm(raw, source);
      grid = isotropic_dims(p.input_dims, p.source_spacing_mm);
      p.made_isotropic = grid != p.input_dims;
      if (p.made_isotropic && !opt.resample)
        for (int a = 0; a < 3; ++a)
          if (grid[size_t(a)] > kMaxAxis) {
            char sp[96];
            std::snprintf(sp, sizeof sp, "%g x %g x %g mm", p.source_spacing_mm[0], p.source_spacing_mm[1],
                          p.source_spacing_mm[2]);
            throw Error(source + ": voxel spacing " + sp + " made isotropic gives " + "xyz"[a] + " " +
                        std::to_string(grid[size_t(a)]) + " voxels (grid " + dims_text(grid[0], grid[1], grid[2]) +
                        "), over the accelerator's " + std::to_string(kMaxAxis) +
                        " per axis; give --resample to downsample it to fit, or --ignore-spacing");
          }
    }
    const auto fitted = fitted_dims(grid, kMaxAxis);
    if (fitted != p.input_dims) {  // anisotropic, or --resample (read_nifti refuses large axes otherwise)
      t0 = std::chrono::steady_clock::now();
      if (!label_values.empty()) label_values = nearest_resample(label_values, p.input_dims, fitted);
      raw = resample_volume(raw, fitted, opt.threads);
      p.resampled = true;
      p.geometry = {};  // the source's affine no longer describes this grid
      p.seconds_resample = seconds_since(t0);
    }
    check_dimensions(raw.nx, raw.ny, raw.nz, source.c_str());
    p.spacing[0] = raw.dx;
    p.spacing[1] = raw.dy;
    p.spacing[2] = raw.dz;
    t0 = std::chrono::steady_clock::now();
    p.window = percentile_window(raw.data, opt.window_lo_pct, opt.window_hi_pct);
    p.windowed = apply_window(raw, p.window, opt.threads);
    p.seconds_window = seconds_since(t0);
    default_spec = label_values.empty() ? kDefaultMaterials : kDefaultMaterialsWithLabels;
  }
  if (is_synthetic_source(source) && !opt.labels_path.empty()) {
    RawVolume lab = read_nifti(opt.labels_path, false, opt.limits);
    if (lab.nx != p.windowed.nx || lab.ny != p.windowed.ny || lab.nz != p.windowed.nz)
      throw Error(opt.labels_path + ": label grid " + dims_text(lab.nx, lab.ny, lab.nz) +
                  " does not match " + source + " grid " +
                  dims_text(p.windowed.nx, p.windowed.ny, p.windowed.nz));
    label_values = std::move(lab.data);
  }
  if (p.materials.empty()) p.materials = parse_material_spec(default_spec);
  p.materials_spec = format_material_spec(p.materials);

  t0 = std::chrono::steady_clock::now();
  std::vector<uint16_t> labels;
  if (!label_values.empty())
    labels = to_labels(label_values, opt.labels_path.empty() ? source + " labels" : opt.labels_path);
  const Classification c = classify(p.windowed, labels.empty() ? nullptr : &labels, p.materials, opt.threads);
  for (int t = 0; t < kMaterials; ++t) p.material_voxels[t] = c.counts[t];
  p.removed_voxels = c.removed;
  p.seconds_classify = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  p.scene = shade(c, p.materials, sh);
  p.seconds_shade = seconds_since(t0);
  return p;
}

}  // namespace rbcvr
