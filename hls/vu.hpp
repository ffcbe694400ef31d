// The Visualization Unit (paper section 6.2, figures 11 and 12) as a clocked,
// synthesizable model: one call of tick() is one clock edge. All outputs are
// registers (out() returns the *_q values); tick() samples the inputs, computes
// every register's next value (*_d) from the current ones and the inputs, and
// then commits them, so several units can be evaluated in any order within a
// clock as long as all inputs are gathered from out() before anyone ticks.
//
// docs/hls_vu.md describes the ports, the register map, the pipeline and the
// clocks per raypoint class. The function is docs/design.md section 9, bit for bit
// the same as host_sw/golden_vu.hpp (tests/test_hls_*.cpp prove it).
//
// Synthesizable subset: bit-accurate types from bits.hpp, static arrays,
// bounded loops, no heap, no STL containers, no recursion, no exceptions, no
// virtual calls (checked by tests/test_hls_rules.cpp).
#pragma once
#include <cstdint>

#include "hls/bits.hpp"
#include "hls/vu_regmap.hpp"

namespace hls {

// --- Widths (docs/design.md sections 3, 8, 9) ------------------------------------
// Every width, register address and field comes from the one register map
// (rtl/regmap/rbcvr_regmap.json, generated into hls/vu_regmap.hpp and the
// Verilog's rbcvr_vu_pkg.vh).
using pos_t = uintw<kPosW>;            // 8.16 unsigned position, wraps
using inc_t = uintw<kIncW>;            // m[s] * dX modulo 2^24 (adding it wraps like a signed step)
using cue_t = uintw<kCueW>;            // depth-cue factor; only bits 15:8 are ever used, so 16 bits suffice
using cnt_t = uintw<kCntW>;            // raypoint counter and the per-ray statistics counters (<= N <= 4095)
using acc_t = uintw<kAccW>;            // saturating accumulator
using grey_t = uintw<kGreyW>;          // intensities, weights, depth-cue multiplier input
using elem_t = uintw<kElemW>;          // code element
using addr_t = uintw<kAddrW>;          // PCI byte address
using prom_addr_t = uintw<kPromAddrW>;
using regaddr_t = uintw<kRegAddrW>;

// --- Ports ------------------------------------------------------------------
struct VuIn {
  // Host register port: one posted write per clock.
  bool wr_valid = false;
  regaddr_t wr_addr;
  uintw<32> wr_data;
  // Code-element request channel: a transfer happens in a clock where
  // out().req_valid and req_ready are both high.
  bool req_ready = false;
  // Code-element response channel (the unit is always ready: rsp_ready = 1).
  bool rsp_valid = false;
  elem_t rsp_data;
  // Weight PROM: data for the address the unit presented in the previous clock.
  grey_t prom_data;
  // Result channel: a transfer happens when res_valid and res_ready are high.
  bool res_ready = false;
};

struct VuOut {
  bool shadow_free = true;  // the per-ray shadow registers may be written
  bool idle = true;         // no ray in progress
  // Code-element request: byte address base + 4*Omega and the cell coordinates
  // (the cache takes the block coordinates, cell >> 1, and the MDRP distance).
  bool req_valid = false;
  addr_t req_addr;
  uintw<8> req_x, req_y, req_z;
  bool rsp_ready = true;
  // Weight PROM address port.
  prom_addr_t prom_addr;
  // Result.
  bool res_valid = false;
  uintw<32> res_id;
  acc_t res_acc[kMaterialsHw];
  grey_t res_opaque;
  bool res_landed = false;
  cnt_t res_count[kStatCounters];  // visited, empty, discarded, below, full
  // Sticky error flags, never set in correct operation (tests check them).
  bool err_mult_hazard = false;  // two multiplier passes wanted in one clock
  bool err_protocol = false;     // a response arrived with no request outstanding
};

// The 8x8 -> 8 multiplier of the greyvalue processor, with rounding:
// (a*b + 128) >> 8. One instance; tick() uses it twice per full raypoint.
inline grey_t mul8r(grey_t a, grey_t b) {
  const uintw<16> p = a * b;          // full 16-bit product
  const uintw<17> r = p + uintw<8>(128);
  return grey_t(r >> 8);
}

// 20-bit saturating accumulate.
inline acc_t sat_add(acc_t acc, grey_t i) {
  const uintw<21> s = acc + i;
  return s > acc_t::max_value() ? acc_t(acc_t::max_value()) : acc_t(s);
}

// The element address of cell (x, y, z): base + 4*Omega, Omega of docs/design.md
// section 6 for per-axis widths bx, by, bz (2..8).
inline addr_t element_address(addr_t base, uintw<4> bx, uintw<4> by, uintw<4> bz, uintw<8> x, uintw<8> y,
                              uintw<8> z) {
  const uintw<3> sx = bx - 1, sy = by - 1, sz = bz - 1;  // high-part widths
  const uintw<8> ones = 0xFF;
  const uintw<7> xh = (x >> 1) & ~(ones << sx);
  const uintw<7> yh = (y >> 1) & ~(ones << sy);
  const uintw<7> zh = (z >> 1) & ~(ones << sz);
  uintw<23> omega = zh;
  omega = (omega << sy) | yh;
  omega = (omega << sx) | xh;
  omega = (omega << 2) | concat(z.slc<1>(0), y.slc<1>(0));
  const uintw<25> offset = uintw<25>(omega) << 2;
  return addr_t(base + offset);
}

// --- Blocks both VU variants are built of (hls::Vu, hls::VuFit) -------------
// Each is one module of rtl/vu that rbcvr_vu and rbcvr_vu_fit instantiate
// unchanged, so the two C++ units share it too.

// rbcvr_vu_regs: the per-frame registers, the per-ray shadow set with its
// START/pending handshake, and the increment-SRAM bank pointers (the RTL
// keeps one flip-flop, abank; wbank is always its complement).
struct HostRegs {
  addr_t base;
  uintw<4> bx, by, bz;
  grey_t threshold;
  cnt_t landing;
  uintw<2> prop[kMaterialsHw];
  uintw<32> sh_id;
  pos_t sh_x, sh_y, sh_z;
  cue_t sh_f;
  cnt_t sh_n;
  uintw<3> sh_octant;
  bool pending = false;    // shadow set complete, waiting for the unit
  uintw<1> wbank = 0;      // SRAM bank the host writes
  uintw<1> abank = 1;      // SRAM bank the active ray reads
};

// One entry of the increment SRAM (figure 12).
struct IncEntry {
  inc_t x, y, z;
  cue_t f;
  cnt_t m;
};

// rbcvr_inc_sram: two banks of 8 entries; one write port (one field a clock)
// and an asynchronous read port (a whole entry).
class IncSram {
 public:
  void reset();
  IncEntry read(uintw<1> bank, uintw<3> s) const;
  void write(uintw<1> bank, int s, int field, const uintw<32>& v);

