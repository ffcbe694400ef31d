// The Visualization Unit's clock edge. docs/hls_vu.md has the pipeline:
//
//   clock  c    AS   request (address, cell) on the element port
//          c+k  AS   response sampled: skip code -> increment SRAM -> next
//                    position, F, counter; next request registered;
//                G0  element decoded into stage 0, material RAM read, weight
//                    address assembled into the PROM address register
//   c+k+1  G1   PROM reads (stage 1 waits for its data)
//   c+k+2  G2   multiplier pass 1: C = Cu - (w*dC+128)>>8, threshold compare
//   c+k+3  G3   multiplier pass 2: I = (C*cue+128)>>8
//   c+k+4  RT   retire: accumulate / opaque max / landing, statistics
//
// k is the memory latency (>= 1 clock); the next request is presented in
// clock c+k+1, so a raypoint occupies the address loop k+1 clocks whatever
// its class, and the greyvalue stages of one raypoint overlap the fetch of
// the next.
#include "hls/vu.hpp"

// The #pragma HLS lines are for an HLS tool; CMakeLists.txt compiles hls/ with
// -Wno-unknown-pragmas so that a C++ compiler ignores them quietly.

namespace hls {

// --- Shared blocks --------------------------------------------------------

void IncSram::reset() {
  for (int b = 0; b < 2; ++b) {
    for (int s = 0; s < kSkipEntries; ++s) {
      x_[b][s] = 0;
      y_[b][s] = 0;
      z_[b][s] = 0;
      f_[b][s] = 0;
      m_[b][s] = 1;
    }
  }
}

IncEntry IncSram::read(uintw<1> bank, uintw<3> s) const {
  const int b = bank.to_int(), i = s.to_int();
  IncEntry e;
  e.x = x_[b][i];
  e.y = y_[b][i];
  e.z = z_[b][i];
  e.f = f_[b][i];
  e.m = m_[b][i];
  return e;
}

void IncSram::write(uintw<1> bank, int s, int field, const uintw<32>& v) {
  const int b = bank.to_int();
  if (field == kIncX) x_[b][s] = v;
  if (field == kIncY) y_[b][s] = v;
  if (field == kIncZ) z_[b][s] = v;
  if (field == kIncF) f_[b][s] = v;
  if (field == kIncM) m_[b][s] = v;
}

// A write to the shadow set (ray registers, START, SRAM), taken only while no
// start is pending.
static void shadow_write(const HostRegs& q, HostRegs& d, int a, const uintw<32>& v, IncSram& sram) {
  if (a == kRegId) {
    d.sh_id = v;
  } else if (a == kRegX) {
    d.sh_x = v;
  } else if (a == kRegY) {
    d.sh_y = v;
  } else if (a == kRegZ) {
    d.sh_z = v;
  } else if (a == kRegF0) {
    d.sh_f = v;
  } else if (a == kRegCount) {
    d.sh_n = v.slc<kRegCountNW>(kRegCountNLsb);
    d.sh_octant = v.slc<kRegCountOctantW>(kRegCountOctantLsb);
  } else if (a == kRegStart) {
    d.pending = true;
  } else if (a >= kRegIncBase) {
    // One SRAM write port; the bank written is never the bank being read.
    const int s = (a - kRegIncBase) >> 3;
    const int field = (a - kRegIncBase) & 7;
    if (s < kSkipEntries) sram.write(q.wbank, s, field, v);
  }
}

void host_regs(const HostRegs& q, HostRegs& d, const VuIn& in, bool start, IncSram& sram) {
  if (start) {
    d.pending = false;
    d.abank = q.wbank;
    d.wbank = q.abank;
  }
  if (!in.wr_valid) return;
  const int a = in.wr_addr.to_int();
  const uintw<32> v = in.wr_data;
  if (a == kRegBase) {
    d.base = v;
  } else if (a == kRegBits) {
    d.bx = v.slc<kRegBitsBxW>(kRegBitsBxLsb);
    d.by = v.slc<kRegBitsByW>(kRegBitsByLsb);
    d.bz = v.slc<kRegBitsBzW>(kRegBitsBzLsb);
  } else if (a == kRegThreshold) {
    d.threshold = v.slc<8>(0);
  } else if (a == kRegLanding) {
    d.landing = v.slc<12>(0);
  } else if (a == kRegMaterials) {
    for (int t = 0; t < kMaterialsHw; ++t) d.prop[t] = v.slc<kPropW>(kPropW * t);
  } else if (!q.pending) {  // the shadow set is locked while a start is pending
    shadow_write(q, d, a, v, sram);
  }
}

RayEdge ray_ctrl(const RayCtrl& q, RayCtrl& d, bool pending, bool fetching, bool busy, bool res_free,
                 const uintw<32>& sh_id) {
  RayEdge e;
  e.ending = q.running && !fetching && !busy && res_free;
  e.start = pending && (!q.running || e.ending);
  if (e.ending) d.running = false;
  if (e.start) {
    d.running = true;
    d.id = sh_id;
  }
  return e;
}

void vu_result(const ResultRegs& q, ResultRegs& d, bool res_ready, bool load, const uintw<32>& id,
               const acc_t acc[kMaterialsHw], grey_t opaque, bool landed, const cnt_t count[kStatCounters]) {
  if (q.valid && res_ready) d.valid = false;
  if (!load) return;
  d.valid = true;
  d.id = id;
  for (int t = 0; t < kMaterialsHw; ++t) d.acc[t] = acc[t];
  d.opaque = opaque;
  d.landed = landed;
  for (int k = 0; k < kStatCounters; ++k) d.count[k] = count[k];
}

void result_out(const ResultRegs& q, VuOut& o) {
  o.res_valid = q.valid;
  o.res_id = q.id;
  for (int t = 0; t < kMaterialsHw; ++t) o.res_acc[t] = q.acc[t];
  o.res_opaque = q.opaque;
  o.res_landed = q.landed;
  for (int k = 0; k < kStatCounters; ++k) o.res_count[k] = q.count[k];
}

// --- hls::Vu ---------------------------------------------------------------

void Vu::reset() {
  q_ = Regs{};
  sram_.reset();
}

VuOut Vu::out() const {
  VuOut o;
  o.shadow_free = !q_.regs.pending;
  o.idle = !q_.ray.running;
  o.req_valid = q_.req_valid;
  o.req_addr = q_.req_addr;
  o.req_x = q_.req_x;
  o.req_y = q_.req_y;
  o.req_z = q_.req_z;
  o.rsp_ready = true;
  o.prom_addr = q_.prom_addr;
  result_out(q_.res, o);
  o.err_mult_hazard = q_.err_mult_hazard;
  o.err_protocol = q_.err_protocol;
  return o;
}

void Vu::tick(const VuIn& in) {
#pragma HLS PIPELINE II=1
#pragma HLS INTERFACE mode=ap_none port=in
#pragma HLS ARRAY_PARTITION variable=q_.acc complete
#pragma HLS ARRAY_PARTITION variable=q_.count complete
#pragma HLS ARRAY_PARTITION variable=q_.regs.prop complete
#pragma HLS BIND_STORAGE variable=sram_ type=ram_2p impl=lutram
  const Regs& q = q_;
  Regs d = q_;
  // The blocks in the order their writes to d take precedence (a start's
  // load of the new ray overrides the address sequencer's and the retire's
  // updates of the old one), each named after its module in rtl/vu.
  grey_proc(q, d, in);
  addr_seq(q, d, in);
  // rbcvr_ray_ctrl and rbcvr_vu_result: the ray ends when nothing is being
  // fetched and the pipeline has drained (the retire above is the last
  // stage-3 raypoint's), into a result register that is empty or emptied by
  // this clock's transfer.
  const bool busy = q.st0.valid || q.st1.valid || q.st2.valid || q.st3.valid;
  const RayEdge edge = ray_ctrl(q.ray, d.ray, q.regs.pending, q.req_valid || q.outstanding, busy,
                                result_free(q.res, in.res_ready), q.regs.sh_id);
  vu_result(q.res, d.res, in.res_ready, edge.ending, q.ray.id, q.acc, q.opq, q.landed, q.count);
  if (edge.start) addr_seq_start(q, d);
  // rbcvr_vu_regs (after the SRAM read above; a start swaps the banks).
  host_regs(q.regs, d.regs, in, edge.start, sram_);
  q_ = d;
}

// rbcvr_grey_proc: retire (RT) of stage 3, the one multiplier shared by G2's
// pass 1 and G3's pass 2, and the stages' shift.
void Vu::grey_proc(const Regs& q, Regs& d, const VuIn& in) {
  retire(q, d);
  const bool pass1 = q.st1.valid && !q.st1.empty && !q.st1.discard;
  const bool pass2 = q.st2.valid && !q.st2.empty && !q.st2.discard && !q.st2.below;
  if (pass1 && pass2) d.err_mult_hazard = true;
  // rbcvr_mul8r.
  const grey_t mul_a = pass2 ? q.st2.c : grey_t(in.prom_data);
  const grey_t mul_b = pass2 ? q.st2.cue : q.st1.dc;
  const grey_t product = mul8r(mul_a, mul_b);

  // G3: depth cueing.
  d.st3 = q.st2;
  if (pass2) d.st3.i = product;

  // G2: interpolation and threshold.
  d.st2 = q.st1;
  if (pass1) {
    const sintw<10> c = q.st1.cu - product;  // may be negative when dC > Cu
    d.st2.below = c < q.regs.threshold;
    d.st2.c = grey_t(c);
  }

  // G1: waiting for the PROM.
  d.st1 = q.st0;
}

// RT: stage 3 leaves the pipeline into the counters, the accumulators, the
// opaque maximum and the landing run.
void Vu::retire(const Regs& q, Regs& d) {
  if (!q.st3.valid || q.st3.r <= q.limit) return;  // r <= limit: beyond the landing run, squashed
  d.count[kStatVisited] = q.count[kStatVisited] + 1;
  if (q.st3.empty) {
    d.count[kStatEmpty] = q.count[kStatEmpty] + 1;
  } else if (q.st3.discard) {
    d.count[kStatDiscarded] = q.count[kStatDiscarded] + 1;
  } else if (q.st3.below) {
    d.count[kStatBelow] = q.count[kStatBelow] + 1;
  } else {
    d.count[kStatFull] = q.count[kStatFull] + 1;
    if (!q.st3.opaque) {
      d.acc[q.st3.tag.to_int()] = sat_add(q.acc[q.st3.tag.to_int()], q.st3.i);
    } else {
      if (q.st3.i > q.opq) d.opq = q.st3.i;
      if (!q.landed) {
        // The landing run counts raypoints after this one: those issued with
        // r >= r_land - L are inside it, so the limit is max(0, r_land - L - 1).
        d.landed = true;
        const sintw<14> lim = q.st3.r - q.regs.landing - 1;
        d.limit = lim < 0 ? cnt_t(0) : cnt_t(lim);
      }
    }
  }
}

// rbcvr_addr_seq: the element response's skip code reads the increment SRAM
// into the next position, F and counter, and the next request is registered;
// the element goes to G0 (rbcvr_prom_if). Then the request handshake.
void Vu::addr_seq(const Regs& q, Regs& d, const VuIn& in) {
  d.st0.valid = false;
  if (in.rsp_valid && !q.outstanding) d.err_protocol = true;
  if (in.rsp_valid && q.outstanding) {
    const elem_t e = in.rsp_data;
    const ElemClass ec = classify(e, q.regs.prop);
    // Skip code of the ray's octant (empty elements only).
    const uintw<5> skip_lsb = uintw<5>(8) + uintw<5>(q.octant) * uintw<2>(3);
    const uintw<3> s = ec.empty ? uintw<3>(e.slc<3>(skip_lsb.to_int())) : uintw<3>(0);
    const IncEntry inc = sram_.read(q.regs.abank, s);
    const pos_t nx = q.px + inc.x;
    const pos_t ny = q.py + inc.y;
    const pos_t nz = q.pz + inc.z;
    const cue_t nf = q.f + inc.f;
    const cnt_t rn = q.r > inc.m ? cnt_t(q.r - inc.m) : cnt_t(0);
    d.outstanding = false;
    d.px = nx;
    d.py = ny;
    d.pz = nz;
    d.f = nf;
    d.r = rn;
    if (rn > q.limit) {
      d.req_valid = true;
      d.req_x = nx.slc<kCellW>(kPosCellLsb);
      d.req_y = ny.slc<kCellW>(kPosCellLsb);
      d.req_z = nz.slc<kCellW>(kPosCellLsb);
      d.req_addr = element_address(q.regs.base, q.regs.bx, q.regs.by, q.regs.bz, d.req_x, d.req_y, d.req_z);
    }
    prom_if(q, d, e, ec);
  }
  if (q.req_valid && in.req_ready) {
    d.req_valid = false;
    d.outstanding = true;
  }
}

// rbcvr_prom_if (G0): the element decoded into stage 0, the weight address
// assembled into the PROM address register.
void Vu::prom_if(const Regs& q, Regs& d, const elem_t& e, const ElemClass& ec) {
  Stage g;
  g.valid = true;
  g.empty = ec.empty;
  g.discard = ec.discard;
  g.below = false;
  g.opaque = ec.opaque;
  g.tag = ec.tag;
  g.cu = e.slc<kGreyW>(kElemCuLsb);
  g.dc = e.slc<kGreyW>(kElemDcLsb);
  g.c = 0;
  g.i = 0;
  g.cue = q.f.slc<kGreyW>(kCueLsb);
  g.r = q.r;
  d.st0 = g;
  d.prom_addr = weight_address(e, q.px, q.py, q.pz);
}

// rbcvr_addr_seq at a start: the shadow set becomes the active ray (host_regs
// swaps the banks) and its first request is registered.
void Vu::addr_seq_start(const Regs& q, Regs& d) {
  d.octant = q.regs.sh_octant;
  d.px = q.regs.sh_x;
  d.py = q.regs.sh_y;
  d.pz = q.regs.sh_z;
  d.f = q.regs.sh_f;
  d.r = q.regs.sh_n;
  d.limit = 0;
  d.landed = false;
  d.opq = 0;
  for (int t = 0; t < kMaterialsHw; ++t) d.acc[t] = 0;
  for (int k = 0; k < kStatCounters; ++k) d.count[k] = 0;
  d.req_valid = q.regs.sh_n > 0;
  d.req_x = q.regs.sh_x.slc<kCellW>(kPosCellLsb);
  d.req_y = q.regs.sh_y.slc<kCellW>(kPosCellLsb);
  d.req_z = q.regs.sh_z.slc<kCellW>(kPosCellLsb);
  d.req_addr = element_address(q.regs.base, q.regs.bx, q.regs.by, q.regs.bz, d.req_x, d.req_y, d.req_z);
}

}  // namespace hls
