// The "hls" VuBackend: every ray through the clocked Visualization Unit of
// vu.hpp with an ideal fixed-latency memory (not synthesizable).
#pragma once
#include <memory>

#include "vu_backend.hpp"
#include "vu_tb.hpp"

namespace rbcvr {

// Registers "hls" with register_backend(); call once before make_backend("hls").
// (A static registrar object in a static library may be dropped by the linker.)
void register_hls_backend();

// The backend with an explicit memory model (the registered one uses the default:
// a 2-clock memory, the paper's 60 ns cache hit).
std::unique_ptr<VuBackend> make_hls_backend(int threads = 0, const hls::tb::IdealMemory::Config& mem = {});

}  // namespace rbcvr