 private:
  inc_t x_[2][kSkipEntries], y_[2][kSkipEntries], z_[2][kSkipEntries];
  cue_t f_[2][kSkipEntries];
  cnt_t m_[2][kSkipEntries];
};

// rbcvr_vu_regs' clock edge: a start (the unit takes the shadow set: pending
// clears, the banks swap) and the host's write of this clock. An SRAM write
// goes straight into `sram`, so the caller reads the SRAM first.
void host_regs(const HostRegs& q, HostRegs& d, const VuIn& in, bool start, IncSram& sram);

// rbcvr_ray_ctrl: the active ray, its end and the next start.
struct RayCtrl {
  bool running = false;
  uintw<32> id;
};
struct RayEdge {
  bool ending;  // the active ray's results go to the result register
  bool start;   // the shadow set becomes the active ray
};
// fetching: a request presented or outstanding (or in the sequencer's
// stages); busy: a raypoint in the greyvalue pipeline; res_free: the result
// register can take a result this clock.
RayEdge ray_ctrl(const RayCtrl& q, RayCtrl& d, bool pending, bool fetching, bool busy, bool res_free,
                 const uintw<32>& sh_id);

// rbcvr_vu_result: the result register and its valid/ready handshake.
struct ResultRegs {
  bool valid = false;
  uintw<32> id;
  acc_t acc[kMaterialsHw];
  grey_t opaque;
  bool landed = false;
  cnt_t count[kStatCounters];
};
// Empty, or emptied by this clock's transfer.
inline bool result_free(const ResultRegs& q, bool res_ready) { return !q.valid || res_ready; }
// The edge: the transfer, and the ending ray's values when `load`.
void vu_result(const ResultRegs& q, ResultRegs& d, bool res_ready, bool load, const uintw<32>& id,
               const acc_t acc[kMaterialsHw], grey_t opaque, bool landed, const cnt_t count[kStatCounters]);
// The result port's outputs.
void result_out(const ResultRegs& q, VuOut& o);

// rbcvr_prom_if's weight address D8 | g | b | a of element e at the raypoint
// (px, py, pz): D8 = D[7:0] or D[11:4] by X0 = px[16] (docs/design.md section 7).
inline prom_addr_t weight_address(const elem_t& e, const pos_t& px, const pos_t& py, const pos_t& pz) {
  const bool x0 = px[16];
  const grey_t d8 = x0 ? e.slc<8>(20) : e.slc<8>(16);
  prom_addr_t pa = 0;
  pa.set_slc(12, d8);
  pa.set_slc(8, pz.slc<4>(12));
  pa.set_slc(4, py.slc<4>(12));
  pa.set_slc(0, px.slc<4>(12));
  return pa;
}

// G0's decode of an element: empty (Cu = 0), discarded (its tag's material is
// neither opaque nor translucent), opaque.
struct ElemClass {
  bool empty, discard, opaque;
  uintw<2> tag;
};
inline ElemClass classify(const elem_t& e, const uintw<2> prop[kMaterialsHw]) {
  ElemClass c;
  c.tag = e.slc<2>(28);
  const uintw<2> p = prop[c.tag.to_int()];
  c.empty = e.slc<8>(0) == 0;
  c.discard = !c.empty && p != kPropOpaque && p != kPropTranslucent;
  c.opaque = p == kPropOpaque;
  return c;
}

class Vu {
 public:
  Vu() { reset(); }
  void reset();
  // Registered outputs of the current clock.
  VuOut out() const;
  // One clock edge.
  void tick(const VuIn& in);

