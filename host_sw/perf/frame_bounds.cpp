#include "host_sw/perf/frame_bounds.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "host_sw/common/error.hpp"

namespace rbcvr {

FrameBounds frame_bounds(const FrameTrace& trace, const BoundsParams& p) {
  if (p.vus < 1 || p.vus > 2) throw Error("frame bounds: vus is " + std::to_string(p.vus) + ", not 1 or 2");
  if (p.clocks_per_raypoint < 1 || p.fill_bus_clocks < 1)
    throw Error("frame bounds: clocks a raypoint and a fill must be at least 1");
  FrameBounds b;
  b.rays = trace.rays();
  b.raypoints = trace.points.size();
  // Distinct lines: the block coordinates of every raypoint, sorted once.
  std::vector<uint32_t> lines(trace.points.size());
  std::transform(trace.points.begin(), trace.points.end(), lines.begin(),
                 [](uint32_t pt) { return pack_block(point_block(pt)); });
  std::sort(lines.begin(), lines.end());
  b.distinct_lines = uint64_t(std::unique(lines.begin(), lines.end()) - lines.begin());
  b.compulsory_fill_ns = double(b.distinct_lines) * p.fill_bus_clocks * kPciClockNs;
  b.vu_ns = double(b.raypoints) * p.clocks_per_raypoint * kPciClockNs / p.vus;
  return b;
}

}  // namespace rbcvr
