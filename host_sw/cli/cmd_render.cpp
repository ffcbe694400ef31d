// rbcvr render: source -> rays -> VU backend -> per-material frames -> PNG,
// plus optional statistics, test vectors and the saved frames for compose.
// The pipeline lives in the library (render.hpp, compose.hpp, scene_source.hpp);
// this file only maps flags to it and writes the outputs.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "host_sw/render/camera.hpp"
#include "host_sw/cli/camera_path.hpp"
#include "host_sw/cli/command.hpp"
#include "host_sw/cli/options.hpp"
#include "host_sw/render/compose.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/ref/ref_compare.hpp"
#include "host_sw/render/render.hpp"
#include "host_sw/preprocess/encoders_variants.hpp"
#include "host_sw/preprocess/scene_source.hpp"
#include "host_sw/scale/split_backend.hpp"
#include "host_sw/scale/world.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/study/clip.hpp"
#include "host_sw/study/plan.hpp"

namespace rbcvr::cli {
namespace {

struct RenderArgs {
  std::string source, out_png, stats, export_dir, save_frames;
  std::string eye, target, up, properties, weights = "1,1,1,1,1", cue;
  std::string mode = "surface";
  ClassifyArgs classify;
  ShadingArgs shading;
  std::string encoder = "btc";
  BackendArgs backend;
  double fov = NAN, step = 0.95, jitter = 0;
  std::string order = "blocks", clip = "off";
  bool compare_ref = false;
  bool ignore_spacing = false;
  uint64_t max_voxels = InputLimits::kDefaultMaxVoxels;
  CLI::Option* fov_option = nullptr;  // given or not: NaN is refused, not taken as "unset"
  int threshold = -1, landing = -1, size = 256, block = 8, threads = 0, upscale = 2, rmax = kDefaultRmax, repeat = 1;
  int orbit = 0;  // > 0: that many frames around the target, -o is their directory
  std::string path;  // a camera path file (camera_path.hpp): one frame a camera, -o is their directory
};

glm::dvec3 parse_vec3(const std::string& flag, const std::string& text) {
  double v[3];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &tail) != 3)
    throw Error(flag + " '" + text + "' is not X,Y,Z");
  return {v[0], v[1], v[2]};
}

// Flags override the default camera one by one, so --eye alone moves the eye
// and keeps looking at the centre.
Camera make_camera(const RenderArgs& a, const RbcImage& img) {
  Camera cam = default_camera(img.nx, img.ny, img.nz);
  if (!a.eye.empty()) cam.eye = parse_vec3("--eye", a.eye);
  if (!a.target.empty()) cam.target = parse_vec3("--target", a.target);
  if (!a.up.empty()) cam.up = parse_vec3("--up", a.up);
  if (a.fov_option && a.fov_option->count()) cam.fov_deg = a.fov;
  validate_camera(cam);
  return cam;
}

RenderRequest make_request(const RenderArgs& a, const RbcImage& img) {
  RenderRequest req;
  req.camera = make_camera(a, img);
  req.rays.width = req.rays.height = a.size;
  req.rays.step = a.step;
  req.rays.block = a.block;
  req.rays.order = parse_ray_order(a.order);
  req.rays.jitter = a.jitter;
  if (!a.cue.empty()) {
    double n, f;
    char tail = 0;
    if (std::sscanf(a.cue.c_str(), "%lf,%lf%c", &n, &f, &tail) != 2)
      throw Error("--depth-cue '" + a.cue + "' is not NEAR,FAR");
    req.rays.cue_near = n;
    req.rays.cue_far = f;
  }
  validate_settings(req.rays);
  req.controls = mode_defaults(parse_mode(a.mode));
  if (a.threshold >= 0) req.controls.threshold = uint8_t(a.threshold);
  if (a.landing >= 0) req.controls.landing_run = uint16_t(a.landing);
  if (!a.properties.empty()) parse_materials(a.properties, req.controls.materials);
  return req;
}

// frame.json must name an .rbc that resolves: the input itself, or the
// encoded image written beside the vectors.
void export_vectors(const std::string& dir, const LoadedScene& scene, const RenderOutput& out) {
  TestVectors tv;
  make_dirs(dir);
  if (scene.from_rbc) {
    tv.rbc_path = std::filesystem::absolute(scene.source).lexically_normal().string();
  } else {
    tv.rbc_path = "scene.rbc";
    write_rbc(dir + "/scene.rbc", scene.image);
  }
  tv.frame = out.rays.frame;
  tv.rays = out.rays.rays;
  tv.results = out.results;
  write_vectors(dir, tv);
}

// --orbit N: frame k of N in DIR/frame_%04d.png.
std::string orbit_frame_path(const std::string& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", k);
  return (std::filesystem::path(dir) / name).string();
}