 private:
  // One raypoint in the greyvalue pipeline.
  struct Stage {
    bool valid = false;
    bool empty = false;    // empty element (skip)
    bool discard = false;  // material invalid
    bool below = false;    // interpolated value under the threshold (from stage 2 on)
    bool opaque = false;   // material opaque (else translucent)
    uintw<2> tag;
    grey_t cu, dc;         // element fields (stages 0, 1)
    grey_t c;              // interpolated intensity (stage 2)
    grey_t i;              // depth-cued intensity (stage 3)
    grey_t cue;            // F[15:8] of the raypoint
    cnt_t r;               // raypoint counter value when the raypoint was issued
  };

  struct Regs {
    HostRegs regs;
    RayCtrl ray;
    // Active ray.
    uintw<3> octant;
    // Address sequencer: the raypoint being fetched.
    pos_t px, py, pz;
    cue_t f;
    cnt_t r;          // raypoints left, counting the one being fetched
    cnt_t limit;      // raypoints with r <= limit lie beyond the landing run
    bool req_valid;   // request presented, not yet accepted
    bool outstanding; // request accepted, response pending
    addr_t req_addr;
    uintw<8> req_x, req_y, req_z;
    // PROM address register and the greyvalue pipeline.
    prom_addr_t prom_addr;
    Stage st0, st1, st2, st3;
    // Greyvalue processor results.
    acc_t acc[kMaterialsHw];
    grey_t opq;
    bool landed;
    cnt_t count[kStatCounters];
    ResultRegs res;
    // Sticky errors.
    bool err_mult_hazard, err_protocol;
  };

  // The blocks of one clock edge, each named after its module in rtl/vu.
  void grey_proc(const Regs& q, Regs& d, const VuIn& in);
  void retire(const Regs& q, Regs& d);
  void addr_seq(const Regs& q, Regs& d, const VuIn& in);
  void prom_if(const Regs& q, Regs& d, const elem_t& e, const ElemClass& ec);
  void addr_seq_start(const Regs& q, Regs& d);

  Regs q_;
  IncSram sram_;  // written by the host port
};

}  // namespace hls
