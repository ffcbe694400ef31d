// RtlVuFit: one VerilatedHarness around Vrbcvr_vu_fit (Stats = 0) or
// Vrbcvr_vu_fit_stats (Stats = 1); both have rbcvr_vu's ports.
#include "sim/rtl/rtl_vu_fit.hpp"

#include "Vrbcvr_vu_fit.h"
#include "Vrbcvr_vu_fit_stats.h"
#include "sim/rtl/verilated_harness.hpp"

namespace rbcvr::sim {

namespace {
constexpr int kAccBits = 20;
constexpr int kCountBits = 12;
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

  void idle_inputs() {
    V& t = h.top();
    t.wr_valid_i = 0;
    t.wr_addr_i = 0;
    t.wr_data_i = 0;
    t.req_ready_i = 0;
    t.rsp_valid_i = 0;
    t.rsp_data_i = 0;
    t.prom_data_i = 0;
    t.res_ready_i = 0;
  }

  void reset() override {
    idle_inputs();
    h.reset(1);
    ++edges;
    h.top().clk_i = 0;
    h.top().eval();
  }

  hls::VuOut out() const override {
    const V& t = h.top();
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

  void tick(const hls::VuIn& in) override {
    V& t = h.top();
    t.wr_valid_i = in.wr_valid;
    t.wr_addr_i = uint8_t(in.wr_addr.to_uint());
    t.wr_data_i = in.wr_data.to_uint();
    t.req_ready_i = in.req_ready;
    t.rsp_valid_i = in.rsp_valid;
    t.rsp_data_i = in.rsp_data.to_uint();
    t.prom_data_i = uint8_t(in.prom_data.to_uint());
    t.res_ready_i = in.res_ready;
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
