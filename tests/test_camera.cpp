// Host ray setup: camera validation, clipping (every raypoint inside the
// volume, checked in integer arithmetic raypoint by raypoint), depth cueing,
// skip tables, octants, MDRP and the square-block issue order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "host_sw/render/camera.hpp"
#include "host_sw/common/error.hpp"

using namespace rbcvr;

namespace {

// Every raypoint k of the ray, computed as the VU's adder chain does, in
// 0 <= coordinate < (n-1) << 16, and 0 <= F < 65536.
::testing::AssertionResult all_raypoints_inside(const RayParams& r, int nx, int ny, int nz) {
  const int64_t lim[3] = {int64_t(nx - 1) << 16, int64_t(ny - 1) << 16, int64_t(nz - 1) << 16};
  int64_t p[3] = {r.X, r.Y, r.Z};
  const int64_t d[3] = {r.dX, r.dY, r.dZ};
  int64_t f = r.F0;
  for (int k = 0; k < r.N; ++k) {
    for (int a = 0; a < 3; ++a)
      if (p[a] < 0 || p[a] >= lim[a])
        return ::testing::AssertionFailure() << "ray " << r.id << " raypoint " << k << " axis " << a << " at "
                                             << p[a] << " outside 0.." << lim[a] - 1;
    if (f < 0 || f >= 65536)
      return ::testing::AssertionFailure() << "ray " << r.id << " raypoint " << k << " F " << f;
    for (int a = 0; a < 3; ++a) p[a] += d[a];
    f += r.dF;
  }
  return ::testing::AssertionSuccess();
}

// The raypoint just before the first and just after the last lies outside
// (or is behind the eye): the clipping loses no sample.
bool clipping_is_tight(const RayParams& r, const Camera& cam, int nx, int ny, int nz) {
  if (r.N == kMaxRaypoints) return true;  // truncated on purpose
  auto inside = [&](int64_t k) {
    const int64_t lim[3] = {int64_t(nx - 1) << 16, int64_t(ny - 1) << 16, int64_t(nz - 1) << 16};
    const int64_t p[3] = {int64_t(r.X) + k * r.dX, int64_t(r.Y) + k * r.dY, int64_t(r.Z) + k * r.dZ};
    for (int a = 0; a < 3; ++a)
      if (p[a] < 0 || p[a] >= lim[a]) return false;
    return true;
  };
  // Behind the eye: the ray starts at its grid's first raypoint k = 0, which
  // is the eye itself, or (jittered) less than one step beyond it.
  const double sx = r.X / 65536.0 - cam.eye.x, sy = r.Y / 65536.0 - cam.eye.y, sz = r.Z / 65536.0 - cam.eye.z;
  const double step = std::sqrt(double(r.dX) * r.dX + double(r.dY) * r.dY + double(r.dZ) * r.dZ) / 65536.0;
  const bool at_eye = std::sqrt(sx * sx + sy * sy + sz * sz) <= step + 1e-4;
  return (at_eye || !inside(-1)) && !inside(r.N);
}

void expect_frame_ok(const Camera& cam, int nx, int ny, int nz, const RaySettings& s, size_t min_rays) {
  const FrameRays fr = setup_rays(cam, nx, ny, nz, s);
  EXPECT_GE(fr.rays.size(), min_rays);
  EXPECT_EQ(fr.frame.width, s.width);
  EXPECT_EQ(fr.frame.height, s.height);
  std::set<uint32_t> ids;
  for (const RayParams& r : fr.rays) {
    ASSERT_TRUE(all_raypoints_inside(r, nx, ny, nz));
    EXPECT_TRUE(ray_inside(r, nx, ny, nz));
    EXPECT_TRUE(clipping_is_tight(r, cam, nx, ny, nz)) << "ray " << r.id;
    EXPECT_EQ(r.octant, octant_of(r.dX, r.dY, r.dZ));
    uint16_t m[8];
    skip_table(r.dX, r.dY, r.dZ, m);
    for (int sc = 0; sc < 8; ++sc) EXPECT_EQ(r.m[sc], m[sc]);
    EXPECT_LE(r.dF, 0) << "depth cue must fade away from the eye";
    EXPECT_TRUE(ids.insert(r.id).second) << "ray " << r.id << " issued twice";
    EXPECT_LT(r.id, uint32_t(s.width * s.height));
  }
}

}  // namespace

