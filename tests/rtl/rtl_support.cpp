// The RTL suites' share of tests/support.cpp: linked whole into every suite
// that links the Verilated models, it registers every back end, the RTL ones
// included, before main(), so those suites name "rtl" and "rtl-vu" as the
// others name "golden" and "hls".
#include "tests/rtl/rtl_support.hpp"

#include "sim/rtl/all_backends.hpp"

namespace rbcvr::test {

static const bool rtl_backends_registered = (register_all_backends(), true);

std::vector<std::string> registered_rtl_backends() {
  register_all_backends();
  std::vector<std::string> names;
  for (const std::string& n : backend_names())
    if (n.rfind("rtl", 0) == 0) names.push_back(n);
  return names;
}

}  // namespace rbcvr::test
