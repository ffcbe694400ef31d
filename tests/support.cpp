#include "tests/support.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include "host_sw/preprocess/encoder.hpp"
#include "sim/rtl/all_backends.hpp"

namespace rbcvr::test {

// Every suite can name any back end: support is an OBJECT library, linked
// whole into each suite, so this runs before main(). It is built without
// the Verilated models; tests/rtl/rtl_support.cpp adds the RTL ones to the
// suites that link them.
static const bool backends_registered = (register_all_backends(), true);

namespace {

// Every folder temp_dir made, removed when the suite's process exits (not in
// a forked child, whose exit would pull them from under its parent).
// RBCVR_KEEP_TEMP=1 keeps them for a look after a failure.
class TempDirs {
 public:
  void add(const std::filesystem::path& dir) {
    std::lock_guard<std::mutex> lock(m_);
    dirs_.push_back(dir);
  }
  ~TempDirs() {
    const char* keep = std::getenv("RBCVR_KEEP_TEMP");
    if (::getpid() != owner_ || (keep && *keep && std::string(keep) != "0")) return;
    std::error_code ec;
    for (const auto& d : dirs_) std::filesystem::remove_all(d, ec);
  }

 private:
  std::mutex m_;
  std::vector<std::filesystem::path> dirs_;
  const pid_t owner_ = ::getpid();
};

TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}

}  // namespace

std::string temp_dir(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rbcvr_test_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  temp_dirs().add(dir);
  return dir.string();
}

static std::string template_path(const char* name) {
  const std::string p = std::string("/usr/share/mricron/templates/") + name;
  return std::filesystem::exists(p) ? p : "";
}
std::string ch2_path() { return template_path("ch2.nii.gz"); }
std::string aal_path() { return template_path("aal.nii.gz"); }

int run_command(const std::string& cmd, std::string* log) {
  std::FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buf;
  std::string out;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  if (log) *log = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

BallFrame ball_frame() {
  const int n = 32;
  ShadedScene scene{Volume8(n, n, n), Volume8(n, n, n)};
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        if ((x - 16) * (x - 16) + (y - 16) * (y - 16) + (z - 16) * (z - 16) < 100) scene.intensity(x, y, z) = 180;
  BallFrame b;
  b.img = encode_rbc(scene, 3);
  b.frame.map = b.img.map;
  b.frame.threshold = 100;
  b.frame.landing_run = 4;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i) {
      RayParams r;
      r.id = uint32_t(j * 24 + i);
      r.X = uint32_t(4 + i) << 16;
      r.Y = uint32_t(4 + j) << 16;
      r.Z = 0x8000;
      r.dX = 0x0400;
      r.dY = 0x0200;
      r.dZ = 0xF333;
      r.N = 30;
      r.F0 = 0xFFFF;
      r.dF = -0x400;
      r.octant = octant_of(r.dX, r.dY, r.dZ);
      skip_table(r.dX, r.dY, r.dZ, r.m);
      b.rays.push_back(r);
    }
  return b;
}

}  // namespace rbcvr::test