TEST(Camera, RejectsBadValuesNamingTheField) {
  const Camera good = default_camera(32, 32, 32);
  EXPECT_NO_THROW(validate_camera(good));
  auto message = [](const Camera& c) {
    try {
      validate_camera(c);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Camera c = good;
  c.eye.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(c).find("eye"), std::string::npos) << message(c);
  EXPECT_NE(message(c).find("nan"), std::string::npos) << message(c);
  c = good;
  c.target.x = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(c).find("target"), std::string::npos) << message(c);
  c = good;
  c.up.z = -std::numeric_limits<double>::infinity();
  EXPECT_NE(message(c).find("up"), std::string::npos) << message(c);
  c = good;
  c.target = c.eye;
  EXPECT_NE(message(c).find("equals target"), std::string::npos) << message(c);
  c = good;
  c.fov_deg = 0;
  EXPECT_NE(message(c).find("fov 0"), std::string::npos) << message(c);
  c.fov_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(c).find("fov"), std::string::npos) << message(c);
  c.fov_deg = 180;
  EXPECT_NE(message(c).find("fov 180"), std::string::npos) << message(c);
  c = good;
  c.up = c.target - c.eye;
  EXPECT_NE(message(c).find("parallel"), std::string::npos) << message(c);
  c.up = {0, 0, 0};
  EXPECT_NE(message(c).find("zero"), std::string::npos) << message(c);
  // setup_rays validates too.
  c = good;
  c.fov_deg = -5;
  EXPECT_THROW(setup_rays(c, 32, 32, 32, RaySettings{}), Error);
}

TEST(Camera, RejectsBadSettings) {
  const Camera cam = default_camera(32, 32, 32);
  RaySettings s;
  s.step = 0;
  EXPECT_THROW(setup_rays(cam, 32, 32, 32, s), Error);
  s = {};
  s.step = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(setup_rays(cam, 32, 32, 32, s), Error);
  s = {};
  s.width = 0;
  EXPECT_THROW(setup_rays(cam, 32, 32, 32, s), Error);
  s = {};
  s.block = 0;
  EXPECT_THROW(setup_rays(cam, 32, 32, 32, s), Error);
  s = {};
  s.cue_far = 1.5;
  EXPECT_THROW(setup_rays(cam, 32, 32, 32, s), Error);
  EXPECT_THROW(setup_rays(cam, 300, 32, 32, RaySettings{}), Error);
}

TEST(Camera, DefaultFramesTheVolumeFromTheFront) {
  const Camera cam = default_camera(181, 217, 181);
  EXPECT_DOUBLE_EQ(cam.eye.x, 90);
  EXPECT_DOUBLE_EQ(cam.eye.z, 90);
  EXPECT_GT(cam.eye.y, 216);
  EXPECT_EQ(cam.up, glm::dvec3(0, 0, 1));
  RaySettings s;
  s.width = s.height = 64;
  const FrameRays fr = setup_rays(cam, 181, 217, 181, s);
  // The whole volume is on screen, with a margin: the border rays miss.
  std::set<uint32_t> hit;
  for (const auto& r : fr.rays) hit.insert(r.id);
  for (int i = 0; i < 64; ++i) {
    EXPECT_FALSE(hit.count(uint32_t(i))) << "top row " << i;
    EXPECT_FALSE(hit.count(uint32_t(63 * 64 + i))) << "bottom row " << i;
    EXPECT_FALSE(hit.count(uint32_t(i * 64))) << "left column " << i;
  }
  EXPECT_TRUE(hit.count(32 * 64 + 32));
  // Screen right is -x (the subject's left, for RAS voxel order): the ray
  // through the right half of the screen travels towards smaller x.
  for (const auto& r : fr.rays) {
    if (r.id % 64 > 40) {
      EXPECT_LT(r.dX, 0);
    }
    if (r.id / 64 < 20) {
      EXPECT_GT(r.dZ, 0) << "top rows look upwards";
    }
    EXPECT_LT(r.dY, 0);
  }
  // MDRP: the block of the front face nearest the eye.
  EXPECT_EQ(fr.frame.mdrp[0], 45);
  EXPECT_EQ(fr.frame.mdrp[1], 215 >> 1);
  EXPECT_EQ(fr.frame.mdrp[2], 45);
  EXPECT_EQ(fr.frame.map.bx, 8);
  EXPECT_EQ(fr.frame.map.by, 8);
}

