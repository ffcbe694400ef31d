// Lower bounds on a frame's time on the card, from its raypoint trace: what
// no cache, bus schedule or overlap can beat, so that a measured frame time
// can be read as "how close to which limit".
//
// - The compulsory-miss bound: every distinct cache line the frame touches is
//   filled once (no cache does fewer fills), each holding the PCI bus for a
//   fill's bus clocks. The host's own traffic (ray bursts, result reads) adds
//   to it on the same bus; the co-simulation measures that exactly, so the
//   caller adds it.
// - The VU bound: every raypoint takes the unit's clocks a raypoint with every
//   fetch a hit, shared evenly by the units.
// The bus bound of a configuration's own traffic (every fill it did, every
// host transaction) is the co-simulation's busy bus time, which the
// co-simulation counts (sim/rtl/rtl_system.hpp's bus statistics).
#pragma once
#include <cstdint>

#include "host_sw/perf/timing_model.hpp"

namespace rbcvr {

struct BoundsParams {
  int vus = 2;
  int clocks_per_raypoint = 9;  // the unit's raypoint loop behind a hit (the board's VU: k + 3 with k = 6)
  int fill_bus_clocks = 13;     // PCI clocks a line fill holds the bus
};

struct FrameBounds {
  uint64_t rays = 0, raypoints = 0;
  uint64_t distinct_lines = 0;   // compulsory misses
  double compulsory_fill_ns = 0; // distinct_lines fills on the bus
  double vu_ns = 0;              // raypoints x clocks a raypoint / units
  // The larger of the two: no configuration of these units and this bus is faster.
  double bound_ns() const { return compulsory_fill_ns > vu_ns ? compulsory_fill_ns : vu_ns; }
};

// Throws rbcvr::Error on a parameter out of range (vus not 1..2, clocks below 1).
FrameBounds frame_bounds(const FrameTrace& trace, const BoundsParams& p);

}  // namespace rbcvr
