// Constrained-random stimulus for a VU (tests/rtl): small images, frames and
// rays that reach every raypoint class, octant and skip code, the landing run
// at 0 and 4095, N at 1 and 4095. test_rtl_vu_random drives the k+1 VU in
// lockstep with hls::Vu on it, test_rtl_vu_fit the 30 ns VU against golden.
#pragma once
#include <cstdint>
#include <random>

#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/formats/vu_types.hpp"

namespace rbcvr::test {

// How random_image draws: edges 3 .. 3 + max_extra_edge - 1; one element in
// `extremes_one_in` gets Cu = 255 and dC = 0 or 255 (the interpolation's
// extremes); one in `below_zero_one_in` (0 = never) dC > Cu, so C < 0.
struct RandomImageShape {
  int max_extra_edge = 24;
  uint32_t extremes_one_in = 10;
  uint32_t below_zero_one_in = 0;
};

// A small random image: a share of empty elements with random skip codes for
// every octant, the rest random non-empty elements.
inline RbcImage random_image(std::mt19937& rng, const RandomImageShape& shape = {}) {
  RbcImage img;
  img.nx = uint16_t(3 + rng() % shape.max_extra_edge);
  img.ny = uint16_t(3 + rng() % shape.max_extra_edge);
  img.nz = uint16_t(3 + rng() % shape.max_extra_edge);
  img.map = AddressMap::for_dims(img.nx, img.ny, img.nz);
  img.slots.resize(img.map.slots());
  const uint32_t empty_percent = 25 + rng() % 50;
  for (uint32_t& e : img.slots) {
    if (rng() % 100 < empty_percent) {
      e = rng() & ~0xFFu;
    } else {
      e = rng();
      if ((e & 0xFFu) == 0) e |= 1u + rng() % 255u;
      if (rng() % shape.extremes_one_in == 0) e = (e & ~0xFFFFu) | 0xFFu | (rng() % 2 ? 0xFF00u : 0u);
      if (shape.below_zero_one_in && rng() % shape.below_zero_one_in == 0)
        e = (e & ~0xFFFFu) | (1u + rng() % 16u) | 0xF000u;
    }
  }
  return img;
}

// Frame `k` of a run: L is 0, 4095 or random in turn; T is 0, 255 or random;
// each tag opaque, translucent, or (1 in 4) invalid/reserved.
inline FrameParams random_frame(std::mt19937& rng, const RbcImage& img, int k) {
  FrameParams f;
  f.base = rng() & ~3u;
  f.map = img.map;
  const int tsel = int(rng() % 4);
  f.threshold = uint8_t(tsel == 0 ? 0 : tsel == 1 ? 255 : rng() % 256);
  f.landing_run = uint16_t(k % 3 == 0 ? 0 : k % 3 == 1 ? kMaxRaypoints : rng() % 4096);
  for (int t = 0; t < kMaterials; ++t) f.materials[t] = uint8_t(rng() % 4 ? 1 + rng() % 2 : (rng() % 2) * 3);
  return f;
}

inline int32_t signed24(uint32_t v) { return int32_t(v << 8) >> 8; }

// Ray `i` (id i): N is 1, 4095 or short in turn; the octant cycles; steps are
// small, voxel-sized or any 24-bit value; the skip table is the host's or
// random, or all ones (every 16th ray: with N = 4095 it visits all 4095
// raypoints unless it lands).
inline RayParams random_ray(std::mt19937& rng, uint32_t i) {
  RayParams r;
  r.id = i;
  r.X = rng() & 0xFFFFFFu;
  r.Y = rng() & 0xFFFFFFu;
  r.Z = rng() & 0xFFFFFFu;
  const uint32_t scale = rng() % 3;
  auto step = [&] {
    const int32_t v = signed24(rng());
    return scale == 0 ? v >> 10 : scale == 1 ? v >> 6 : v;
  };
  r.dX = step();
  r.dY = step();
  r.dZ = step();
  r.F0 = rng() & 0xFFFFu;
  r.dF = signed24(rng()) >> (8 + rng() % 16);
  const uint32_t nsel = i % 8;
  r.N = uint16_t(nsel == 0 ? 1 : nsel == 1 ? kMaxRaypoints : 1 + rng() % (nsel < 5 ? 48 : 400));
  r.octant = uint8_t((i / 8 + i) % kOctants);
  if (i % 16 == 1) {
    for (uint16_t& m : r.m) m = 1;
  } else if (rng() % 2) {
    skip_table(r.dX, r.dY, r.dZ, r.m);
  } else {
    r.m[0] = uint16_t(rng() % 4 ? 1 : 1 + rng() % 3);
    for (int s = 1; s < kSkipCodes; ++s) r.m[s] = uint16_t(1 + rng() % (rng() % 2 ? 8 : kMaxRaypoints));
  }
  return r;
}

}  // namespace rbcvr::test