// The eye of orbit frame k of n: the given eye turned about the up axis through
// the target by k/n of a turn, so distance and height above the target stay.
Camera orbit_camera(const Camera& c, int k, int n) {
  if (k % n == 0) return c;  // frame 0 is exactly the camera asked for, not a rounding of it
  const double angle = 2 * M_PI * k / n;
  const glm::dvec3 axis = glm::normalize(c.up), v = c.eye - c.target;
  // Rodrigues' rotation of v about the unit axis.
  const glm::dvec3 r = v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
                       axis * glm::dot(axis, v) * (1 - std::cos(angle));
  Camera out = c;
  out.eye = c.target + r;
  validate_camera(out);
  return out;
}

// The files a run writes, so each can be checked against the inputs before any work.
std::vector<std::string> output_paths(const RenderArgs& a, int sequence_frames) {
  if (sequence_frames > 0) {
    std::vector<std::string> out;
    for (int k = 0; k < sequence_frames; ++k) out.push_back(orbit_frame_path(a.out_png, k));
    return out;
  }
  std::vector<std::string> out{a.out_png};
  if (a.compare_ref) {
    out.push_back(diff_png_path(a.out_png));
    out.push_back(ref_png_path(a.out_png));
  }
  if (!a.save_frames.empty()) out.push_back(a.save_frames);
  if (!a.stats.empty()) out.push_back(a.stats);
  if (!a.export_dir.empty())
    for (const char* f : {"/frame.json", "/rays.bin", "/results.bin", "/scene.rbc"}) out.push_back(a.export_dir + f);
  return out;
}

// The --stats record; with --compare-ref it also holds golden against ref at
// frame resolution, the numbers render prints (rbcvr view shows them beside
// its own, which are of the magnified PNGs).
std::string render_stats(const RenderOutput& out, const std::string& backend, const RenderTiming& timing,
                         const RefComparison* cmp) {
  std::string text = stats_json(out, backend, &timing);
  if (!cmp) return text;
  nlohmann::json j = nlohmann::json::parse(text);
  nlohmann::json metrics = nlohmann::json::object();
  for (const RefMetric& m : cmp->metrics)
    metrics[m.frame] = {{"psnr", std::isfinite(m.psnr) ? nlohmann::json(m.psnr) : nlohmann::json("inf")},
                        {"ssim", m.ssim}};
  j["compare_ref"] = {{"width", cmp->golden_image.width}, {"height", cmp->golden_image.height}, {"metrics", metrics}};
  return j.dump(1) + "\n";
}

