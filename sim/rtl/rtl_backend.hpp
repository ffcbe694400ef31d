// The Verilog RTL behind the VuBackend door (host_sw/backend/vu_backend.hpp):
//   "rtl"     the whole card (sim/rtl/rtl_system.hpp): one or two RTL VUs
//             (--vus), the cache controller and the PCI unit on a simulated
//             PCI bus with the host, host memory, arbiter and monitor; ray
//             set-up and results go over the bus. RunStats: clocks, fetches,
//             hits, misses, bus cycles (clocks the bus carried a transfer).
//             Options: vus, seed (randReset and power-up SRAM), trace_path.
//   "rtl-vu"  the RTL VU alone with an ideal memory of memory_latency clocks
//             (sim::run_clocked), chunks of rays spread over threads like "hls".
#pragma once

namespace rbcvr {

// Registers "rtl" and "rtl-vu"; call once before make_backend().
void register_rtl_backends();

}  // namespace rbcvr
