// The paper's Table 1 (section 7) reproduced: a far and a magnified view of a
// thresholded surface, 256x256 rays, raypoint distance 0.95, skip radius 3,
// with the paper's columns for each of the four cache organisations, plus a
// sweep of the hit ratio from a far view to a walk-through. `rbcvr table1`
// prints and writes what run_table1 returns; docs/timing.md discusses it.
#pragma once
#include <string>
#include <vector>

#include "host_sw/perf/cache_model.hpp"
#include "host_sw/render/camera.hpp"
#include "host_sw/render/render.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/perf/timing_model.hpp"

namespace rbcvr {

// One row of the paper's own table.
struct PaperRow {
  const char* name;
  uint64_t raypoints, misses, hits;
  double hit_ratio_pct;
  uint64_t empty;
  double seconds;
  const char* frame_rate;
};
inline constexpr PaperRow kPaperTable1[2] = {
    {"Figure 14a", 1058672, 580276, 478396, 45.2, 801152, 0.568, "2.5 - 3.5"},
    {"Figure 14b", 775312, 140417, 634895, 81.9, 411214, 0.332, "4 - 5"},
};

struct Table1Settings {
  RaySettings rays;               // 256x256, step 0.95, 8x8 screen blocks
  uint8_t threshold = kSurfaceThreshold;     // render's surface mode
  uint16_t landing_run = kSurfaceLandingRun;
  int lines = kCacheLines;
  int threads = 0;
  int sweep_steps = 8;            // views from far to walk-through
  TimingParams timing;
};

// One cache organisation on one view.
struct CacheResult {
  CacheKind kind = CacheKind::kManhattan;
  FrameTiming one_vu, two_vu;  // each from a freshly invalidated cache
  double warm_hit_ratio = 0;   // the same frame again, valid bits kept (one VU)
};

struct ViewResult {
  std::string name;
  Camera camera;
  FrameParams frame;          // mdrp etc. as set up
  size_t rays = 0;            // rays issued (rays that miss the volume are not)
  FrameCounts counts;         // raypoint classes (the same for every cache)
  std::vector<CacheResult> caches;  // kAllCacheKinds order
  const CacheResult& cache(CacheKind k) const;
};

struct Table1Result {
  std::string source;
  int nx = 0, ny = 0, nz = 0;
  Table1Settings settings;
  std::vector<ViewResult> rows;   // far (Figure 14a) and magnified (Figure 14b)
  std::vector<ViewResult> sweep;  // far .. walk-through
};

// The views (far_view, magnified_view, sweep_views) are the camera presets
// of host_sw/render/camera.hpp.

ViewResult measure_view(const RbcImage& img, const uint8_t* weights, const std::string& name, const Camera& cam,
                        const Table1Settings& s);

Table1Result run_table1(const RbcImage& img, const uint8_t* weights, const std::string& source,
                        const Table1Settings& s);

std::string table1_markdown(const Table1Result& t);
std::string table1_json(const Table1Result& t);  // pretty-printed

}  // namespace rbcvr