TEST(Camera, EveryRaypointInsideForManyCameras) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  const int dims[][3] = {{181, 217, 181}, {27, 22, 19}, {3, 3, 3}, {256, 256, 256}, {4, 40, 7}};
  int frames = 0;
  for (const auto& d : dims) {
    for (int trial = 0; trial < 12; ++trial) {
      Camera cam;
      const glm::dvec3 c{(d[0] - 1) / 2.0, (d[1] - 1) / 2.0, (d[2] - 1) / 2.0};
      const double r = glm::length(c) * (trial < 4 ? 0.5 : 3.0);  // first four inside: walk-throughs
      cam.eye = c + glm::dvec3(u(rng), u(rng), u(rng)) * r;
      cam.target = c + glm::dvec3(u(rng), u(rng), u(rng)) * (trial < 4 ? r : 0.3 * r);
      cam.up = {u(rng), u(rng), u(rng)};
      cam.fov_deg = 20 + 60 * (u(rng) + 1) / 2;
      try {
        validate_camera(cam);
      } catch (const Error&) {
        continue;
      }
      RaySettings s;
      s.width = 24 + trial;
      s.height = 20 + 2 * trial;
      s.block = 1 + trial % 9;
      s.step = trial % 3 == 0 ? 0.95 : (trial % 3 == 1 ? 0.37 : 2.5);
      s.cue_far = trial % 2 ? 0.0 : 0.5;  // cue 0 at the far end stresses the F >= 0 rule
      s.jitter = trial % 4 < 2 ? 0.0 : 1.0;
      expect_frame_ok(cam, d[0], d[1], d[2], s, 0);
      ++frames;
    }
  }
  EXPECT_GT(frames, 50);
}

TEST(Camera, WalkThroughStartsAtTheEye) {
  Camera cam;
  cam.eye = {13.5, 10.8, 9.2};
  cam.target = {5, 3, 12};
  cam.up = {0, 0, 1};
  cam.fov_deg = 70;
  RaySettings s;
  s.width = s.height = 24;
  expect_frame_ok(cam, 27, 22, 19, s, 24 * 24);
  const FrameRays fr = setup_rays(cam, 27, 22, 19, s);
  ASSERT_EQ(fr.rays.size(), 24u * 24u);  // every ray starts inside
  for (const auto& r : fr.rays) {
    EXPECT_EQ(r.X, uint32_t(std::llround(13.5 * 65536)));
    EXPECT_EQ(r.F0, 65535u) << "the eye is the nearest point: full cue";
  }
  EXPECT_EQ(fr.frame.mdrp[0], 6);
  EXPECT_EQ(fr.frame.mdrp[1], 5);
  EXPECT_EQ(fr.frame.mdrp[2], 4);
}

TEST(Camera, RaysThatMissAreNotIssued) {
  Camera cam;
  cam.eye = {100, 100, 100};
  cam.target = {200, 200, 200};  // looking away from the volume
  cam.up = {0, 0, 1};
  EXPECT_TRUE(setup_rays(cam, 32, 32, 32, RaySettings{}).rays.empty());
}

TEST(Camera, RayLengthAndDepthCue) {
  // Axis-aligned view down -y through the middle of a 64^3 volume.
  Camera cam;
  cam.eye = {31.5, 200, 31.5};
  cam.target = {31.5, 0, 31.5};
  cam.up = {0, 0, 1};
  cam.fov_deg = 1;
  RaySettings s;
  s.width = s.height = 2;
  s.step = 1;
  s.cue_near = 1;
  s.cue_far = 0.5;
  const FrameRays fr = setup_rays(cam, 64, 64, 64, s);
  ASSERT_EQ(fr.rays.size(), 4u);
  for (const auto& r : fr.rays) {
    // y from 200 down: raypoints at y = 200 - k; inside for y < 63, y >= 0.
    EXPECT_EQ(r.N, 63) << "y = 62 .. 0";
    EXPECT_NEAR(r.Y / 65536.0, 62, 0.02);
    EXPECT_NEAR(r.dY / 65536.0, -1, 1e-3);
    // Nearest point of the volume is 137 away, farthest ~ sqrt(31.5^2*2+200^2).
    EXPECT_GT(r.F0, 60000u);
    const double f_last = (double(r.F0) + 62.0 * r.dF) / 65535;
    EXPECT_GT(f_last, 0.5);
    EXPECT_LT(f_last, 0.85);
  }
}

