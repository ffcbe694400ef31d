// RtlVuFit: one VerilatedHarness around Vrbcvr_vu_fit (Stats = 0) or
// Vrbcvr_vu_fit_stats (Stats = 1); both have rbcvr_vu's ports.
#include "sim/rtl/rtl_vu_fit.hpp"

#include "Vrbcvr_vu_fit.h"
#include "Vrbcvr_vu_fit_stats.h"
#include "sim/rtl/verilated_harness.hpp"
#include "sim/rtl/vu_ports.hpp"

namespace rbcvr::sim {

namespace {
constexpr uint64_t kHalfPeriod = 5;
}  // namespace

// The two verilated variants differ only in their type, so the model is
// reached through this small interface.
struct RtlVuFit::Impl {
  virtual ~Impl() = default;
  virtual void reset() = 0;
  virtual hls::VuOut out() const = 0;
  virtual void tick(const hls::VuIn& in) = 0;
  virtual bool stats() const = 0;
  uint64_t edges = 0;
};

namespace {

template <class V>
struct ModelImpl final : RtlVuFit::Impl {
  VerilatedHarness<V> h;
  bool has_stats;

  ModelImpl(const RtlVuFit::Options& opt)
      : h("rbcvr_vu_fit", opt.seed, opt.trace_path, kHalfPeriod), has_stats(opt.stats) {
    idle_inputs();
    h.settle();
  }

  void idle_inputs() { idle_vu_inputs(h.top()); }

  void reset() override {
    idle_inputs();
    h.reset(1);
    ++edges;
    h.top().clk_i = 0;
    h.top().eval();
  }

  hls::VuOut out() const override { return vu_outputs(h.top()); }

  void tick(const hls::VuIn& in) override {
    drive_vu_inputs(h.top(), in);
    h.clock();
    ++edges;
  }

  bool stats() const override { return has_stats; }
};

std::unique_ptr<RtlVuFit::Impl> make_impl(const RtlVuFit::Options& opt) {
  if (opt.stats) return std::make_unique<ModelImpl<Vrbcvr_vu_fit_stats>>(opt);
  return std::make_unique<ModelImpl<Vrbcvr_vu_fit>>(opt);
}

}  // namespace

RtlVuFit::RtlVuFit() : RtlVuFit(Options{}) {}

RtlVuFit::RtlVuFit(const Options& opt) : impl_(make_impl(opt)) {
  if (opt.reset) reset();
}

RtlVuFit::~RtlVuFit() = default;
RtlVuFit::RtlVuFit(RtlVuFit&&) noexcept = default;
RtlVuFit& RtlVuFit::operator=(RtlVuFit&&) noexcept = default;

void RtlVuFit::reset() { impl_->reset(); }
hls::VuOut RtlVuFit::out() const { return impl_->out(); }
void RtlVuFit::tick(const hls::VuIn& in) { impl_->tick(in); }
uint64_t RtlVuFit::edges() const { return impl_->edges; }
bool RtlVuFit::stats() const { return impl_->stats(); }

}  // namespace rbcvr::sim
