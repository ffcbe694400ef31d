// The Verilator set-up every RTL wrapper of sim/rtl shares: one
// VerilatedContext per model, randomised power-up values when seeded
// (randReset(2), so reset bugs show), an optional FST trace, and the clock.
// Included only by sim/rtl's .cpp files: the wrappers' headers stay free of
// Verilated types (pImpl), so no caller sees this.
#pragma once
#include <verilated.h>
#include <verilated_fst_c.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "host_sw/common/error.hpp"
#include "sim/rtl/coverage_dump.hpp"
#include "sim/pci/pci_signals.hpp"

namespace rbcvr::sim {

// A model whose edge detector can be primed: Verilator 5's scheduler keeps
// the last sampled clk_i in its root (the caller includes the model's
// V..___024root.h for this to hold; else the harness keeps two evals a clock).
template <class V>
concept PrimableClock = requires(V& t) { t.rootp->__Vtrigrprev__TOP__clk_i = 0; };

// V is a verilated model with clk_i and rst_ni.
template <class V>
class VerilatedHarness {
 public:
  // True when clock() can take a period in one eval (see clock()).
  static constexpr bool kOneEvalClock = PrimableClock<V>;

  // half_period: trace time units per clock phase.
  VerilatedHarness(const char* name, uint32_t seed, const std::string& trace_path, uint64_t half_period)
      : ctx_(std::make_unique<VerilatedContext>()), half_period_(half_period) {
    // The model's constructor draws its initial values from the thread's
    // context, so this context must be the thread's one while it is built.
    Verilated::threadContextp(ctx_.get());
    ctx_->randReset(seed ? 2 : 0);
    if (seed) ctx_->randSeed(int(seed & 0x7FFFFFFFu));
    if (!trace_path.empty()) ctx_->traceEverOn(true);
    top_ = std::make_unique<V>(ctx_.get(), name);
    if (!trace_path.empty()) {
      fst_ = std::make_unique<VerilatedFstC>();
      top_->trace(fst_.get(), 99);
      fst_->open(trace_path.c_str());
      if (!fst_->isOpen()) throw Error(trace_path + ": cannot open the FST trace for writing");
    }
  }
  ~VerilatedHarness() {
    if (fst_) fst_->close();
    top_->final();
#if defined(RBCVR_COVERAGE_DUMP)
    coverage_dump(*ctx_, top_->name());
#endif
    fst_.reset();
    top_.reset();
    // Verilator keeps the thread's context as a bare pointer; leave none
    // pointing at this one once it is gone (the default context takes over).
    if (Verilated::threadContextp() == ctx_.get()) Verilated::threadContextp(nullptr);
  }
  VerilatedHarness(const VerilatedHarness&) = delete;
  VerilatedHarness& operator=(const VerilatedHarness&) = delete;

  // Arguments the model's $value$plusargs read ("+name=value"): set them
  // before the first eval, which runs the initial blocks.
  void plusargs(const std::vector<std::string>& args) {
    std::vector<const char*> argv{"rbcvr"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    ctx_->commandArgs(int(argv.size()), argv.data());
  }

  V& top() { return *top_; }
  const V& top() const { return *top_; }

  // Clock low, reset released, settled: call once the inputs are idle.
  void settle() {
    top_->clk_i = 0;
    top_->rst_ni = 1;
    top_->eval();
  }

  // One clock period: the falling then the rising edge, each dumped.
  // Without a trace, with RST# held high and a model that has only rising
  // clk_i and falling rst_ni triggers (every model RtlSystem runs; the caller
  // enables it with one_eval), the falling edge's eval only settles the
  // input logic, which the rising edge's eval settles again from the same
  // inputs: it is skipped, and the rising edge is had by priming the edge
  // detector with clk_i low. Same state and outputs after every clock
  // (tests/rtl/test_rtl_system.cpp runs frames both ways); the trace time
  // advances the same.
  void clock() {
    if constexpr (kOneEvalClock) {
      if (one_eval_ && !fst_ && top_->rst_ni) {
        top_->rootp->__Vtrigrprev__TOP__clk_i = 0;
        top_->clk_i = 1;
        top_->eval();
        ctx_->timeInc(2 * half_period_);
        return;
      }
    }
    top_->clk_i = 0;
    top_->eval();
    if (fst_) fst_->dump(ctx_->time());
    ctx_->timeInc(half_period_);
    top_->clk_i = 1;
    top_->eval();
    if (fst_) fst_->dump(ctx_->time());
    ctx_->timeInc(half_period_);
  }

  // rst_ni low across `edges` clocks (the caller has made the inputs idle).
  void reset(int edges) {
    top_->rst_ni = 0;
    for (int i = 0; i < edges; ++i) clock();
    top_->rst_ni = 1;
    top_->eval();
  }

  // Lets clock() take one eval a period where it can (kOneEvalClock).
  void one_eval(bool on) { one_eval_ = on; }

 private:
  bool one_eval_ = false;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<V> top_;
  std::unique_ptr<VerilatedFstC> fst_;
  uint64_t half_period_;
};

// The PCI pins of a verilated unit or card (ad_i/ad_o/ad_oe_o, ...), one
// mapping for every model that has them.
template <class V>
void drive_pci_inputs(V& t, const pci::Signals& s) {
  t.ad_i = s.ad;
  t.cbe_i = s.cbe & 0xFu;
  t.par_i = s.par;
  t.frame_n_i = s.frame_n;
  t.irdy_n_i = s.irdy_n;
  t.trdy_n_i = s.trdy_n;
  t.devsel_n_i = s.devsel_n;
  t.stop_n_i = s.stop_n;
}

template <class V>
pci::Drive pci_outputs(const V& t) {
  pci::Drive d;
  d.ad = t.ad_o;
  d.cbe = uint8_t(t.cbe_o);
  d.par = t.par_o;
  d.frame_n = t.frame_n_o;
  d.irdy_n = t.irdy_n_o;
  d.trdy_n = t.trdy_n_o;
  d.devsel_n = t.devsel_n_o;
  d.stop_n = t.stop_n_o;
  d.perr_n = t.perr_n_o;
  // Each enable into its line's bit, without branches (every clock, for
  // every card).
  auto on = [](auto oe, pci::Line l) { return uint16_t(uint16_t(oe & 1u) << l); };
  d.oe = uint16_t(on(t.ad_oe_o, pci::kAd) | on(t.cbe_oe_o, pci::kCbe) | on(t.par_oe_o, pci::kPar) |
                  on(t.frame_oe_o, pci::kFrame) | on(t.irdy_oe_o, pci::kIrdy) | on(t.trdy_oe_o, pci::kTrdy) |
                  on(t.devsel_oe_o, pci::kDevsel) | on(t.stop_oe_o, pci::kStop) | on(t.perr_oe_o, pci::kPerr));
  return d;
}

}  // namespace rbcvr::sim