TEST(Camera, BlockOrderIsSquareBlocks) {
  const auto ids = block_order(10, 7, 4);
  ASSERT_EQ(ids.size(), 70u);
  EXPECT_EQ(std::set<uint32_t>(ids.begin(), ids.end()).size(), 70u);
  // First block: rows 0..3, columns 0..3.
  const uint32_t first[] = {0, 1, 2, 3, 10, 11, 12, 13, 20, 21, 22, 23, 30, 31, 32, 33};
  for (int i = 0; i < 16; ++i) EXPECT_EQ(ids[i], first[i]);
  // Second block: columns 4..7.
  EXPECT_EQ(ids[16], 4u);
  // Third block is the clipped one at columns 8..9.
  EXPECT_EQ(ids[32], 8u);
  EXPECT_EQ(ids[33], 9u);
  EXPECT_EQ(ids[34], 18u);
  // Rays come out in this order from setup_rays.
  Camera cam = default_camera(16, 16, 16);
  RaySettings s;
  s.width = 10;
  s.height = 7;
  s.block = 4;
  cam.fov_deg = 60;  // every ray hits
  const FrameRays fr = setup_rays(cam, 16, 16, 16, s);
  size_t j = 0;
  for (const auto& r : fr.rays) {
    while (j < ids.size() && ids[j] != r.id) ++j;
    ASSERT_LT(j, ids.size()) << "ray " << r.id << " out of block order";
  }
}

TEST(Camera, HilbertOrderWalksNeighboursAndFinishesEverySquare) {
  const int side = 16;
  const auto ids = issue_order(side, side, 8, RayOrder::kHilbert);
  ASSERT_EQ(ids.size(), size_t(side * side));
  EXPECT_EQ(std::set<uint32_t>(ids.begin(), ids.end()).size(), ids.size());
  EXPECT_EQ(ids.front(), 0u);
  for (size_t i = 1; i < ids.size(); ++i) {
    const int dx = std::abs(int(ids[i] % side) - int(ids[i - 1] % side));
    const int dy = std::abs(int(ids[i] / side) - int(ids[i - 1] / side));
    ASSERT_EQ(dx + dy, 1) << "ray " << i << " is not next to its predecessor";
  }
  // Every aligned 2^k square is one run of the order: square screen blocks at every size.
  for (int k = 1; k <= 8; k *= 2)
    for (size_t start = 0; start < ids.size(); start += size_t(k * k)) {
      const uint32_t bx = ids[start] % side / k, by = ids[start] / side / k;
      for (size_t i = start; i < start + size_t(k * k); ++i)
        ASSERT_TRUE(ids[i] % side / k == bx && ids[i] / side / k == by) << "square " << k << " at " << start;
    }
  // Not a power of two: the curve of the enclosing square, pixels outside skipped.
  const auto odd = issue_order(10, 7, 8, RayOrder::kHilbert);
  ASSERT_EQ(odd.size(), 70u);
  EXPECT_EQ(std::set<uint32_t>(odd.begin(), odd.end()).size(), 70u);
  for (const uint32_t id : odd) EXPECT_LT(id, 70u);
  // kBlocks is block_order.
  EXPECT_EQ(issue_order(10, 7, 4, RayOrder::kBlocks), block_order(10, 7, 4));
  // Rays come out of setup_rays in that order, and with the same parameters.
  Camera cam = default_camera(16, 16, 16);
  cam.fov_deg = 60;
  RaySettings s;
  s.width = 10;
  s.height = 7;
  const FrameRays blocks = setup_rays(cam, 16, 16, 16, s);
  s.order = RayOrder::kHilbert;
  const FrameRays hilbert = setup_rays(cam, 16, 16, 16, s);
  ASSERT_EQ(hilbert.rays.size(), blocks.rays.size());
  size_t j = 0;
  for (const auto& r : hilbert.rays) {
    while (j < odd.size() && odd[j] != r.id) ++j;
    ASSERT_LT(j, odd.size()) << "ray " << r.id << " out of Hilbert order";
  }
  std::map<uint32_t, RayParams> by_id;
  for (const auto& r : blocks.rays) by_id[r.id] = r;
  for (const auto& r : hilbert.rays) {
    const RayParams& b = by_id.at(r.id);
    EXPECT_TRUE(r.X == b.X && r.Y == b.Y && r.Z == b.Z && r.dX == b.dX && r.N == b.N && r.F0 == b.F0) << r.id;
  }
}

