#include "host_sw/perf/timing_model.hpp"

#include <algorithm>

#include "host_sw/common/error.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "host_sw/common/parallel.hpp"

namespace rbcvr {

FrameTrace trace_frame(const RbcImage& img, const uint8_t* weights, const FrameParams& frame,
                       const std::vector<RayParams>& rays, int threads) {
  // Each ray is traced into its own vector so the threads never share one;
  // concatenating in ray order makes the trace independent of the thread count.
  std::vector<std::vector<uint32_t>> per_ray(rays.size());
  parallel_for(rays.size(), threads, [&](size_t i) {
    auto& out = per_ray[i];
    golden_ray(img, weights, frame, rays[i], [&out](const RaypointEvent& ev) {
      out.push_back(pack_point(block_of_cell(ev.x, ev.y, ev.z), ev.cls));
    });
  });
  FrameTrace trace;
  trace.frame = frame;
  trace.ray_begin.reserve(rays.size() + 1);
  size_t total = 0;
  for (const auto& r : per_ray) total += r.size();
  trace.points.reserve(total);
  for (const auto& r : per_ray) {
    trace.ray_begin.push_back(uint32_t(trace.points.size()));
    trace.points.insert(trace.points.end(), r.begin(), r.end());
  }
  trace.ray_begin.push_back(uint32_t(trace.points.size()));
  return trace;
}

double one_vu_ns(const FrameCounts& c, const TimingParams& t) {
  return double(c.empty + c.discarded) * t.ns_empty + double(c.below) * t.ns_below +
         double(c.full) * t.ns_full + double(c.hits) * t.ns_hit + double(c.misses) * t.ns_fill;
}

double pci_bound_ns(const FrameCounts& c, const TimingParams& t) { return double(c.misses) * t.ns_fill; }

FrameTiming simulate_frame(const FrameTrace& trace, BlockCache& cache, int vus, const TimingParams& t) {
  if (vus < 1 || vus > 16) throw Error("timing: vus " + std::to_string(vus) + " must be 1..16");
  cache.begin_frame(trace.frame);
  struct Vu {
    size_t ray = 0, point = 0, end = 0;  // current ray's points [point, end)
    double time = 0;                     // when its next memory request is issued
    bool busy = false;
  };
  std::vector<Vu> vu(static_cast<size_t>(vus));
  size_t next_ray = 0;
  const size_t rays = trace.rays();
  auto take_ray = [&](Vu& v) {
    v.busy = false;
    while (!v.busy && next_ray < rays) {  // a ray with no raypoints costs nothing
      v.ray = next_ray++;
      v.point = trace.ray_begin[v.ray];
      v.end = trace.ray_begin[v.ray + 1];
      v.busy = v.point < v.end;
    }
  };
  for (Vu& v : vu) take_ray(v);

  FrameTiming out;
  out.vus = vus;
  double bus_free = 0, finish = 0;
  // The cache writes the tag when a miss is signalled, but the data arrives
  // only when the burst ends: a hit on a line still being filled (the other
  // VU's request for the same block) waits for it. With fills serialised at
  // most `vus` are in flight, so a short ring of recent fills suffices.
  struct Fill {
    uint32_t block = 0xFFFFFFFFu;
    double done = 0;
  };
  std::vector<Fill> fills(static_cast<size_t>(vus) + 1);
  size_t fill_next = 0;
  for (;;) {
    // The VU whose request comes first reaches the shared cache first, so the
    // cache sees the interleaving a real pair of VUs would produce.
    Vu* v = nullptr;
    for (Vu& c : vu)
      if (c.busy && (!v || c.time < v->time)) v = &c;
    if (!v) break;
    const uint32_t p = trace.points[v->point];
    const RaypointClass cls = point_class(p);
    double ready;
    if (cache.access(point_block(p))) {
      ++out.counts.hits;
      ready = v->time + t.ns_hit;
      const uint32_t block = p & 0xFFFFFFu;
      for (const Fill& fl : fills)
        if (fl.block == block && fl.done > ready) ready = fl.done;
    } else {
      // Line fills serialise on the one PCI bus.
      ++out.counts.misses;
      const double start = std::max(v->time, bus_free);
      bus_free = start + t.ns_fill;
      out.bus_busy_ns += t.ns_fill;
      ready = bus_free;
      fills[fill_next] = {p & 0xFFFFFFu, bus_free};
      fill_next = (fill_next + 1) % fills.size();
    }
    ++out.counts.raypoints;
    switch (cls) {
      case RaypointClass::kEmpty: ++out.counts.empty; break;
      case RaypointClass::kDiscarded: ++out.counts.discarded; break;
      case RaypointClass::kBelow: ++out.counts.below; break;
      case RaypointClass::kFull: ++out.counts.full; break;
    }
    v->time = ready + t.processing_ns(cls);
    finish = std::max(finish, v->time);
    if (++v->point == v->end) {
      const double now = v->time;
      take_ray(*v);
      v->time = now;
    }
  }
  out.ns = finish;
  out.pci_bound_ns = pci_bound_ns(out.counts, t);
  return out;
}

}  // namespace rbcvr