int run_render(const RenderArgs& a) {
  if (a.orbit > 0 && !a.path.empty())
    throw Error("--orbit " + std::to_string(a.orbit) + " and --path " + a.path + ": give one of them");
  const std::string sequence = a.orbit > 0 ? "--orbit " + std::to_string(a.orbit) : "--path " + a.path;
  if ((a.orbit > 0 || !a.path.empty()) && (a.compare_ref || !a.save_frames.empty() || !a.stats.empty() ||
                                          !a.export_dir.empty() || a.repeat > 1))
    throw Error(sequence + " writes only the frames: --compare-ref, --save-frames, "
                "--stats, --export-vectors and --repeat are for one frame");
  // The path's syntax is checked before any work; its cameras once the scene's size is known.
  const std::vector<PathEntry> path_entries = a.path.empty() ? std::vector<PathEntry>{} : read_camera_path(a.path);
  const int sequence_frames = a.orbit > 0 ? a.orbit : int(path_entries.size());
  // Every output goes to a temporary, renamed when the whole run succeeded.
  OutputTransaction outputs({a.source, a.classify.labels, a.path});
  {
    std::vector<std::string> seen;
    for (const std::string& p : output_paths(a, sequence_frames)) {
      check_output_path(p);
      for (const std::string& q : seen)
        if (std::filesystem::weakly_canonical(std::filesystem::absolute(p)) ==
            std::filesystem::weakly_canonical(std::filesystem::absolute(q)))
          throw Error(p + ": is named as two outputs of this run");
      seen.push_back(p);
    }
  }
  SceneSourceOptions so;
  so.preprocess.limits.max_voxels = a.max_voxels;
  so.rmax = a.rmax;
  apply_classify(a.classify, so.preprocess);
  apply_shading(a.shading, so.preprocess);
  so.preprocess.threads = a.threads;
  so.preprocess.ignore_spacing = a.ignore_spacing;
  so.encode.encoder = parse_encoder(a.encoder);
  so.encode.threshold = a.threshold >= 0 ? a.threshold : kSurfaceThreshold;
  ComposeOptions co;
  co.weights = parse_weights(a.weights);  // bad flags fail before the long work
  co.upscale = a.upscale;
  if (a.compare_ref && is_rbc_path(a.source))
    throw Error("--compare-ref: " + a.source + " is an .rbc; the float reference needs the uncompressed scene "
                "(give the NIfTI volume or synthetic:NAME)");
  if (is_rbc_path(a.source) && (!a.classify.labels.empty() || !a.classify.materials.empty() || a.classify.resample ||
                                !a.shading.is_default() || a.encoder != "btc" || a.ignore_spacing))
    throw Error(a.source + " is already encoded: --labels, --materials, --resample, --ignore-spacing, --lights, "
                "--ambient, --smooth and --encoder make one from a NIfTI source (the material properties P[0..3] are "
                "--properties)");
  const LoadedScene scene = load_scene(a.source, so);
  RenderRequest req = make_request(a, scene.image);
  if (req.controls.threshold > 0 && scene.preprocessed)
    if (const std::string w = ambient_floor_warning(a.shading.ambient, req.controls.threshold); !w.empty())
      std::fprintf(stderr, "rbcvr: warning: render: %s\n", w.c_str());
  if (a.clip == "on") {
    // Rays clipped to the bounding box of the non-empty voxels: the same frame, fewer raypoints.
    if (!scene.preprocessed) throw Error("--clip on: " + a.source + " is an .rbc; the data's box needs the uncompressed scene");
    const DataBox box = data_box(scene.preprocessed->scene.intensity);
    req.before_run = [box](FrameRays& fr) { fr.rays = clip_rays(fr.rays, box); };
  }
  BackendOptions bo = a.backend.options;
  bo.threads = a.threads;
  // Under mpirun the frame's screen blocks are split over the ranks and
  // gathered on rank 0, which alone writes the outputs (docs/scale.md).
  bo.trace_path = scale::rank_path(bo.trace_path);
  auto backend = scale::split_over_ranks(make_backend(a.backend.name, bo), req.rays.block);
  RenderOutput out;
  if (sequence_frames > 0) {
    std::vector<Camera> cameras;
    if (a.orbit > 0)
      for (int k = 0; k < a.orbit; ++k) cameras.push_back(orbit_camera(req.camera, k, a.orbit));
    else
      cameras = resolve_camera_path(a.path, path_entries, req.camera);  // before the directory is made
    // Only rank 0 writes (under mpirun every rank runs the loop, each frame's blocks split).
    if (scale::is_root()) make_dirs(a.out_png);
    for (size_t k = 0; k < cameras.size(); ++k) {
      RenderRequest rk = req;
      rk.camera = cameras[k];
      render_timed(scene.image, rk, *backend, 1, out);
      if (scale::is_root()) write_png(orbit_frame_path(a.out_png, int(k)), compose(out.frames, co));
    }
    if (!scale::is_root()) return 0;
    outputs.commit();
    std::printf("rendered %zu %s frames -> %s\n", cameras.size(), a.orbit > 0 ? "orbit" : "path",
                orbit_frame_path(a.out_png, 0).c_str());
    return 0;
  }
  const RenderTiming timing = render_timed(scene.image, req, *backend, a.repeat, out);
  if (!scale::is_root()) return 0;
  const Image8 screen = compose(out.frames, co);
  RefComparison cmp;
  if (a.compare_ref) {
    if (!scene.preprocessed) throw Error("--compare-ref: no uncompressed scene for " + a.source);
    cmp = compare_with_ref(scene.preprocessed->scene, out, co, a.threads);
  }
  // Every output is complete in memory before the first is written.
  write_png(a.out_png, screen);
  if (a.compare_ref) {
    write_png(diff_png_path(a.out_png), upscale_bilinear(cmp.diff, co.upscale));
    write_png(ref_png_path(a.out_png), upscale_bilinear(cmp.ref_image, co.upscale));
  }
  if (!a.save_frames.empty()) write_frames(a.save_frames, out.frames);
  if (!a.stats.empty()) write_file_atomic(a.stats, render_stats(out, backend->name(), timing, a.compare_ref ? &cmp : nullptr));
  if (!a.export_dir.empty()) export_vectors(a.export_dir, scene, out);
  outputs.commit();
  // The first frame of a process is cold (fresh memory, caches, the thread
  // pool starting); --repeat reports the median of the warm frames after it.
  const double vu = timing.median_vu, setup = timing.median_setup;
  const std::string which = a.repeat > 1 ? "median of " + std::to_string(a.repeat - 1) + " warm frames"
                                         : "one cold frame; --repeat N for warm ones";
  std::printf("rendered %zu rays, %u raypoints in %.2f ms (%.0f Mraypoints/s), setup %.2f ms (%s) -> %s\n",
              out.rays.rays.size(), out.totals.visited, vu * 1e3, vu > 0 ? out.totals.visited / vu / 1e6 : 0.0,
              setup * 1e3, which.c_str(), a.out_png.c_str());
  if (out.run.clocked)
    std::printf("modeled %s: %llu clocks = %.2f ms at 33 MHz, %llu fetches, hit ratio %.1f%%, %llu bus cycles\n",
                backend->name().c_str(), static_cast<unsigned long long>(out.run.clocks), out.run.ns() * 1e-6,
                static_cast<unsigned long long>(out.run.fetches), 100.0 * out.run.hit_ratio(),
                static_cast<unsigned long long>(out.run.bus_cycles));
  if (a.compare_ref)
    std::printf("%sreference   -> %s\ndifference x%d -> %s\n", format_ref_comparison(cmp).c_str(),
                ref_png_path(a.out_png).c_str(), kDiffGain, diff_png_path(a.out_png).c_str());
  return 0;
}