TEST(Camera, RayOrderNames) {
  EXPECT_EQ(parse_ray_order("blocks"), RayOrder::kBlocks);
  EXPECT_EQ(parse_ray_order("hilbert"), RayOrder::kHilbert);
  EXPECT_STREQ(ray_order_name(RayOrder::kHilbert), "hilbert");
  try {
    parse_ray_order("zigzag");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'zigzag'"), std::string::npos) << e.what();
  }
}

TEST(Camera, DepthCueNeverLeavesRangeAtTheFarCorner) {
  // Rays towards the farthest corner with cue 0 there: F ends near 0, where a
  // rounded increment would overshoot below 0 without the host's correction.
  for (int i = 0; i < 40; ++i) {
    Camera cam;
    cam.eye = {-20.0 - 0.37 * i, -20.0 - 0.11 * i, -20.0 - 0.23 * i};
    cam.target = {31, 31, 31};
    cam.up = {0, 0, 1};
    cam.fov_deg = 5;
    RaySettings s;
    s.width = s.height = 9;
    s.step = 0.3 + 0.061 * i;
    s.cue_near = 1;
    s.cue_far = 0;
    const FrameRays fr = setup_rays(cam, 32, 32, 32, s);
    ASSERT_FALSE(fr.rays.empty());
    for (const auto& r : fr.rays) ASSERT_TRUE(all_raypoints_inside(r, 32, 32, 32)) << "trial " << i;
  }
}

TEST(Camera, JitterShiftsTheGridByLessThanAStep) {
  Camera cam = default_camera(40, 40, 40);
  RaySettings plain, jittered;
  plain.width = plain.height = jittered.width = jittered.height = 16;
  jittered.jitter = 1;
  const FrameRays a = setup_rays(cam, 40, 40, 40, plain), b = setup_rays(cam, 40, 40, 40, jittered);
  ASSERT_EQ(a.rays.size(), b.rays.size());
  std::set<double> phases;
  for (size_t i = 0; i < a.rays.size(); ++i) {
    const RayParams &p = a.rays[i], &q = b.rays[i];
    ASSERT_EQ(p.id, q.id);
    EXPECT_EQ(p.dY, q.dY);
    // Same direction, start moved along the ray by phase in (0, 1) steps
    // (one raypoint may be lost or the grid re-anchored).
    const double t = (double(q.Y) - double(p.Y)) / p.dY;
    const double frac = t - std::floor(t);
    phases.insert(std::round(frac * 32));
    EXPECT_TRUE(all_raypoints_inside(q, 40, 40, 40));
  }
  EXPECT_GE(phases.size(), 8u) << "the dither uses many phases";
  EXPECT_THROW(setup_rays(cam, 40, 40, 40, [] { RaySettings s; s.jitter = 2; return s; }()), Error);
}

