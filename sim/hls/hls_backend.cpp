#include "sim/hls/hls_backend.hpp"

#include <algorithm>
#include <string>

#include "hls/vu.hpp"
#include "hls/vu_fit.hpp"
#include "host_sw/common/error.hpp"
#include "sim/chunked_backend.hpp"
#include "sim/hls/system_model.hpp"

namespace rbcvr::sim {

bool run_hls_rays(const RbcImage& img, const uint8_t* weights, const FrameParams& frame, const RayParams* rays,
                  size_t n, RayResult* results, const IdealMemory::Config& mem, UnitRunStats* stats,
                  uint64_t max_clocks) {
  hls::Vu vu;
  const UnitRunStats s = run_unit_rays(vu, img, weights, frame, rays, n, results, mem, max_clocks);
  if (stats) *stats = s;
  return s.finished;
}

}  // namespace rbcvr::sim

namespace rbcvr {
namespace {

// Stats = 2: visited and empty, the counts a result record carries, so the
// records are results.bin's (docs/formats.md).
using BoardVuTwin = hls::VuFit<2>;

// The clocked system model as a back end, of the card BackendOptions::card
// names: the board (its VU's HLS twin, its cache device's clocks, the host
// on the bus) or the k+1 card. Its Manhattan cache lives as long as the back
// end and is invalidated when the memory image changes (valid bits are
// cleared once per loaded volume, not per frame).
class HlsSystemBackend : public VuBackend {
 public:
  explicit HlsSystemBackend(const BackendOptions& o) : cache_(make_cache(CacheKind::kManhattan)) {
    if (o.card == "board") cfg_ = sim::SystemConfig::board(o.vus);
    else if (o.card == "k1") cfg_.vus = o.vus;
    else throw Error("hls-system: card '" + o.card + "' is not one of board, k1");
  }
  std::string name() const override { return "hls-system"; }
  RunStats run(const FrameSetup& setup, const std::vector<RayParams>& rays, std::vector<RayResult>& results) override {
    check_frame(setup);
    check_rays(rays);
    if (setup.image != loaded_) {
      cache_->invalidate();
      loaded_ = setup.image;
    }
    const sim::SystemStats s = sim::run_system(*setup.image, setup.weights, setup.frame, rays, *cache_, cfg_, &results);
    if (s.errors) throw Error("hls-system: a unit raised its error flag");
    return RunStats::of_card(s.clocks, s.fetches, s.hits, s.misses, s.bus_clocks);
  }

 private:
  sim::SystemConfig cfg_;
  std::unique_ptr<BlockCache> cache_;
  const RbcImage* loaded_ = nullptr;
};

}  // namespace

void register_hls_backends() {
  register_backend("hls", "the clocked HLS unit with an ideal memory (--memory-latency clocks a fetch)",
                   [](const BackendOptions& o) -> std::unique_ptr<VuBackend> {
                     return sim::make_chunked_backend("hls", o, [](size_t) { return hls::Vu(); });
                   });
  register_backend("hls-fit",
                   "the HLS twin of the board's 30 ns VU (k+3 clocks a raypoint) with an ideal memory "
                   "(--memory-latency clocks a fetch)",
                   [](const BackendOptions& o) -> std::unique_ptr<VuBackend> {
                     return sim::make_chunked_backend("hls-fit", o, [](size_t) { return BoardVuTwin(); });
                   });
  register_backend("hls-system",
                   "the clocked system model of a card (--card board|k1): 1-2 HLS units (--vus), Manhattan cache, PCI "
                   "line fills and, on the board, the host's rays and results on the bus; reports clocks",
                   [](const BackendOptions& o) -> std::unique_ptr<VuBackend> {
                     return std::make_unique<HlsSystemBackend>(o);
                   });
}

}  // namespace rbcvr
