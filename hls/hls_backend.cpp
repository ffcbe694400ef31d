// The "hls" VuBackend (not synthesizable: the host side of the clocked unit).
#include "hls_backend.hpp"

#include <string>

#include "error.hpp"
#include "parallel.hpp"

namespace rbcvr {
namespace {

class HlsBackend : public VuBackend {
 public:
  HlsBackend(int threads, const hls::tb::IdealMemory::Config& mem) : threads_(threads), mem_(mem) {}
  std::string name() const override { return "hls"; }
  void run(const FrameSetup& setup, const std::vector<RayParams>& rays, std::vector<RayResult>& results) override {
    check_frame(setup);
    for (const RayParams& r : rays) {
      // The unit's raypoint counter and SRAM entries are 12 bits wide.
      if (r.N > kMaxRaypoints)
        throw Error("hls: ray " + std::to_string(r.id) + " has N = " + std::to_string(r.N) + " > 4095");
      for (int s = 0; s < kSkipCodes; ++s)
        if (r.m[s] < 1 || r.m[s] > kMaxRaypoints)
          throw Error("hls: ray " + std::to_string(r.id) + " has m[" + std::to_string(s) +
                      "] = " + std::to_string(r.m[s]) + ", not 1..4095");
    }
    results.assign(rays.size(), RayResult{});
    // Each chunk of rays runs on its own unit; a ray's result does not depend on
    // the rays before it, so the split (and the thread count) cannot change them.
    constexpr size_t kChunk = 256;
    const size_t chunks = (rays.size() + kChunk - 1) / kChunk;
    parallel_for(
        chunks, threads_,
        [&](size_t c) {
          const size_t begin = c * kChunk;
          const size_t n = std::min(kChunk, rays.size() - begin);
          hls::tb::RunStats stats;
          if (!hls::tb::run_rays(*setup.image, setup.weights, setup.frame, rays.data() + begin, n,
                                 results.data() + begin, mem_, &stats))
            throw Error("hls: the clocked unit did not finish its rays");
          if (stats.errors) throw Error("hls: the clocked unit raised an error flag");
        },
        1);
  }

 private:
  int threads_;
  hls::tb::IdealMemory::Config mem_;
};

}  // namespace

std::unique_ptr<VuBackend> make_hls_backend(int threads, const hls::tb::IdealMemory::Config& mem) {
  return std::make_unique<HlsBackend>(threads, mem);
}

void register_hls_backend() {
  register_backend("hls", [](int threads) { return make_hls_backend(threads); });
}

}  // namespace rbcvr
