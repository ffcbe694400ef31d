#include <algorithm>
#include <map>
#include <thread>

#include "error.hpp"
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

class GoldenBackend : public VuBackend {
 public:
  explicit GoldenBackend(int threads) : threads_(threads) {}
  std::string name() const override { return "golden"; }
  void run(const FrameSetup& setup, const std::vector<RayParams>& rays,
           std::vector<RayResult>& results) override {
    check_frame(setup);
    results.resize(rays.size());
    parallel_for(rays.size(), threads_, [&](size_t i) {
      results[i] = golden_ray(*setup.image, setup.weights, setup.frame, rays[i]);
    });
  }

 private:
  int threads_;
};

using Factory = std::unique_ptr<VuBackend> (*)(int);
std::map<std::string, Factory>& registry() {
  static std::map<std::string, Factory> r = {
      {"golden", [](int t) { return make_golden_backend(t); }},
  };
  return r;
}

}  // namespace

std::unique_ptr<VuBackend> make_golden_backend(int threads) {
  return std::make_unique<GoldenBackend>(threads);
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
