// The speed-against-accuracy sweep: a scene suite (a small JSON file
// checked into tests/data/suite/) times a grid of configurations; every point
// is golden against the float ref on the same rays (PSNR/SSIM of the composed
// frame and over the pixels that get a ray) plus the raypoints, hit ratio and
// modeled frame time of the transaction-level timing model (host_sw/perf).
// docs/sweep.md describes the fields; `rbcvr sweep` writes one JSON line a point.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "host_sw/formats/image_io.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/ref/ref_renderer.hpp"
#include "host_sw/render/camera.hpp"
#include "host_sw/render/render.hpp"
#include "host_sw/backend/vu_backend.hpp"

namespace rbcvr {

// "a,b,,c" -> {"a", "b", "c"}: a comma-separated list as the sweep's flags take it.
std::vector<std::string> split_list(const std::string& s);

// One scene of the suite: a source, how it is classified, a view and a mode.
struct SceneSpec {
  std::string name;
  std::string cls = "surface";  // surface | mip | translucent (the Pareto chart's classes)
  std::string source;           // NIfTI path or synthetic:NAME[:N]
  std::string labels, materials;
  std::string view = "far";     // suite_camera()
  std::string mode = "surface"; // render mode (render.hpp)
  bool resample = false;        // box-filter axes over 256 (preprocess.hpp)
  // Analytic truth (synthetic scenes): the same field sampled `truth_scale`
  // times finer, e.g. synthetic:marschner-lobb:253 for :64 (253 = 4 * 63 + 1:
  // every coarse grid point is a fine one). "" = none. truth.hpp.
  std::string truth;
  int truth_scale = 1;
  // The view's camera with some of it replaced: "eye=X,Y,Z;target=X,Y,Z;up=X,Y,Z;fov=F",
  // any subset ("" = the view as it is; written to a record only when set).
  std::string camera;
};

// Reads a suite file: {"scenes": [{"name", "class", "source", "labels",
// "materials", "view", "mode", "resample"}, ...]}. Throws rbcvr::Error on a bad file.
std::vector<SceneSpec> load_suite(const std::string& path);
const SceneSpec& find_scene(const std::vector<SceneSpec>& suite, const std::string& name);

// far, magnified (Table 1's), walk (eye inside the volume, looking as far
// does), grazing (rays skimming the top of the volume), side (from +x),
// corner (eye on a corner of the volume looking at the centre), face and
// edge (eye on the +y face's centre, on the +y+z edge's midpoint), axis (far,
// but every ray nearly parallel to y: 2 degree field).
Camera suite_camera(const std::string& view, int nx, int ny, int nz);
// The scene's camera: its view, then its `camera` overrides; throws naming a bad one.
Camera scene_camera(const SceneSpec& s, int nx, int ny, int nz);

// One point of the grid. Every field has a flag of the same name in
// `rbcvr sweep` (point_command spells them).
struct SweepConfig {
  std::string encoder = "btc";
  int rmax = kDefaultRmax;
  double step = 0.95;
  bool cue = true;             // depth cueing 1 -> 0.35, or none (1 -> 1)
  std::string cache = "manhattan";
  int lines = kCacheLines;
  int block = 8;               // screen block edge
  std::string order = "blocks";  // ray issue order: blocks | hilbert (camera.hpp RayOrder)
  int vus = 1;
  int size = 128;              // rays per side
  int landing = -1;            // -1 = the mode's default; kLandingScaled = round(3.8 / step)
  int threshold = -1;          // -1 = the mode's default
  // The error budget: ref made to share one of golden's quantisations, so
  // the PSNR gained is that source's share of the error.
  bool ref_cue_8bit = false;
  // Study-only PROM models (golden and the VU stay at 4 offset bits and 8-bit
  // weights): ref snaps offsets to b bits / rounds weights to w bits; 0 = exact.
  // `quant_psnr` then says what that PROM alone costs (ref at b, w against
  // exact ref); `psnr` is golden against that ref (b = 4: the budget's row).
  int offset_bits = 0, weight_bits = 0;
  // Preprocessing variants (a scene is preprocessed once per variant):
  // opacity ramp width of every material (-1 = the scene's spec) and the
  // binomial smoothing order before the gradient (0 = shade.hpp's default).
  int ramp = -1, smooth = 0;
  int ambient = -1;      // ambient term of the shading in percent (-1 = the default 15)
  bool clip = false;     // rays clipped to the bounding box of non-empty data (clip.hpp)
  bool clocked = false;  // also run the clocked system model ("hls-system", if registered)
  bool rtl = false;      // also run the RTL card on its PCI bus ("rtl", if registered): the third modeled time
  bool truth = false;    // also measure golden and ref against the scene's analytic truth
};

// One axis of the sweep: its flag, JSON field and key token, its default, how
// a value is checked and applied, and how the reproducing command spells it.
// The grid is the product over the table (sweep_grid); adding an axis is one
// entry in sweep_axes(). The table's order is the grid's (first = outermost);
// key_rank / command_rank give where the axis goes in a point's key and
// command, so that results files written before the table keep their keys
// and commands.
struct SweepAxis {
  std::string flag;            // "--rmax"; `aliases` are other spellings CLI11 takes (",--landing")
  std::string aliases;
  std::string help;
  std::string default_value;   // the value text when the flag is not given
  enum Kind { kList, kSingle, kSwitch } kind = kList;  // comma list, one value, or a flag without value ("1")
  int key_rank = 0, command_rank = 0;
  // Checks one value text and applies it; throws Error naming flag and value.
  std::function<void(SweepConfig&, const std::string&)> apply;
  // The value text apply() takes back (the plan moves along an axis by it).
  std::function<std::string(const SweepConfig&)> value;
  // The point key's token ("|r3"; "" when the axis is at a default that old keys do not spell).
  std::function<std::string(const SweepConfig&)> key;
  // The reproducing command's words (" --rmax 3"; "" when not spelled).
  std::function<std::string(const SweepConfig&)> command;
  // The record's "config" field(s).
  std::function<void(const SweepConfig&, nlohmann::json&)> to_json;
  std::function<void(const nlohmann::json&, SweepConfig&)> from_json;
};
const std::vector<SweepAxis>& sweep_axes();
const SweepAxis& sweep_axis(const std::string& flag);  // throws naming the flag

// The grid in a fixed order: `values` maps an axis flag to its value text
// (a comma list for kList axes); absent flags take their default. Every value
// is checked before any point is made.
std::vector<SweepConfig> sweep_grid(const std::map<std::string, std::string>& values);

// One frame of a clocked model of the card, beside golden.
struct ModelRun {
  double ns = 0, hit_ratio = 0;
  bool same = false;  // its results equal golden's, ray for ray
};

struct PointResult {
  SceneSpec scene;
  SweepConfig config;
  std::string key, command;
  int nx = 0, ny = 0, nz = 0;
  double psnr = 0, ssim = 0;   // composed frame, golden against ref (capped at kPsnrCap)
  double psnr_rays = 0;        // over the pixels that get a ray
  uint64_t rays = 0, raypoints = 0, hits = 0, misses = 0;
  double hit_ratio = 0;
  double modeled_ns = 0, modeled_fps = 0;  // timing model, `vus` units, `cache` of `lines`
  double golden_seconds = 0;   // golden's software time for the frame (host, informative)
  double quant_psnr = 0;       // offset_bits/weight_bits: quantised ref against exact ref (else 0)
  uint64_t raypoints_unclipped = 0;  // clip: what the same frame costs without clipping
  // clocked: the clocked system model's frame; rtl: the Verilog card's, host
  // traffic on the bus included (ns 0 = not run or not registered).
  ModelRun clocked, rtl;
  // truth: PSNR of golden and of ref against the analytic truth (0 = not measured).
  double truth_psnr_golden = 0, truth_psnr_ref = 0;
  // The composed frames (not in the JSON record; `rbcvr sweep --images` writes them).
  Image8 golden_image, ref_image;
};

// The paper's landing run (4 raypoints at step 0.95) kept as a depth when the step changes.
inline constexpr int kLandingScaled = -2;
int landing_for(const SweepConfig& c);  // the L a point's frame gets (-1: the mode's)

inline constexpr double kPsnrCap = 99;  // identical frames: JSON has no infinity

// The key that identifies a point in a results file (resuming skips it).
std::string point_key(const SceneSpec& scene, const SweepConfig& c);
// The one command that reproduces the point.
std::string point_command(const std::string& suite_path, const SceneSpec& scene, const SweepConfig& c);

// A scene preprocessed once per preprocessing variant (ramp, smoothing), its
// encodings by (encoder, rmax, threshold) and its truth, made on demand.
class PreparedScene {
 public:
  PreparedScene(const SceneSpec& spec, int threads);
  explicit PreparedScene(const SceneSpec& spec, ShadedScene scene);  // a scene built in memory (tests)
  const SceneSpec& spec() const { return spec_; }
  const ShadedScene& scene(int ramp = -1, int smooth = 0, int ambient = -1);
  const RbcImage& image(const std::string& encoder, int rmax, int threshold, int ramp = -1, int smooth = 0,
                        int ambient = -1);
  const ShadedScene& truth(int ramp = -1, int smooth = 0);  // throws when the scene has none
 private:
  struct Variant {
    ShadedScene scene;
    std::map<std::string, std::unique_ptr<RbcImage>> images;
  };
  Variant& variant(int ramp, int smooth, int ambient);
  ShadedScene preprocess_source(const std::string& source, int ramp, int smooth, int ambient) const;
  SceneSpec spec_;
  int threads_ = 0;
  bool in_memory_ = false;
  std::string spec_materials_;  // canonical material spec of the default variant
  std::map<std::string, Variant> variants_;
  std::map<std::string, ShadedScene> truths_;
};

// The clocked system model and the co-simulated board run the board's cache
// only (Manhattan, kCacheLines lines): a point asking them for another throws
// naming the option and its value. run_point() checks it; a sweep checks its
// grid before any work.
void check_models(const SweepConfig& c);

// Renders the point on `backend` (golden, or any registered back end), the
// float ref on the same rays, and the timing model on the frame's trace.
PointResult run_point(PreparedScene& scene, const SweepConfig& c, VuBackend& backend, int threads = 0);

// One JSON object on one line, and back.
std::string point_json(const PointResult& r);
PointResult point_from_json(const std::string& line);
// Every record of a JSON-lines file (missing file: none); bad lines throw.
std::vector<PointResult> read_points(const std::string& path);

}  // namespace rbcvr
