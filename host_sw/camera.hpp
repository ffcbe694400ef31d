// The host's part of rendering (paper section 3): a perspective pinhole camera,
// rays clipped to the volume and set up in the fixed point of DESIGN.md
// section 8, linear depth cueing (paper figure 6), and the issue order of
// square screen blocks (section 10).
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "vu_types.hpp"

namespace rbcvr {

struct Camera {
  glm::dvec3 eye{0, 0, 0}, target{0, 0, 0}, up{0, 0, 1};  // voxel coordinates
  double fov_deg = 30;  // vertical field of view
};

struct RaySettings {
  int width = 256, height = 256;  // rays
  double step = 0.95;             // raypoint distance in grid units
  int block = 8;                  // square screen block edge, in rays
};

struct FrameRays {
  FrameParams frame;            // map, mdrp, width, height set; threshold, landing, materials left to the caller
  std::vector<RayParams> rays;  // issue order; rays that miss the volume are not issued
};

// Throws rbcvr::Error for NaN or infinite values, eye == target, a zero or
// out-of-range field of view, or up parallel to the view direction.
void validate_camera(const Camera& cam);

// A camera that frames the whole volume from the front.
Camera default_camera(int nx, int ny, int nz);

FrameRays setup_rays(const Camera& cam, int nx, int ny, int nz, const RaySettings& settings);

}  // namespace rbcvr
