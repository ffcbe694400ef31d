#include "host_sw/golden/golden_backend.hpp"

#include <string>

#include "host_sw/common/parallel.hpp"
#include "host_sw/golden/golden_fast.hpp"
#include "host_sw/golden/golden_vu.hpp"

namespace rbcvr {
namespace {

// `fast` runs golden_fast.hpp (proved bit-identical to golden_ray by
// tests/test_render.cpp and tests/test_golden_fast.cpp); the readable
// golden_ray itself stays available as "golden-readable", the scalar fast
// path as "golden-scalar".
class GoldenBackend : public VuBackend {
 public:
  GoldenBackend(int threads, bool fast, FastKernel kernel, std::string name)
      : threads_(threads), fast_(fast), kernel_(kernel), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  RunStats run(const FrameSetup& setup, const std::vector<RayParams>& rays,
               std::vector<RayResult>& results) override {
    check_frame(setup);
    check_rays(rays);
    results.resize(rays.size());
    if (!fast_) {
      parallel_for(rays.size(), threads_, [&](size_t i) {
        results[i] = golden_ray(*setup.image, setup.weights, setup.frame, rays[i]);
      });
      return {};
    }
    // The kernels take rays from one queue in batches of consecutive rays
    // (with the host's 8x8 screen blocks, half blocks, whose rays share cache
    // blocks), so no thread idles before the frame's last batch.
    const FastImage img = make_fast_image(*setup.image);
    fast_golden_rays(img, setup.weights, setup.frame, rays.data(), results.data(), rays.size(), threads_, kernel_);
    return {};
  }

 private:
  int threads_;
  bool fast_;
  FastKernel kernel_;
  std::string name_;
};

}  // namespace

std::unique_ptr<VuBackend> make_golden_backend(int threads) {
  return std::make_unique<GoldenBackend>(threads, true, FastKernel::kAuto, "golden");
}

void register_golden_backends() {
  register_backend("golden", "the golden model, fast path (vector kernel where the CPU has one)",
                   [](const BackendOptions& o) { return make_golden_backend(o.threads); });
  register_backend("golden-scalar", "the golden model's fast path without vector instructions",
                   [](const BackendOptions& o) -> std::unique_ptr<VuBackend> {
                     return std::make_unique<GoldenBackend>(o.threads, true, FastKernel::kScalar, "golden-scalar");
                   });
  register_backend("golden-readable", "golden_ray itself, the readable specification",
                   [](const BackendOptions& o) -> std::unique_ptr<VuBackend> {
                     return std::make_unique<GoldenBackend>(o.threads, false, FastKernel::kAuto, "golden-readable");
                   });
}

}  // namespace rbcvr
