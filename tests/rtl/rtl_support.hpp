// What the RTL suites share beside tests/support.hpp.
#pragma once
#include <string>
#include <vector>

namespace rbcvr::test {

// Every registered back end whose name starts with "rtl", registering every
// model first (so a suite may call it during static initialisation, before
// main()): the RTL conformance suites run over these names.
std::vector<std::string> registered_rtl_backends();

}  // namespace rbcvr::test
