// The 30 ns Visualization Unit (rtl/vu_fit, module rbcvr_vu_fit: k + 3
// clocks a raypoint, docs/area.md "Beside the paper") under Verilator, behind
// the interface of hls::Vu (reset(), out(), tick(in)), so sim::run_clocked
// and the ideal memory drive it as they drive RtlVu. It is not clock for clock
// hls::Vu (its loop takes two clocks more): it renders the same rays.
// pImpl: no Verilator header leaks out of this file.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "hls/vu.hpp"

namespace rbcvr::sim {

class RtlVuFit {
 public:
  struct Options {
    // false: the variant measured for the XC4013, without the five
    // statistics counters (res_count is 0); true: with them (Stats = 1).
    bool stats = false;
    // Non-zero: registers and SRAM power up from randReset(2) with this seed.
    uint32_t seed = 0;
    std::string trace_path;  // an FST trace of every signal ("" = none)
    bool reset = true;       // reset in the constructor
  };

  RtlVuFit();
  explicit RtlVuFit(const Options& opt);
  ~RtlVuFit();
  RtlVuFit(RtlVuFit&&) noexcept;
  RtlVuFit& operator=(RtlVuFit&&) noexcept;

  // rst_ni low across a clock edge, then high again.
  void reset();
  // The registered outputs of the current clock.
  hls::VuOut out() const;
  // One clock: the inputs, then the rising edge.
  void tick(const hls::VuIn& in);
  // Rising edges since construction (reset clocks included).
  uint64_t edges() const;
  bool stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbcvr::sim
