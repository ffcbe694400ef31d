// Each kernel of the golden fast path (golden_fast.hpp) against the readable
// golden_ray, called directly: every RayResult field, counters included. The
// vector kernel runs 16 rays in lockstep and refills lanes as rays end, so
// these cases aim at its seams: batch sizes that are not multiples of 16,
// rays of N = 0 and N = 1, rays ending at very different times, a lane that
// takes several rays in a row, address maps at the extremes of the bit
// widths, and a rendered frame of encoder-made elements.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/golden/golden_fast.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "host_sw/render/render.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace rbcvr {
// golden_fast.cpp: the 16-lane kernel's arithmetic weight on weight addresses,
// each with X0 = 0 and X0 = 1 (out[2i], out[2i + 1]); false without AVX-512.
bool weight16_for_test(const uint32_t* addr, uint8_t* out, size_t n);
}  // namespace rbcvr

namespace {

const FastKernel kKernels[] = {FastKernel::kScalar, FastKernel::kLanes16};

const char* name(FastKernel k) { return k == FastKernel::kScalar ? "scalar" : "lanes16"; }

// An image of random elements, including ones the encoder never makes
// (dC > Cu, any tag), about a third empty with random skip codes.
RbcImage random_image(int nx, int ny, int nz, std::mt19937& rng) {
  RbcImage img;
  img.nx = uint16_t(nx);
  img.ny = uint16_t(ny);
  img.nz = uint16_t(nz);
  img.map = AddressMap::for_dims(nx, ny, nz);
  img.slots.resize(img.map.slots());
  for (auto& e : img.slots) e = (rng() % 3 == 0) ? (rng() & ~0xFFu) : uint32_t(rng());
  return img;
}

// Any start, increment, octant, skip table and count; `len` picks N.
RayParams random_ray(uint32_t id, std::mt19937& rng, int len) {
  RayParams r;
  r.id = id;
  r.X = rng() & 0xFFFFFF;
  r.Y = rng() & 0xFFFFFF;
  r.Z = rng() & 0xFFFFFF;
  auto inc = [&] { return int32_t(rng() % (1u << 24)) - (1 << 23); };
  r.dX = id % 2 ? inc() : inc() / 256;
  r.dY = id % 3 ? inc() : inc() / 256;
  r.dZ = inc() / 64;
  r.F0 = rng() & 0x1FFFF;
  r.dF = inc() / 16;
  r.N = uint16_t(len);
  r.octant = uint8_t(rng() & 7);
  for (auto& m : r.m) m = uint16_t(1 + rng() % (id % 5 ? 8 : 4095));
  return r;
}

FrameParams random_frame(const RbcImage& img, std::mt19937& rng, int which) {
  FrameParams f;
  f.map = img.map;
  f.threshold = which < 2 ? uint8_t(which * 10) : uint8_t(rng());
  f.landing_run = uint16_t(which == 0 ? kInfiniteLanding : rng() % 4096);
  for (auto& p : f.materials) p = uint8_t(rng() & 3);
  if (which == 0) std::fill(std::begin(f.materials), std::end(f.materials), uint8_t(kOpaque));
  if (which == 3) std::fill(std::begin(f.materials), std::end(f.materials), uint8_t(kTranslucent));
  return f;
}

// Runs `rays` through `kernel` into a buffer pre-filled with garbage (so a
// result left unwritten shows) and compares each with golden_ray.
void expect_identical(FastKernel kernel, const RbcImage& img, const FrameParams& f,
                      const std::vector<RayParams>& rays, const std::string& what) {
  const FastImage fi = make_fast_image(img);
  RayResult junk;
  junk.id = 0xDEADBEEF;
  junk.opaque = 77;
  junk.count.visited = 12345;
  // One thread, and two sharing the ray queue (whose batches they take in an order that varies).
  for (int threads : {1, 2}) {
    std::vector<RayResult> got(rays.size(), junk);
    fast_golden_rays(fi, weight_table().data(), f, rays.data(), got.data(), rays.size(), threads, kernel);
    size_t bad = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      const RayResult want = golden_ray(img, weight_table().data(), f, rays[i]);
      if (!(got[i] == want) && ++bad <= 3)
        ADD_FAILURE() << what << " [" << name(kernel) << ", " << threads << " threads] ray " << i << " (N "
                      << rays[i].N << "): O " << int(got[i].opaque) << " vs " << int(want.opaque) << ", visited "
                      << got[i].count.visited << " vs " << want.count.visited << ", full " << got[i].count.full
                      << " vs " << want.count.full;
    }
    EXPECT_EQ(bad, 0u) << what << " [" << name(kernel) << ", " << threads << " threads]";
  }
}

}  // namespace

