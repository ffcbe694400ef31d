// The host's part of rendering (paper section 3): a perspective pinhole camera,
// rays clipped to the volume and set up in the fixed point of docs/design.md
// section 8, linear depth cueing (paper figure 6), and the issue order of
// square screen blocks (section 10). docs/rendering.md describes the conventions.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "host_sw/formats/vu_types.hpp"

namespace rbcvr {

struct Camera {
  glm::dvec3 eye{0, 0, 0}, target{0, 0, 0}, up{0, 0, 1};  // voxel coordinates
  double fov_deg = 30;  // vertical field of view
};

// The order the host issues rays in (docs/design.md 10: square screen blocks, not
// scanlines). kBlocks: `block` x `block` squares in raster order, raster order
// inside a square. kHilbert: the whole screen along a Hilbert curve, which
// finishes every aligned square of 2^k x 2^k rays before it leaves it, so each
// ray's successor is a neighbour: what a cache shared by two VUs taking rays in
// turn wants (docs/rendering.md measures both).
enum class RayOrder { kBlocks, kHilbert };
const char* ray_order_name(RayOrder o);
RayOrder parse_ray_order(const std::string& name);  // "blocks" | "hilbert"; throws rbcvr::Error

struct RaySettings {
  int width = 256, height = 256;  // rays
  double step = 0.95;             // raypoint distance in grid units
  int block = 8;                  // square screen block edge, in rays
  RayOrder order = RayOrder::kBlocks;
  // Linear depth cueing (paper figure 6): the cue factor is cue_near at the
  // point of the volume nearest the eye and cue_far at the farthest, 1.0 being
  // F = 65535 (the multiplier sees F >> 8 = 255).
  double cue_near = 1.0, cue_far = 0.35;
  // 0: raypoint k of every ray at distance k * step from the eye. j > 0: ray
  // (x, y) starts its grid j * dither_phase(x, y) of a step further out.
  double jitter = 0;
  int threads = 0;  // host threads for the setup (0 = all cores); rays do not depend on it
};

struct FrameRays {
  FrameParams frame;            // map, mdrp, width, height set; threshold, landing, materials left to the caller
  std::vector<RayParams> rays;  // issue order; rays that miss the volume are not issued
};

// Throws rbcvr::Error for NaN or infinite values, eye == target, a zero or
// out-of-range field of view, or up parallel to the view direction.
void validate_camera(const Camera& cam);
// Throws rbcvr::Error for a bad image size, step, block or cue factor.
void validate_settings(const RaySettings& settings);

// A camera that frames the whole volume from the front: the eye on the +y side
// looking towards -y, up = +z. For a NIfTI volume in RAS voxel order (ch2 and
// the MNI templates) that is the face, upright, as seen by someone facing it.
Camera default_camera(int nx, int ny, int nz);

// The paper's views (figure 14, Table 1), used by table1, the sweep's scenes
// and the benchmarks: the far view frames the whole volume (default_camera);
// the magnified view looks at the same target from the same side with a 2.5x
// narrower field; the sweep moves the eye from twice the far distance to the
// volume's centre, looking the same way (steps >= 2).
Camera far_view(int nx, int ny, int nz);
Camera magnified_view(int nx, int ny, int nz);
std::vector<Camera> sweep_views(int nx, int ny, int nz, int steps);

FrameRays setup_rays(const Camera& cam, int nx, int ny, int nz, const RaySettings& settings);
// The same into `out`, whose memory is reused (a walk-through or a viewer
// renders frame after frame into one FrameRays without allocating).
void setup_rays(const Camera& cam, int nx, int ny, int nz, const RaySettings& settings, FrameRays& out);

// --- Pieces of setup_rays, public for tests and for the float ref renderer --

// The camera's orthonormal basis: forward, right (screen +x) and up (screen -y).
struct CameraBasis {
  glm::dvec3 forward, right, up;
  double tan_half_fov = 0;
};
CameraBasis camera_basis(const Camera& cam);

// Unit direction of the primary ray through the centre of pixel (px, py);
// py = 0 is the top row.
glm::dvec3 pixel_direction(const CameraBasis& basis, int width, int height, int px, int py);

// A 4x4 ordered-dither (Bayer) phase in (0, 1) for pixel (x, y).
double dither_phase(int x, int y);

// Ray ids (y * width + x) in issue order: square blocks of `block` x `block`
// rays in raster order of blocks, raster order inside a block.
std::vector<uint32_t> block_order(int width, int height, int block);
// Ray ids in the issue order of `order` (block_order for kBlocks).
std::vector<uint32_t> issue_order(int width, int height, int block, RayOrder order);

// Distances from `eye` to the nearest and the farthest point of the box
// [0, n-1]^3 (the nearest is 0 for an eye inside the volume).
void volume_depth_range(const glm::dvec3& eye, int nx, int ny, int nz, double& nearest, double& farthest);

// Block coordinates of the cache block nearest the eye (docs/design.md section 10).
void nearest_block(const glm::dvec3& eye, int nx, int ny, int nz, uint8_t mdrp[3]);

// True when every raypoint k = 0..N-1 of the ray, X + k*dX etc. computed in
// 64-bit integers, lies in 0 <= coordinate < (n-1) << 16, and 0 <= F < 65536.
bool ray_inside(const RayParams& ray, int nx, int ny, int nz);

std::string format_vec(const glm::dvec3& v);  // "(x, y, z)" for messages
std::string format_num(double v);             // "%g"

}  // namespace rbcvr
