// The golden model behind the VuBackend door: "golden" (the fast path of
// golden_fast.hpp, vector kernel where the CPU has one), "golden-scalar" (the
// fast path without vectors) and "golden-readable" (golden_ray itself). All
// three are proved bit-identical to golden_ray by the tests.
#pragma once
#include <memory>

#include "host_sw/backend/vu_backend.hpp"

namespace rbcvr {

// Registers the three golden back ends; call once before make_backend().
void register_golden_backends();

// The default golden back end on `threads` host threads (0 = all cores).
std::unique_ptr<VuBackend> make_golden_backend(int threads = 0);

}  // namespace rbcvr
