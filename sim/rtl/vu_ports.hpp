// The ports of a verilated VU (rbcvr_vu, rbcvr_vu_fit: the same port list)
// as hls::Vu's VuIn/VuOut, one mapping for every model that has them.
// Included only by sim/rtl's .cpp files (no Verilated type leaks out).
#pragma once
#include <cstdint>

#include "hls/vu.hpp"

namespace rbcvr::sim {

// Drives the VU's inputs; the caller clocks.
template <class V>
void drive_vu_inputs(V& t, const hls::VuIn& in) {
  t.wr_valid_i = in.wr_valid;
  t.wr_addr_i = uint8_t(in.wr_addr.to_uint());
  t.wr_data_i = in.wr_data.to_uint();
  t.req_ready_i = in.req_ready;
  t.rsp_valid_i = in.rsp_valid;
  t.rsp_data_i = in.rsp_data.to_uint();
  t.prom_data_i = uint8_t(in.prom_data.to_uint());
  t.res_ready_i = in.res_ready;
}

template <class V>
hls::VuOut vu_outputs(const V& t) {
  constexpr int kAccBits = 20;    // each of res_acc_o's four accumulators
  constexpr int kCountBits = 12;  // each of res_count_o's counters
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

// Every input at 0 (before reset and between runs).
template <class V>
void idle_vu_inputs(V& t) {
  drive_vu_inputs(t, hls::VuIn{});
}

}  // namespace rbcvr::sim