TEST(GoldenFast, KernelsAvailable) {
  EXPECT_TRUE(fast_kernel_available(FastKernel::kScalar));
  EXPECT_TRUE(fast_kernel_available(FastKernel::kAuto));
  if (!fast_kernel_available(FastKernel::kLanes16)) GTEST_SKIP() << "no AVX-512 here: only the scalar kernel runs";
}

TEST(GoldenFast, BatchSizesAroundTheLaneCount) {
  std::mt19937 rng(7);
  const RbcImage img = random_image(30, 17, 9, rng);
  for (FastKernel k : kKernels) {
    if (!fast_kernel_available(k)) continue;
    for (size_t n : {0, 1, 2, 15, 16, 17, 31, 33, 47, 100}) {
      std::vector<RayParams> rays;
      for (size_t i = 0; i < n; ++i) rays.push_back(random_ray(uint32_t(i), rng, 1 + int(rng() % 300)));
      for (int w = 0; w < 4; ++w) {
        const FrameParams f = random_frame(img, rng, w);
        expect_identical(k, img, f, rays, "n " + std::to_string(n) + " frame " + std::to_string(w));
      }
    }
  }
}

TEST(GoldenFast, RaysOfNoneOneAndManyRaypointsMixed) {
  // N = 0 visits nothing; N = 1 ends after its first raypoint; runs of each
  // kind make a lane end, refill and end again in one step, or make every
  // lane but one idle while a 4095-raypoint ray finishes.
  std::mt19937 rng(11);
  const RbcImage img = random_image(41, 23, 37, rng);
  std::vector<RayParams> rays;
  uint32_t id = 0;
  for (int i = 0; i < 40; ++i) rays.push_back(random_ray(id++, rng, 0));
  for (int i = 0; i < 40; ++i) rays.push_back(random_ray(id++, rng, 1));
  for (int i = 0; i < 300; ++i) {
    const int pick = int(rng() % 8);
    const int len = pick == 0 ? 0 : pick == 1 ? 1 : pick == 2 ? 2 : pick == 3 ? 4095 : 1 + int(rng() % 64);
    rays.push_back(random_ray(id++, rng, len));
  }
  rays.push_back(random_ray(id++, rng, 4095));
  for (int i = 0; i < 20; ++i) rays.push_back(random_ray(id++, rng, int(rng() % 2)));
  for (FastKernel k : kKernels) {
    if (!fast_kernel_available(k)) continue;
    for (int w = 0; w < 6; ++w) expect_identical(k, img, random_frame(img, rng, w), rays, "mixed frame " + std::to_string(w));
  }
}

TEST(GoldenFast, AddressMapsAtTheBitWidthExtremes) {
  // bx + by = 16 (the largest shift of Y and Z into Omega), bx = 2, bz = 8,
  // and odd sizes in between.
  std::mt19937 rng(3);
  const int dims[][3] = {{256, 256, 2}, {2, 3, 256}, {3, 256, 5}, {129, 65, 33}};
  for (const auto& d : dims) {
    const RbcImage img = random_image(d[0], d[1], d[2], rng);
    std::vector<RayParams> rays;
    for (uint32_t i = 0; i < 203; ++i) rays.push_back(random_ray(i, rng, 1 + int(rng() % 500)));
    for (FastKernel k : kKernels) {
      if (!fast_kernel_available(k)) continue;
      for (int w = 0; w < 4; ++w)
        expect_identical(k, img, random_frame(img, rng, w), rays,
                         std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]));
    }
  }
}