// --- The division-based ray setup as it was before the exact fast setup, kept
// here as the reference: setup_rays must return the same rays, field by field.
namespace {

namespace before {

int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int64_t ceil_div(int64_t a, int64_t b) { return -floor_div(-a, b); }

bool clip_axis(int64_t e, int64_t d, int64_t limit, int64_t& k0, int64_t& k1) {
  if (d == 0) return e >= 0 && e < limit;
  if (d > 0) {
    k0 = std::max(k0, ceil_div(-e, d));
    k1 = std::min(k1, floor_div(limit - 1 - e, d));
  } else {
    k0 = std::max(k0, ceil_div(e - (limit - 1), -d));
    k1 = std::min(k1, floor_div(e, -d));
  }
  return k0 <= k1;
}

int64_t round_to_int(double v) { return v >= 0 ? int64_t(v + 0.5) : -int64_t(-v + 0.5); }
int64_t to_fixed(double v) { return round_to_int(v * double(kOne)); }

void skip_table(int32_t dx, int32_t dy, int32_t dz, uint16_t m[kSkipCodes]) {
  const int64_t dmax = std::max({std::llabs(dx), std::llabs(dy), std::llabs(dz), 1ll});
  m[0] = 1;
  for (int s = 1; s < kSkipCodes; ++s) {
    const int64_t v = int64_t(s) * kOne / dmax;
    m[s] = uint16_t(std::clamp<int64_t>(v, 1, kMaxRaypoints));
  }
}

std::vector<RayParams> setup_rays(const Camera& cam, int nx, int ny, int nz, const RaySettings& s) {
  double d_near, d_far;
  volume_depth_range(cam.eye, nx, ny, nz, d_near, d_far);
  const double f_max = double(kOne - 1);
  auto cue = [&](double t) {
    const double u = std::clamp((t - d_near) / std::max(d_far - d_near, 1e-9), 0.0, 1.0);
    return std::clamp(f_max * (s.cue_near + (s.cue_far - s.cue_near) * u), 0.0, f_max);
  };
  const CameraBasis basis = camera_basis(cam);
  const int64_t ex = to_fixed(cam.eye.x), ey = to_fixed(cam.eye.y), ez = to_fixed(cam.eye.z);
  const int64_t lx = int64_t(nx - 1) << kFracBits, ly = int64_t(ny - 1) << kFracBits,
                lz = int64_t(nz - 1) << kFracBits;
  std::vector<RayParams> out;
  for (const uint32_t id : block_order(s.width, s.height, s.block)) {
    const glm::dvec3 dir = pixel_direction(basis, s.width, s.height, int(id % s.width), int(id / s.width));
    const int64_t dx = to_fixed(dir.x * s.step), dy = to_fixed(dir.y * s.step), dz = to_fixed(dir.z * s.step);
    const double phase = s.jitter * dither_phase(int(id % s.width), int(id / s.width));
    const int64_t ox = ex + round_to_int(phase * double(dx)), oy = ey + round_to_int(phase * double(dy)),
                  oz = ez + round_to_int(phase * double(dz));
    int64_t k0 = 0, k1 = INT64_MAX / 4;
    if (!clip_axis(ox, dx, lx, k0, k1) || !clip_axis(oy, dy, ly, k0, k1) || !clip_axis(oz, dz, lz, k0, k1))
      continue;
    k1 = std::min(k1, k0 + kMaxRaypoints - 1);
    RayParams r;
    r.id = id;
    r.X = uint32_t(ox + k0 * dx);
    r.Y = uint32_t(oy + k0 * dy);
    r.Z = uint32_t(oz + k0 * dz);
    r.dX = int32_t(dx);
    r.dY = int32_t(dy);
    r.dZ = int32_t(dz);
    r.N = uint16_t(k1 - k0 + 1);
    r.octant = octant_of(r.dX, r.dY, r.dZ);
    skip_table(r.dX, r.dY, r.dZ, r.m);
    const double len = glm::length(glm::dvec3(dx, dy, dz)) / kOne;
    const int64_t f0 = round_to_int(cue((double(k0) + phase) * len));
    const int64_t last = r.N - 1;
    int64_t df = last ? round_to_int((cue((double(k1) + phase) * len) - double(f0)) / double(last)) : 0;
    while (f0 + last * df < 0) ++df;
    while (f0 + last * df > int64_t(f_max)) --df;
    r.F0 = uint32_t(f0);
    r.dF = int32_t(df);
    out.push_back(r);
  }
  return out;
}

}  // namespace before

::testing::AssertionResult same_rays(const std::vector<RayParams>& got, const std::vector<RayParams>& want) {
  if (got.size() != want.size())
    return ::testing::AssertionFailure() << got.size() << " rays, the reference has " << want.size();
  for (size_t i = 0; i < got.size(); ++i) {
    const RayParams &a = got[i], &b = want[i];
    bool same = a.id == b.id && a.X == b.X && a.Y == b.Y && a.Z == b.Z && a.dX == b.dX && a.dY == b.dY &&
                a.dZ == b.dZ && a.F0 == b.F0 && a.dF == b.dF && a.N == b.N && a.octant == b.octant;
    for (int s = 0; s < kSkipCodes; ++s) same = same && a.m[s] == b.m[s];
    if (!same)
      return ::testing::AssertionFailure()
             << "ray " << i << " (id " << a.id << " vs " << b.id << "): X " << a.X << "/" << b.X << " Y " << a.Y
             << "/" << b.Y << " Z " << a.Z << "/" << b.Z << " d " << a.dX << "," << a.dY << "," << a.dZ << "/"
             << b.dX << "," << b.dY << "," << b.dZ << " F0 " << a.F0 << "/" << b.F0 << " dF " << a.dF << "/"
             << b.dF << " N " << a.N << "/" << b.N;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(Camera, SkipTableMatchesTheDivisionForEveryIncrement) {
  // Every |d| a 24-bit signed increment can have, on each axis being the largest.
  uint16_t got[kSkipCodes], want[kSkipCodes];
  for (int32_t d = 0; d <= (1 << 23); ++d) {
    const int32_t a = d, b = d / 3, c = -(d / 2);
    skip_table(a, b, c, got);
    before::skip_table(a, b, c, want);
    for (int s = 0; s < kSkipCodes; ++s) ASSERT_EQ(got[s], want[s]) << "d " << d << " code " << s;
  }
  skip_table(-(1 << 23), 5, 5, got);
  before::skip_table(-(1 << 23), 5, 5, want);
  for (int s = 0; s < kSkipCodes; ++s) EXPECT_EQ(got[s], want[s]);
}

TEST(Camera, FastSetupMatchesTheDivisionSetupFieldByField) {
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> u(-1, 1);
  const int dims[][3] = {{181, 217, 181}, {27, 22, 19}, {3, 3, 3}, {256, 256, 256}, {4, 40, 7}, {3, 200, 5}};
  int frames = 0;
  size_t rays = 0;
  for (const auto& d : dims) {
    for (int trial = 0; trial < 24; ++trial) {
      Camera cam;
      const glm::dvec3 c{(d[0] - 1) / 2.0, (d[1] - 1) / 2.0, (d[2] - 1) / 2.0};
      // Walk-throughs, nearby, far and very far eyes (|eye| up to 1e6).
      const double scale[] = {0.5, 0.5, 0.5, 0.5, 3.0, 3.0, 3.0, 3.0, 30.0, 300.0, 3000.0, 1e5};
      const double r = glm::length(c) * scale[trial % 12];
      cam.eye = c + glm::dvec3(u(rng), u(rng), u(rng)) * std::min(r, 9e5 / 1.8);
      cam.target = c + glm::dvec3(u(rng), u(rng), u(rng)) * (trial % 12 < 4 ? r : 0.3 * glm::length(c));
      cam.up = {u(rng), u(rng), u(rng)};
      cam.fov_deg = trial % 12 >= 9 ? 0.05 + (u(rng) + 1) : 20 + 60 * (u(rng) + 1) / 2;
      if (trial == 23) cam = default_camera(d[0], d[1], d[2]);
      try {
        validate_camera(cam);
      } catch (const Error&) {
        continue;
      }
      RaySettings s;
      s.width = 17 + 3 * trial;
      s.height = 13 + 2 * trial;
      s.block = 1 + trial % 9;
      const double steps[] = {0.95, 0.37, 2.5, 1.0 / 256, 16.0, 1.0};
      s.step = steps[trial % 6];
      s.cue_near = trial % 5 == 0 ? 0.2 : 1.0;
      s.cue_far = trial % 2 ? 0.0 : 0.5;
      s.jitter = trial % 4 < 2 ? 0.0 : (trial % 4 == 2 ? 1.0 : 0.3);
      s.threads = 1 + trial % 3;
      const FrameRays fr = setup_rays(cam, d[0], d[1], d[2], s);
      ASSERT_TRUE(same_rays(fr.rays, before::setup_rays(cam, d[0], d[1], d[2], s)))
          << "volume " << d[0] << "x" << d[1] << "x" << d[2] << " trial " << trial << " eye "
          << format_vec(cam.eye);
      rays += fr.rays.size();
      ++frames;
    }
  }
  EXPECT_GT(frames, 100);
  EXPECT_GT(rays, 50000u);
}

TEST(Camera, FastSetupMatchesOnCh2SizedFrames) {
  // The benchmark's frame (256x256 rays on a 181x217x181 volume) and walk-throughs.
  const Camera front = default_camera(181, 217, 181);
  Camera inside;
  inside.eye = {90.3, 120.7, 88.1};
  inside.target = {40, 10, 100};
  inside.up = {0.1, 0.2, 1};
  inside.fov_deg = 80;
  Camera corner;
  corner.eye = {-0.4, 216.5, 180.9};
  corner.target = {180, 0, 0};
  corner.up = {0, 0, 1};
  for (const Camera& cam : {front, inside, corner})
    for (double jitter : {0.0, 1.0}) {
      RaySettings s;
      s.jitter = jitter;
      s.threads = 2;
      const FrameRays fr = setup_rays(cam, 181, 217, 181, s);
      EXPECT_TRUE(same_rays(fr.rays, before::setup_rays(cam, 181, 217, 181, s))) << format_vec(cam.eye);
    }
}

namespace rbcvr {
// camera.cpp: setup_rays with the AVX-512 path allowed (where the CPU has it) or not.
FrameRays setup_rays_path(const Camera& cam, int nx, int ny, int nz, const RaySettings& s, bool vector);
}  // namespace rbcvr

TEST(Camera, VectorSetupMatchesTheScalarSetup) {
  // The 8-lane setup against the one-ray-at-a-time one, every field of every
  // ray, on many cameras, sizes that leave partial groups, steps and jitters.
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-1, 1);
  const int dims[][3] = {{181, 217, 181}, {27, 22, 19}, {3, 3, 3}, {256, 256, 256}, {5, 90, 7}};
  int frames = 0;
  size_t rays = 0;
  for (const auto& d : dims)
    for (int trial = 0; trial < 40; ++trial) {
      const glm::dvec3 c{(d[0] - 1) / 2.0, (d[1] - 1) / 2.0, (d[2] - 1) / 2.0};
      const double scale[] = {0.4, 0.8, 2.0, 5.0, 50.0, 4000.0, 2e5, 1.2};
      const double r = glm::length(c) * scale[trial % 8];
      Camera cam;
      cam.eye = c + glm::dvec3(u(rng), u(rng), u(rng)) * std::min(r, 5e5);
      cam.target = c + glm::dvec3(u(rng), u(rng), u(rng)) * (trial % 8 < 2 ? r : 0.2 * glm::length(c));
      cam.up = {u(rng), u(rng), u(rng)};
      cam.fov_deg = trial % 8 >= 5 ? 0.02 + (u(rng) + 1) : 10 + 150 * (u(rng) + 1) / 2;
      if (trial == 39) cam = default_camera(d[0], d[1], d[2]);
      try {
        validate_camera(cam);
      } catch (const Error&) {
        continue;
      }
      RaySettings s;
      s.width = 1 + 7 * trial;
      s.height = 1 + 5 * trial + trial % 3;
      s.block = 1 + trial % 11;
      const double steps[] = {0.95, 0.5, 3.7, 1.0 / 256, 16.0, 1.0, 0.013};
      s.step = steps[trial % 7];
      s.cue_near = trial % 3 == 0 ? 0.0 : 0.9;
      s.cue_far = trial % 2 ? 1.0 : 0.1;
      s.jitter = trial % 5 == 0 ? 0.0 : (trial % 5 == 1 ? 1.0 : 0.7);
      s.threads = 1 + trial % 3;
      const FrameRays v = setup_rays_path(cam, d[0], d[1], d[2], s, true);
      const FrameRays sc = setup_rays_path(cam, d[0], d[1], d[2], s, false);
      ASSERT_TRUE(same_rays(v.rays, sc.rays)) << "volume " << d[0] << "x" << d[1] << "x" << d[2] << " trial "
                                               << trial << " eye " << format_vec(cam.eye);
      rays += v.rays.size();
      ++frames;
    }
  EXPECT_GT(frames, 150);
  EXPECT_GT(rays, 200000u);
}
