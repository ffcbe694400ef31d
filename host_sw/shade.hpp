// Gradient shading (paper section 2; docs/preprocessing.md, "Shading"): each
// material is shaded separately from the gradient of its own opacity field
// (central differences after a [1 2 1] smoothing), ambient plus diffuse light
// from directional lights at infinity, into one 8-bit intensity per voxel.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "classify.hpp"
#include "material_spec.hpp"
#include "volume.hpp"

namespace rbcvr {

struct ShadingOptions {
  int lights = 6;          // 0..16 directional lights
  double ambient = 0.15;   // 0..1
  // Key direction (towards the light), voxel coordinates. The default camera
  // looks from +y with +z up; the key comes from the viewer's upper left.
  glm::dvec3 key{0.4, 1.0, 0.6};
  double cone_deg = 40;    // with more than one light: lights on a cone around the key
  int threads = 0;
};

// |grad| (of the smoothed opacity, per voxel) at which a voxel counts fully as surface.
inline constexpr double kSurfaceGradient = 0.1;
// Diffuse term used for a region's homogeneous interior (no usable normal).
inline constexpr double kFlatDiffuse = 0.5;

// Unit vectors towards the lights. Throws rbcvr::Error on bad counts or a zero key.
std::vector<glm::dvec3> light_directions(const ShadingOptions& options);

// Diffuse term for unit normal n: sum of max(0, n.l), scaled so that a normal
// along the key gives 1, clamped to 1.
double diffuse_term(const glm::dvec3& n, const std::vector<glm::dvec3>& lights);

// The shaded scene: intensity = round(255 * opacity * shade) per voxel (surface
// mode: opacity times surface strength), tags as classified; removed voxels 0.
ShadedScene shade(const Classification& c, const std::vector<MaterialDef>& materials,
                  const ShadingOptions& options);

}  // namespace rbcvr
