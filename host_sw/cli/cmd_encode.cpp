// rbcvr encode: preprocess a volume (or take an already shaded pair), encode
// it with Redundant Block Compression and distance coding, write the .rbc.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "host_sw/cli/command.hpp"
#include "host_sw/cli/options.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/preprocess/encoders_variants.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/nifti_io.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/study/plan.hpp"

namespace rbcvr::cli {

namespace {

struct EncodeArgs {
  std::string input, shaded, tags, export_dir, output;
  std::string encoder = "btc";
  ClassifyArgs classify;
  int rmax = kDefaultRmax;
  std::vector<double> window{0.5, 99.5};
  ShadingArgs shading;
  int threads = 0;
  uint64_t max_voxels = InputLimits::kDefaultMaxVoxels;
  bool ignore_spacing = false;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// An already shaded pair: DIR (holding shaded.nii.gz and materials.nii.gz), or
// a shaded file with --tags.
ShadedScene load_shaded(const EncodeArgs& a, NiftiGeometry& s_geometry) {
  std::string shaded = a.shaded, tags = a.tags;
  if (std::filesystem::is_directory(shaded)) {
    if (!tags.empty()) throw Error("--tags: not allowed when --shaded names a directory (" + shaded + ")");
    tags = shaded + "/materials.nii.gz";
    shaded = shaded + "/shaded.nii.gz";
  } else if (tags.empty()) {
    throw Error("--shaded " + shaded + ": a shaded file needs --tags MATERIALS.nii.gz (or give a directory)");
  }
  ShadedScene s;
  const InputLimits limits{a.max_voxels};
  s.intensity = read_nifti_u8(shaded, limits, &s_geometry);
  s.material = read_nifti_u8(tags, limits);
  if (s.material.nx != s.intensity.nx || s.material.ny != s.intensity.ny || s.material.nz != s.intensity.nz)
    throw Error(tags + ": grid " + std::to_string(s.material.nx) + "x" + std::to_string(s.material.ny) + "x" +
                std::to_string(s.material.nz) + " does not match " + shaded);
  for (size_t i = 0; i < s.material.data.size(); ++i)
    if (s.material.data[i] >= kMaterials)
      throw Error(tags + ": voxel " + std::to_string(i) + " tag " + std::to_string(s.material.data[i]) +
                  " out of range 0.." + std::to_string(kMaterials - 1));
  return s;
}

int run_encode(const EncodeArgs& a) {
  const auto t_start = std::chrono::steady_clock::now();
  // Everything the user typed is checked before any work or output.
  if (a.input.empty() == a.shaded.empty())
    throw Error("give either an input volume (IN.nii.gz or synthetic:NAME[:N]) or --shaded, not both or neither");
  if (!a.shaded.empty() && (!a.classify.labels.empty() || !a.classify.materials.empty() || a.classify.resample ||
                            !a.shading.is_default() || a.ignore_spacing))
    throw Error("--shaded: the pair is already classified and shaded; --labels, --materials, --resample, "
                "--ignore-spacing, --lights, --ambient and --smooth do not apply");
  if (a.window.size() != 2) throw Error("--window needs two percentiles LO HI");
  if (a.output.size() < 4 || a.output.compare(a.output.size() - 4, 4, ".rbc") != 0)
    throw Error("-o " + a.output + ": output must end in .rbc");
  // Every output is written to a temporary and renamed only when the whole
  // run has succeeded; none may name an input.
  std::vector<std::string> inputs{a.input, a.classify.labels, a.shaded, a.tags};
  if (!a.shaded.empty() && std::filesystem::is_directory(a.shaded)) {
    inputs.push_back(a.shaded + "/shaded.nii.gz");
    inputs.push_back(a.shaded + "/materials.nii.gz");
  }
  OutputTransaction outputs(inputs);
  check_output_path(a.output);
  if (!a.export_dir.empty()) {
    check_output_path(a.export_dir + "/shaded.nii.gz");
    check_output_path(a.export_dir + "/materials.nii.gz");
  }

  EncodeOptions eo;
  eo.encoder = parse_encoder(a.encoder);  // a bad name fails before the long work
  // The frame render makes of this image in surface mode thresholds at eo.threshold.
  if (a.shaded.empty())
    if (const std::string w = ambient_floor_warning(a.shading.ambient, eo.threshold); !w.empty())
      std::fprintf(stderr, "rbcvr: warning: encode: %s\n", w.c_str());
  ShadedScene scene;
  Preprocessed pre;
  NiftiGeometry geometry;  // the source's, so exported volumes overlay it
  const bool from_volume = a.shaded.empty();
  auto t0 = std::chrono::steady_clock::now();
  double seconds_load = 0;
  if (from_volume) {
    PreprocessOptions po;
    apply_classify(a.classify, po);
    apply_shading(a.shading, po);
    po.window_lo_pct = a.window[0];
    po.window_hi_pct = a.window[1];
    po.threads = a.threads;
    po.limits.max_voxels = a.max_voxels;
    po.ignore_spacing = a.ignore_spacing;
    pre = preprocess(a.input, po);
    scene = std::move(pre.scene);
    geometry = pre.geometry;
  } else {
    scene = load_shaded(a, geometry);
    seconds_load = seconds_since(t0);
  }

  EncodeStats st;
  const RbcImage img = encode_rbc(scene, a.rmax, eo, &st);

  t0 = std::chrono::steady_clock::now();
  if (!a.export_dir.empty()) {
    make_dirs(a.export_dir);
    const float* sp = pre.spacing;
    write_nifti_u8(a.export_dir + "/shaded.nii.gz", scene.intensity, sp[0], sp[1], sp[2], &geometry);
    write_nifti_u8(a.export_dir + "/materials.nii.gz", scene.material, sp[0], sp[1], sp[2], &geometry);
  }
  write_rbc(a.output, img);
  outputs.commit();
  const double seconds_write = seconds_since(t0);

  if (st.elements > 0 && st.empty_elements == st.elements)
    std::fprintf(stderr, "rbcvr: warning: %s: every element is empty (nothing was classified as a material: "
                 "a constant, zero, NaN or Inf volume, or a window/materials that select nothing)\n",
                 from_volume ? a.input.c_str() : a.shaded.c_str());
  // The log: what was done, so a run can be judged without opening the file.
  const auto& d = pre.input_dims;
  if (from_volume) {
    std::printf("source      %s (%dx%dx%d)\n", a.input.c_str(), d[0], d[1], d[2]);
    if (pre.made_isotropic)
      std::printf("spacing     %.4g x %.4g x %.4g mm made isotropic (--ignore-spacing keeps the grid)\n",
                  pre.source_spacing_mm[0], pre.source_spacing_mm[1], pre.source_spacing_mm[2]);
    if (pre.resampled)
      std::printf("resampled   %s to %dx%dx%d, spacing %.3g x %.3g x %.3g\n",
                  pre.made_isotropic ? "box filter / linear" : "box filter", img.nx, img.ny, img.nz,
                  pre.spacing[0], pre.spacing[1], pre.spacing[2]);
    std::printf("window      %g..%g -> 0..255 (percentiles %g, %g)\n", pre.window.lo, pre.window.hi,
                a.window[0], a.window[1]);
    std::printf("materials   %s\n", pre.materials_spec.c_str());
    for (size_t t = 0; t < pre.materials.size(); ++t)
      std::printf("  tag %zu     %-12s %zu voxels\n", t, pre.materials[t].name.c_str(), pre.material_voxels[t]);
    std::printf("  removed   %zu voxels\n", pre.removed_voxels);
  } else {
    std::printf("source      shaded pair %s\n", a.shaded.c_str());
  }
  std::printf("dimensions  %dx%dx%d, address bits %d,%d,%d, rmax %d\n", img.nx, img.ny, img.nz, img.map.bx,
              img.map.by, img.map.bz, a.rmax);
  std::printf("elements    %zu, empty %zu (%.1f%%)\n", st.elements, st.empty_elements,
              st.elements ? 100.0 * double(st.empty_elements) / double(st.elements) : 0.0);
  std::printf("memory      %zu bytes image (%zu slots), file %s\n", img.bytes(), img.slots.size(), a.output.c_str());
  if (!a.export_dir.empty()) std::printf("exported    %s/shaded.nii.gz, %s/materials.nii.gz\n", a.export_dir.c_str(), a.export_dir.c_str());
  std::printf("time [s]    load %.3f", from_volume ? pre.seconds_load : seconds_load);
  if (from_volume)
    std::printf(", resample %.3f, window %.3f, classify %.3f, shade %.3f", pre.seconds_resample,
                pre.seconds_window, pre.seconds_classify, pre.seconds_shade);
  std::printf(", encode %.3f, distance %.3f, write %.3f, total %.3f\n", st.seconds_encode, st.seconds_distance,
              seconds_write, seconds_since(t_start));
  return 0;
}

const Registration reg{
    "encode", "Preprocess a volume (window, classify, shade) and write its RBC memory image (.rbc)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<EncodeArgs>();
      sub.add_option("input", a->input, "NIfTI volume (.nii, .nii.gz) or synthetic:NAME[:N]");
      sub.add_option("-o,--output", a->output, "output .rbc file")->required();
      add_classify(sub, a->classify);
      add_rmax(sub, a->rmax);
      add_encoder(sub, a->encoder);
      sub.add_option("--export-shaded", a->export_dir, "also write DIR/shaded.nii.gz and DIR/materials.nii.gz");
      sub.add_option("--shaded", a->shaded, "encode an already shaded pair: DIR or shaded.nii.gz (with --tags)");
      sub.add_option("--tags", a->tags, "material tags 0..3 for --shaded FILE");
      sub.add_option("--window", a->window, "percentiles mapped to 0 and 255")->expected(2)->capture_default_str();
      add_shading(sub, a->shading);
      add_threads(sub, a->threads);
      sub.add_flag("--ignore-spacing", a->ignore_spacing,
                   "take the NIfTI grid as cubic voxels whatever its pixdim (default: anisotropic voxels are "
                   "resampled to isotropic ones, docs/preprocessing.md)");
      sub.add_option("--max-voxels", a->max_voxels, "input budget: voxels of one input volume, checked from its header")
          ->check(CLI::Range(uint64_t(1), uint64_t(1) << 36))
          ->capture_default_str();
      return [a] { return run_encode(*a); };
    }};

}  // namespace

}  // namespace rbcvr::cli
