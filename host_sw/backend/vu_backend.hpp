// One door for every model of the Visualization Unit (golden, hls, the clocked
// system model, rtl): the same frame and rays go in, the same RayResults must
// come out, and a clocked back end also says what the frame cost in clocks,
// cache hits and bus cycles. Back ends register themselves by name
// (register_backend); the CLI and the tests pick them with make_backend().
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/formats/vu_types.hpp"

namespace rbcvr {

// Everything a VU can see of the world during a frame.
struct FrameSetup {
  const RbcImage* image = nullptr;     // host memory image
  const uint8_t* weights = nullptr;    // weight PROM, kWeightTableSize entries
  FrameParams frame;
};

// How a back end is built. Each back end reads the fields that mean something
// to it and ignores the rest (golden: threads; hls: threads, memory_latency;
// the system models: vus, seed, trace_path, card; the RTL card: the bus and
// host fields too).
// Clocks a timeline bucket holds unless told: the figure 14a frame's
// 9-12 M clocks in about 2,500 buckets.
inline constexpr uint64_t kDefaultTimelineBucket = 4096;

struct BackendOptions {
  int threads = 0;             // host worker threads, 0 = all cores (results never depend on it)
  int vus = 2;                 // Visualization Units of a system back end: 1 or 2
  int memory_latency = 2;      // clocks from an accepted request to its element (ideal memory), 1..32
  std::string trace_path;      // waveform or trace file to write ("" = none)
  uint32_t seed = 0;           // randomised reset values and bus faults (0 = none)
  std::string card = "board";  // the rtl back end's Verilog card: "board" (docs/board.md) or "k1" (the study card)
  // The RTL card's bus and host (sim/rtl/rtl_system.hpp RtlSystemOptions):
  bool faults = false;         // random PCI wait states, disconnects, Retry, GNT# removal (seeded by seed)
  bool poll = false;           // the host polls STATUS instead of waiting for the card's INTA#
  int host_latency_timer = 0;  // the host CPU's PCI latency timer in clocks (0: 255, or 16 with faults)
  bool hit_under_miss = false;  // the k1 card's cache controller serves hits during a fill
  bool fill_queue = false;      // the board's cache device queues a second fill (16-bit tags)
  std::string timeline_path;    // the rtl back end: the frame over time as rbcvr-timeline-1 JSON ("" = none)
  uint64_t timeline_bucket = 0;  // ... its bucket in clocks (0: kDefaultTimelineBucket)
  // Called now and then during a long run: clocks so far, rays back, rays in all.
  std::function<void(uint64_t clocks, size_t rays_done, size_t rays_total)> progress;
};

// What a run cost, where the back end models it (clocked == false: only the
// rays' results are meaningful, as for golden).
struct RunStats {
  bool clocked = false;
  uint64_t clocks = 0;         // 33 MHz clocks from the first register write to the last result
  uint64_t fetches = 0;        // element requests the units made
  uint64_t hits = 0, misses = 0;
  uint64_t bus_cycles = 0;     // PCI clocks the bus carried a transfer
  uint64_t raypoints = 0;      // raypoints the units visited, where the back end counts them
  // What else the model measures, by name, in the order it reports them (the
  // RTL card: bus clocks by kind, fill waits, VU idle clocks, bus faults).
  std::vector<std::pair<std::string, uint64_t>> counters;
  // The stats of a clocked card model: every such back end reports these five.
  static RunStats of_card(uint64_t clocks, uint64_t fetches, uint64_t hits, uint64_t misses, uint64_t bus_cycles) {
    RunStats st;
    st.clocked = true;
    st.clocks = clocks;
    st.fetches = fetches;
    st.hits = hits;
    st.misses = misses;
    st.bus_cycles = bus_cycles;
    return st;
  }
  double ns() const { return double(clocks) * kPciClockNs; }
  double hit_ratio() const { return hits + misses ? double(hits) / double(hits + misses) : 0.0; }
  uint64_t counter(const std::string& name) const {  // 0 when the model has no such counter
    for (const auto& [n, v] : counters)
      if (n == name) return v;
    return 0;
  }
};

class VuBackend {
 public:
  virtual ~VuBackend() = default;
  virtual std::string name() const = 0;
  // Runs every ray; results[i] belongs to rays[i]. Results must not depend on
  // the thread count, the seed or anything but the frame and the rays.
  virtual RunStats run(const FrameSetup& setup, const std::vector<RayParams>& rays,
                       std::vector<RayResult>& results) = 0;
};

using BackendFactory = std::unique_ptr<VuBackend> (*)(const BackendOptions& options);

// Registers a back end under `name` (a second registration replaces the first).
void register_backend(const std::string& name, const std::string& summary, BackendFactory factory);
// Builds a registered back end; throws naming the unknown one and the known ones.
std::unique_ptr<VuBackend> make_backend(const std::string& name, const BackendOptions& options = {});
std::vector<std::string> backend_names();
// Whether `name` is registered (the RTL back ends exist only in builds with Verilator).
bool has_backend(const std::string& name);
std::string backend_summary(const std::string& name);

// The checks every back end makes before it runs: the frame fits the image
// (field by field), and every ray fits the hardware's registers (N and m[s]
// are 12 bits). Throw naming the ray, the field and the value.
void check_frame(const FrameSetup& setup);
void check_rays(const std::vector<RayParams>& rays);

}  // namespace rbcvr
