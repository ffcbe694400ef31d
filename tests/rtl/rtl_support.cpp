// The RTL suites' share of tests/support.cpp: linked whole into every suite
// that links the Verilated models, it registers every back end, the RTL ones
// included, before main(), so those suites name "rtl" and "rtl-vu" as the
// others name "golden" and "hls".
#include "sim/rtl/all_backends.hpp"

namespace rbcvr::test {

static const bool rtl_backends_registered = (register_all_backends(), true);

}  // namespace rbcvr::test