const Registration reg(
    "render", "Render a scene (.rbc, .nii.gz or synthetic:NAME[:N]) with a VU backend to a PNG",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<RenderArgs>();
      sub.add_option("source", a->source, "IN.rbc | IN.nii.gz | synthetic:NAME[:N]")->required();
      sub.add_option("-o,--output", a->out_png, "output PNG")->required();
      sub.add_option("--eye", a->eye, "eye position X,Y,Z in voxel coordinates");
      sub.add_option("--target", a->target, "point looked at, X,Y,Z");
      sub.add_option("--up", a->up, "up direction X,Y,Z");
      a->fov_option = sub.add_option("--fov", a->fov, "vertical field of view in degrees (default 30)");
      sub.add_option("--mode", a->mode, "surface | mip | translucent")->capture_default_str();
      add_threshold(sub, a->threshold);
      add_landing_run(sub, a->landing);
      sub.add_option("--properties", a->properties,
                     "material properties P[0..3], e.g. opaque,translucent,invalid,invalid (default: the mode's)");
      sub.add_option("--size", a->size, "rays per side")->capture_default_str();
      sub.add_option("--step", a->step, "raypoint distance in grid units")->capture_default_str();
      sub.add_option("--block", a->block, "square screen block edge, in rays")->capture_default_str();
      sub.add_option("--order", a->order, "ray issue order: blocks (square screen blocks of --block) or hilbert")
          ->capture_default_str();
      sub.add_option("--clip", a->clip, "rays clipped to the bounding box of the non-empty data: on or off")
          ->check(CLI::IsMember({"on", "off"}))
          ->capture_default_str();
      sub.add_option("--jitter", a->jitter, "per-pixel dither of the sample grid's phase, 0..1 of a step")
          ->capture_default_str();
      sub.add_option("--depth-cue", a->cue, "cue factors NEAR,FAR at the nearest and farthest point (default 1,0.35)");
      add_backend(sub, a->backend);
      add_threads(sub, a->threads);
      sub.add_option("--weights", a->weights, "blend WO,W0,W1,W2,W3 (opaque register, accumulators 0..3)")
          ->capture_default_str();
      sub.add_option("--upscale", a->upscale, "bilinear magnification of the frame")->capture_default_str();
      sub.add_option("--stats", a->stats, "write statistics JSON");
      sub.add_option("--repeat", a->repeat,
                     "render N frames and report the median time of the warm ones after the first")
          ->check(CLI::Range(1, 1000))
          ->capture_default_str();
      sub.add_option("--export-vectors", a->export_dir, "write frame.json, rays.bin, results.bin to DIR");
      sub.add_option("--save-frames", a->save_frames, "save the per-material frames for rbcvr compose");
      sub.add_option("--orbit", a->orbit,
                     "render N frames on a circle about the up axis through the target (the eye's distance and "
                     "height kept); -o is then a directory of frame_0000.png ...")
          ->check(CLI::Range(1, 3600));
      sub.add_option("--path", a->path,
                     "render one frame per camera of FILE (a line: eye target up fov, each X,Y,Z or DEG, or - for "
                     "the render's own; docs/rendering.md); -o is then a directory of frame_0000.png ...");
      add_rmax(sub, a->rmax);
      add_classify(sub, a->classify);
      add_shading(sub, a->shading);
      add_encoder(sub, a->encoder);
      sub.add_flag("--ignore-spacing", a->ignore_spacing,
                   "take the NIfTI grid as cubic voxels whatever its pixdim (default: anisotropic voxels are "
                   "resampled to isotropic ones, docs/preprocessing.md)");
      sub.add_option("--max-voxels", a->max_voxels, "input budget: voxels of one input volume, checked from its header")
          ->check(CLI::Range(uint64_t(1), uint64_t(1) << 36))
          ->capture_default_str();
      sub.add_flag("--compare-ref", a->compare_ref,
                   "also render the float reference; print PSNR/SSIM, write NAME.diff.png (docs/accuracy.md)");
      return [a] { return run_render(*a); };
    });

}  // namespace
}  // namespace rbcvr::cli
