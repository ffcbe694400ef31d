// Options that more than one subcommand takes, defined once so that each has
// one spelling, one help text and one range everywhere (encode, render,
// table1, cosim, sweep, ...). Ranges are CLI11 checks: a bad value is refused
// before any work, naming the option and the value.
#pragma once
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "host_sw/common/params.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/backend/vu_backend.hpp"

namespace rbcvr::cli {

inline void add_threads(CLI::App& sub, int& threads) {
  sub.add_option("--threads", threads, "host worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
}

inline void add_rmax(CLI::App& sub, int& rmax) {
  sub.add_option("--rmax", rmax, "largest skip radius of the distance coding when encoding (0..7)")
      ->check(CLI::Range(0, kMaxRmax))
      ->capture_default_str();
}

// How a NIfTI or synthetic source is classified (docs/preprocessing.md).
struct ClassifyArgs {
  std::string labels, materials;
  bool resample = false;
};
inline void add_classify(CLI::App& sub, ClassifyArgs& c) {
  sub.add_option("--labels", c.labels, "label volume on the same grid (for labels= materials)");
  sub.add_option("--materials", c.materials,
                 "classification spec, e.g. skin:range=40-255:surface,brain:labels=1-90:region "
                 "(docs/preprocessing.md)");
  sub.add_flag("--resample", c.resample, "downsample axes over 256 (box filter) instead of refusing");
}
inline void apply_classify(const ClassifyArgs& c, PreprocessOptions& po) {
  po.labels_path = c.labels;
  po.materials = c.materials;
  po.resample = c.resample;
}

// How a classified volume is shaded (docs/preprocessing.md): directional
// lights, the ambient term, the smoothing before the gradient. `rbcvr sweep`
// takes the same options as comma-separated lists.
struct ShadingArgs {
  int lights = PreprocessOptions{}.lights;
  double ambient = PreprocessOptions{}.ambient;
  int smooth = PreprocessOptions{}.smooth_order;
  bool is_default() const {
    const PreprocessOptions d;
    return lights == d.lights && ambient == d.ambient && smooth == d.smooth_order;
  }
};
inline void add_shading(CLI::App& sub, ShadingArgs& s) {
  sub.add_option("--lights", s.lights, "directional lights 0..16")->check(CLI::Range(0, 16))->capture_default_str();
  sub.add_option("--ambient", s.ambient, "ambient term of the shading, 0..1 (a back-lit surface's intensity)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub.add_option("--smooth", s.smooth, "binomial smoothing order before the gradient, even 2..14")
      ->check(CLI::Range(2, 14))
      ->capture_default_str();
}
inline void apply_shading(const ShadingArgs& s, PreprocessOptions& po) {
  po.lights = s.lights;
  po.ambient = s.ambient;
  po.smooth_order = s.smooth;
}

// The per-frame controls of the greyvalue processor; -1 = the mode's default.
inline void add_threshold(CLI::App& sub, int& threshold) {
  sub.add_option("--threshold", threshold, "threshold T (0..255)")->check(CLI::Range(0, 255));
}
inline void add_landing_run(CLI::App& sub, int& landing) {
  sub.add_option("--landing-run,--landing", landing,
                 "landing run L (0..4095, 4095 = infinite; --landing is the older spelling)")
      ->check(CLI::Range(0, kInfiniteLanding));
}

// The options of a system model (the clocked and RTL back ends, cosim): one
// spelling and one range wherever they appear.
inline void add_vus(CLI::App& sub, int& vus) {
  sub.add_option("--vus", vus, "Visualization Units of a system back end (1 or 2)")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
}
inline void add_trace(CLI::App& sub, std::string& trace_path) {
  sub.add_option("--trace", trace_path, "waveform file (FST) of a back end that writes one (rtl)");
}
inline void add_seed(CLI::App& sub, uint32_t& seed) {
  sub.add_option("--seed", seed, "seed for randomised reset and bus faults (0 = none)")->capture_default_str();
}
inline void add_card(CLI::App& sub, std::string& card) {
  sub.add_option("--card", card,
                 "the Verilog card: board (every device within its 1995 part at 30 ns, docs/board.md) or k1 "
                 "(the unpipelined study card, over budget)")
      ->check(CLI::IsMember({"board", "k1"}))
      ->capture_default_str();
}

// Which VU model runs the rays, and how it is built (BackendOptions).
struct BackendArgs {
  std::string name = "golden";
  BackendOptions options;
};
inline void add_backend(CLI::App& sub, BackendArgs& b) {
  std::string names;
  for (const auto& n : backend_names()) names += (names.empty() ? "" : ", ") + n;
  sub.add_option("--backend", b.name, "VU model: " + names)->capture_default_str();
  add_vus(sub, b.options.vus);
  sub.add_option("--memory-latency", b.options.memory_latency,
                 "clocks per element fetch of the hls unit's ideal memory (1..32)")
      ->check(CLI::Range(1, 32))
      ->capture_default_str();
  add_trace(sub, b.options.trace_path);
  add_seed(sub, b.options.seed);
  add_card(sub, b.options.card);
}

// Which encoder fills the non-empty code elements (host_sw/preprocess/
// encoders_variants.hpp); every one fills the same element the VU decodes.
// A command that sweeps takes a comma-separated list in the same option.
inline void add_encoder(CLI::App& sub, std::string& encoder) {
  sub.add_option("--encoder", encoder, "element encoder: btc (the paper's moment-preserving BTC), mse, threshold, interp, interp-search")
      ->capture_default_str();
}

}  // namespace rbcvr::cli
