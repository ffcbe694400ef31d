// RtlVu: one VerilatedContext and one Vrbcvr_vu per instance.
#include "sim/rtl/rtl_vu.hpp"

#include "Vrbcvr_vu.h"
#include "sim/rtl/verilated_harness.hpp"

namespace rbcvr::sim {

namespace {
constexpr int kAccBits = 20;
constexpr int kCountBits = 12;
constexpr uint64_t kHalfPeriod = 5;  // trace time units per clock phase (10 a clock)
}  // namespace

struct RtlVu::Impl {
  VerilatedHarness<Vrbcvr_vu> h;
  uint64_t edges = 0;

  explicit Impl(const Options& opt) : h("rbcvr_vu", opt.seed, opt.trace_path, kHalfPeriod) {
    idle_inputs();
    h.settle();
  }

  void idle_inputs() {
    Vrbcvr_vu& t = h.top();
    t.wr_valid_i = 0;
    t.wr_addr_i = 0;
    t.wr_data_i = 0;
    t.req_ready_i = 0;
    t.rsp_valid_i = 0;
    t.rsp_data_i = 0;
    t.prom_data_i = 0;
    t.res_ready_i = 0;
  }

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

hls::VuOut RtlVu::out() const {
  const Vrbcvr_vu& t = impl_->h.top();
  hls::VuOut o;
  o.shadow_free = t.shadow_free_o;
  o.idle = t.idle_o;
  o.req_valid = t.req_valid_o;
  o.req_addr = t.req_addr_o;
  o.req_x = t.req_x_o;
  o.req_y = t.req_y_o;
  o.req_z = t.req_z_o;
  o.rsp_ready = t.rsp_ready_o;
  o.prom_addr = t.prom_addr_o;
  o.res_valid = t.res_valid_o;
  o.res_id = t.res_id_o;
  // res_acc_o is 80 bits, three 32-bit words, acc0 in the low 20 bits.
  for (int k = 0; k < hls::kMaterialsHw; ++k) {
    const int lsb = k * kAccBits;
    uint64_t v = uint64_t(t.res_acc_o[lsb / 32]) >> (lsb % 32);
    if (lsb % 32 + kAccBits > 32) v |= uint64_t(t.res_acc_o[lsb / 32 + 1]) << (32 - lsb % 32);
    o.res_acc[k] = hls::acc_t(v);
  }
  o.res_opaque = t.res_opaque_o;
  o.res_landed = t.res_landed_o;
  for (int k = 0; k < hls::kStatCounters; ++k)
    o.res_count[k] = hls::cnt_t(uint64_t(t.res_count_o) >> (k * kCountBits));
  o.err_mult_hazard = t.err_mult_hazard_o;
  o.err_protocol = t.err_protocol_o;
  return o;
}

void RtlVu::tick(const hls::VuIn& in) {
  Vrbcvr_vu& t = impl_->h.top();
  t.wr_valid_i = in.wr_valid;
  t.wr_addr_i = uint8_t(in.wr_addr.to_uint());
  t.wr_data_i = in.wr_data.to_uint();
  t.req_ready_i = in.req_ready;
  t.rsp_valid_i = in.rsp_valid;
  t.rsp_data_i = in.rsp_data.to_uint();
  t.prom_data_i = uint8_t(in.prom_data.to_uint());
  t.res_ready_i = in.res_ready;
  impl_->clock();
}

uint64_t RtlVu::edges() const { return impl_->edges; }

}  // namespace rbcvr::sim
