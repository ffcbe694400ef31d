// RtlVu: one VerilatedContext and one Vrbcvr_vu per instance.
#include "sim/rtl/rtl_vu.hpp"

#include "Vrbcvr_vu.h"
#include "sim/rtl/verilated_harness.hpp"
#include "sim/rtl/vu_ports.hpp"

namespace rbcvr::sim {

namespace {
constexpr uint64_t kHalfPeriod = 5;  // trace time units per clock phase (10 a clock)
}  // namespace

struct RtlVu::Impl {
  VerilatedHarness<Vrbcvr_vu> h;
  uint64_t edges = 0;

  explicit Impl(const Options& opt) : h("rbcvr_vu", opt.seed, opt.trace_path, kHalfPeriod) {
    idle_inputs();
    h.settle();
  }

  void idle_inputs() { idle_vu_inputs(h.top()); }

  void clock() {
    h.clock();
    ++edges;
  }
};

RtlVu::RtlVu() : RtlVu(Options{}) {}

RtlVu::RtlVu(const Options& opt) : impl_(std::make_unique<Impl>(opt)) {
  if (opt.reset) reset();
}

RtlVu::~RtlVu() = default;
RtlVu::RtlVu(RtlVu&&) noexcept = default;
RtlVu& RtlVu::operator=(RtlVu&&) noexcept = default;

void RtlVu::reset() {
  impl_->idle_inputs();
  // The asynchronous reset acts on its falling edge; holding it across a
  // clock edge as well resets the unit whatever rst_ni's power-up value was.
  impl_->h.reset(1);
  ++impl_->edges;
  impl_->h.settle();
}

hls::VuOut RtlVu::out() const { return vu_outputs(impl_->h.top()); }

void RtlVu::tick(const hls::VuIn& in) {
  drive_vu_inputs(impl_->h.top(), in);
  impl_->clock();
}

uint64_t RtlVu::edges() const { return impl_->edges; }

}  // namespace rbcvr::sim