TEST(GoldenFast, RenderedFrameOfEncodedElements) {
  // Real rays and encoder-made elements (weights matter, landing happens):
  // a textured ball in two materials, every mode and a mixed material set.
  ShadedScene s{Volume8(40, 36, 30), Volume8(40, 36, 30)};
  for (int z = 0; z < 30; ++z)
    for (int y = 0; y < 36; ++y)
      for (int x = 0; x < 40; ++x) {
        const int r2 = (x - 20) * (x - 20) + (y - 18) * (y - 18) + (z - 15) * (z - 15);
        if (r2 < 14 * 14) {
          s.intensity(x, y, z) = uint8_t(50 + (x * 7 + y * 13 + z * 3) % 190);
          s.material(x, y, z) = uint8_t(r2 < 64 ? 1 : 0);
        }
      }
  const RbcImage img = encode_rbc(s, kDefaultRmax);
  Camera cam = default_camera(40, 36, 30);
  cam.eye += glm::dvec3(25, 10, 15);
  RaySettings rs;
  rs.width = rs.height = 61;  // 3721 rays: not a multiple of 16
  rs.jitter = 1;
  FrameRays fr = setup_rays(cam, 40, 36, 30, rs);
  ASSERT_FALSE(fr.rays.empty());
  for (RenderMode mode : {RenderMode::kSurface, RenderMode::kMip, RenderMode::kTranslucent}) {
    const FrameControls c = mode_defaults(mode);
    FrameParams f = fr.frame;
    f.threshold = c.threshold;
    f.landing_run = c.landing_run;
    std::copy(c.materials, c.materials + kMaterials, f.materials);
    for (FastKernel k : kKernels)
      if (fast_kernel_available(k)) expect_identical(k, img, f, fr.rays, "ball mode " + std::to_string(int(mode)));
    f.materials[0] = kTranslucent;
    f.materials[1] = kOpaque;
    for (FastKernel k : kKernels)
      if (fast_kernel_available(k)) expect_identical(k, img, f, fr.rays, "ball mixed " + std::to_string(int(mode)));
  }
}

TEST(GoldenFast, LaneWeightsEqualThePromAtEveryAddress) {
  // The 16-lane kernel computes W instead of reading the table: it must be
  // weight_entry at all 2^20 addresses, from either half of D (X0 = 0, 1).
  std::vector<uint32_t> addr(kWeightTableSize);
  for (uint32_t a = 0; a < kWeightTableSize; ++a) addr[a] = a;
  std::vector<uint8_t> got(2 * addr.size());
  if (!weight16_for_test(addr.data(), got.data(), addr.size())) GTEST_SKIP() << "no AVX-512 here";
  size_t bad = 0;
  for (uint32_t a = 0; a < kWeightTableSize; ++a)
    for (uint32_t x0 = 0; x0 < 2; ++x0)
      if (got[2 * a + x0] != weight_entry(a) && ++bad <= 5)
        ADD_FAILURE() << "address " << a << " X0 " << x0 << ": " << int(got[2 * a + x0]) << " vs "
                      << int(weight_entry(a));
  EXPECT_EQ(bad, 0u);
}

TEST(GoldenFast, AnyOtherWeightTableIsStillRead) {
  // fast_golden_rays promises golden_ray for the table it is given: a table
  // other than the PROM's (here every entry 255 - W) goes through the gather.
  std::mt19937 rng(5);
  const RbcImage img = random_image(33, 20, 11, rng);
  std::vector<uint8_t> table(weight_table());
  for (auto& w : table) w = uint8_t(255 - w);
  const FastImage fi = make_fast_image(img);
  std::vector<RayParams> rays;
  for (uint32_t i = 0; i < 150; ++i) rays.push_back(random_ray(i, rng, 1 + int(rng() % 400)));
  for (FastKernel k : kKernels) {
    if (!fast_kernel_available(k)) continue;
    for (int w = 0; w < 4; ++w) {
      const FrameParams f = random_frame(img, rng, w);
      std::vector<RayResult> got(rays.size());
      fast_golden_rays(fi, table.data(), f, rays.data(), got.data(), rays.size(), 1, k);
      for (size_t i = 0; i < rays.size(); ++i)
        EXPECT_EQ(got[i], golden_ray(img, table.data(), f, rays[i])) << name(k) << " frame " << w << " ray " << i;
    }
  }
}
