// Shared fixtures for the suites: where the data lives, temporary directories,
// the default scene and small helpers that several suites need.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "host_sw/common/error.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "host_sw/formats/vu_types.hpp"

namespace rbcvr::test {

inline std::string data_path(const std::string& rel) { return std::string(RBCVR_TEST_DATA) + "/" + rel; }
inline std::string vectors_dir(const std::string& frame) { return data_path("vectors/" + frame); }

// A fresh empty directory under the build tree, unique to the calling test.
std::string temp_dir(const std::string& tag);

// The mricron head (ch2.nii.gz), or "" when the package is not installed.
std::string ch2_path();
std::string aal_path();

// Runs a shell command and returns its exit status; its output goes to `log`.
int run_command(const std::string& cmd, std::string* log = nullptr);

// Calls f(x, y, z, r) for every voxel of an n x n x n grid, r being its
// distance from (c, c, c): the loop of the suites' radial test scenes.
template <class F>
void for_each_voxel_radius(int n, double c, F&& f) {
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) f(x, y, z, std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c)));
}

// The timing suites' traced frame: a ball (radius 10, intensity 180) in a
// 32^3 volume, threshold 100, landing run 4, and 24 x 24 parallel oblique
// rays of 30 raypoints through it.
struct BallFrame {
  RbcImage img;
  FrameParams frame;
  std::vector<RayParams> rays;
};
BallFrame ball_frame();

// The message of the rbcvr::Error that f() throws, or "(no error)".
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace rbcvr::test
