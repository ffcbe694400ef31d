// render --path FILE: a camera path for a walk-through, one camera a line
// (docs/rendering.md, "render --path"). Each field may be "-", meaning the
// field of the render's own camera (its flags or the default), so a line
// "- - - -" is the plain render's frame.
#pragma once
#include <string>
#include <vector>

#include "host_sw/render/camera.hpp"

namespace rbcvr::cli {

// One line of the file as written: a field left "-" is not set.
struct PathEntry {
  int line = 0;
  bool has_eye = false, has_target = false, has_up = false, has_fov = false;
  Camera given;  // the fields that are set
};

inline constexpr int kMaxPathFrames = 3600;  // as --orbit

// Reads and checks the syntax of every line; throws rbcvr::Error naming the
// file, the line and the field. At least one camera, at most kMaxPathFrames.
std::vector<PathEntry> read_camera_path(const std::string& path);

// The cameras of the entries over `base` (the render's camera), each checked
// by validate_camera; an invalid one is refused naming the file and line.
std::vector<Camera> resolve_camera_path(const std::string& path, const std::vector<PathEntry>& entries,
                                        const Camera& base);

}  // namespace rbcvr::cli
