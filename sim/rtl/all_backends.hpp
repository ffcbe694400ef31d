// Every model's back ends behind the VuBackend door, registered in one call:
// golden (host_sw/golden), the HLS units and the clocked system model (sim/hls),
// and, in a build that links the Verilated models (RBCVR_HAVE_RTL), the RTL
// card and the RTL unit (sim/rtl). The CLI and every test suite call this,
// so a new back end is registered in one place. It lives in sim/rtl, the one
// layer that may include all three.
#pragma once
#include "host_sw/golden/golden_backend.hpp"
#include "sim/hls/hls_backend.hpp"
#ifdef RBCVR_HAVE_RTL
#include "sim/rtl/rtl_backend.hpp"
#endif

namespace rbcvr {

// static: each translation unit gets the version its RBCVR_HAVE_RTL says, so
// one built with Verilator and one without never share a definition.
static inline void register_all_backends() {
  register_golden_backends();
  register_hls_backends();
#ifdef RBCVR_HAVE_RTL
  register_rtl_backends();
#endif
}

}  // namespace rbcvr
