#include <algorithm>
#include <map>
#include <thread>

#include "error.hpp"
#include "golden_fast.hpp"
#include "golden_vu.hpp"
#include "parallel.hpp"
#include "vu_backend.hpp"

namespace rbcvr {

void check_frame(const FrameSetup& s) {
  if (!s.image || !s.weights) throw Error("frame: no memory image or weight table");
  const AddressMap& m = s.image->map;
  if (s.frame.map.bx != m.bx || s.frame.map.by != m.by || s.frame.map.bz != m.bz)
    throw Error("frame: bits [" + std::to_string(s.frame.map.bx) + "," + std::to_string(s.frame.map.by) +
                "," + std::to_string(s.frame.map.bz) + "] do not match the image's [" +
                std::to_string(m.bx) + "," + std::to_string(m.by) + "," + std::to_string(m.bz) + "]");
  if (s.frame.landing_run > kInfiniteLanding)
    throw Error("frame: landing_run " + std::to_string(s.frame.landing_run) + " exceeds 4095");
  for (int t = 0; t < kMaterials; ++t)
    if (s.frame.materials[t] > kReserved)
      throw Error("frame: material " + std::to_string(t) + " property " +
                  std::to_string(s.frame.materials[t]) + " is not 0..3");
}

namespace {

// The golden model on the host's cores. `fast` runs golden_fast.hpp (proved
// bit-identical to golden_ray by tests/test_render.cpp and
// tests/test_golden_fast.cpp); the readable golden_ray itself stays available
// as backend "golden-readable", the scalar fast path as "golden-scalar".
class GoldenBackend : public VuBackend {
 public:
  GoldenBackend(int threads, bool fast, FastKernel kernel = FastKernel::kAuto, std::string name = "golden")
      : threads_(threads), fast_(fast), kernel_(kernel), name_(fast ? name : "golden-readable") {}
  std::string name() const override { return name_; }
  void run(const FrameSetup& setup, const std::vector<RayParams>& rays,
           std::vector<RayResult>& results) override {
    check_frame(setup);
    results.resize(rays.size());
    if (!fast_) {
      parallel_for(rays.size(), threads_, [&](size_t i) {
        results[i] = golden_ray(*setup.image, setup.weights, setup.frame, rays[i]);
      });
      return;
    }
    // The kernels take rays from one queue in batches of consecutive rays
    // (with the host's 8x8 screen blocks, half blocks, whose rays share cache
    // blocks), so no thread idles before the frame's last batch.
    const FastImage img = make_fast_image(*setup.image);
    fast_golden_rays(img, setup.weights, setup.frame, rays.data(), results.data(), rays.size(), threads_, kernel_);
  }

 private:
  int threads_;
  bool fast_;
  FastKernel kernel_;
  std::string name_;
};

using Factory = std::unique_ptr<VuBackend> (*)(int);
std::map<std::string, Factory>& registry() {
  static std::map<std::string, Factory> r = {
      {"golden", [](int t) { return make_golden_backend(t); }},
      {"golden-readable", [](int t) -> std::unique_ptr<VuBackend> { return std::make_unique<GoldenBackend>(t, false); }},
      {"golden-scalar", [](int t) -> std::unique_ptr<VuBackend> {
         return std::make_unique<GoldenBackend>(t, true, FastKernel::kScalar, "golden-scalar");
       }},
  };
  return r;
}

}  // namespace

std::unique_ptr<VuBackend> make_golden_backend(int threads) {
  return std::make_unique<GoldenBackend>(threads, true);
}

void register_backend(const std::string& name, Factory factory) { registry()[name] = factory; }

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
  for (const auto& kv : registry()) names.push_back(kv.first);
  return names;
}

std::unique_ptr<VuBackend> make_backend(const std::string& name, int threads) {
  auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : backend_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown backend '" + name + "' (known: " + known + ")");
  }
  return it->second(threads);
}

}  // namespace rbcvr
