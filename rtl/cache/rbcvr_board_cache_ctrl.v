// The board's cache controller (docs/board.md, docs/rtl_cache.md): the
// paper's Cache Controller (section 6.3, figure 13) as the cache device's
// XC4013 holds it. With HitUnderMiss (the default) it answers one VU's hits
// while the other VU's fill is out; without it, one request is in service at
// a time from its take to its answer. The code elements never
// pass through it: a hit holds the element's SRAM address with the SRAM's
// output enable, and the requesting VU takes the element off the SRAM data
// bus CD in the clock its rsp_valid is high.
//
// Clock by clock from a request taken in clock t (req_valid_i and ready):
//   t     the granted VU's cell coordinates into the capture registers (they
//         hold until the answer, or with HitUnderMiss until the miss: nothing
//         else is taken meanwhile), and
//         |Xb-Mx|, |Yb-My|, |Zb-Mz| straight from the pins
//   t+1   D = their sum into the tag RAM's address register; zh << sy | yh
//         (Omega's first shift, by the snooped bits) registered
//   t+2   the tag at D read and registered (the RAM, its TBUF read
//         multiplexer and the 22-bit compare do not fit one clock); Omega's
//         shift by sx (TBUF longlines) registered
//   t+3   compare. Hit: SRAM address {D, Z0, Y0}, sram_oe and rsp_valid
//         registered. Miss: fill_req registered, the new tag written at D in
//         t+4 (the same address). The line address base + 4*Omega is
//         registered in this clock too: it is fill_addr_o
//   t+4   hit: rsp_valid_o high, the element on CD (4 clocks after the take)
//
// A miss: fill_req_o and fill_addr_o from t+4 until fill_done_i or
// fill_err_i. A fill word announced by fill_valid_i in clock c is on CD in
// c+1 (driven by the PCI device): the SRAM address {D, fill_idx} and
// sram_we are registered in c, so they are on the pins in c+1, with
// sram_oe low. The requester is answered from the SRAM in the first clock
// after the fill's end that is not such a word clock; sram_oe is never high
// in a clock after fill_valid_i (the PCI device drives CD then).
//
// Hit-under-miss (HitUnderMiss = 1). A miss moves from the lookup slot (the
// capture registers, D in the tag address register) into the fill slot (its
// D, its word {Z0, Y0}, its VU), and the lookup slot takes the next request
// as after a hit, so the other VU's lookups go on while the fill is out:
//   - a hit is answered from the SRAM in the first clock c in which CD is
//     free in c+1: no fill_valid_i in c (the PCI device drives CD in c+1)
//     and no answer of the fill in c; it waits in the lookup slot until then;
//   - a miss, or a lookup at the D being filled (its tag is already the new
//     block's but not all its words are in, or the line may yet be cleared),
//     is not decided: the lookup slot holds it and looks it up again (from
//     t+1, the captured coordinates) when the fill slot is free, so lookups
//     are decided, and tags written, in the order the requests were taken;
//   - the fill slot is free from the second clock after the fill's answer
//     (the parity-error window) once a failed line is cleared; the clear
//     waits until the lookup slot does not hold the tag address (no lookup
//     between take and compare, no hit waiting for CD), takes the address
//     (fill slot's D) in one clock and writes in the next; no request is
//     taken meanwhile.
// A hit with no fill out takes the same 4 clocks either way.
//
// Fill queue (FillQueue = 1, with HitUnderMiss). A second slot, the queue
// slot (its D, word and VU), takes a miss decided while the fill slot is
// busy, at a D other than the fill slot's: its tag is written at once, its
// line address goes onto fill_addr_o (the PCI master has taken the first
// fill's address when it started), and fill_req_o stays high through the
// first fill's fill_done_i, so the master starts the second fill in the clock
// it is idle again. Lookups at either slot's D, and misses while both slots
// are busy, are not decided; a deferred request is looked up again while the
// queue slot is free (no clear pending), until it is decided. The first
// fill's answer, parity-error window and clear stay the fill slot's, and the
// queued fill's words go to the queue slot's line meanwhile; when the fill
// slot is free the queue slot moves into it (with its fill's end, error and
// clear if they came first).
//
// A fill that ends in fill_err_i answers the requester with sram_oe low:
// nobody drives CD, which the board pulls to 0, an empty element with skip
// code 0 (the k+1 card's rbcvr_cache_ctrl answers the same element 0), and
// clears the line's valid flag. fill_perr_i (a parity error in a word of
// the fill) clears the line too, in the clock after it, at the tag
// address, which holds the filled line until two clocks after the answer
// (with HitUnderMiss the fill slot's D, held as long).
// Both set sticky bits; they clear on reset, on CONTROL bit 1 and when an
// invalidate's sweep starts (a new volume).
//
// The tag RAM has one address (rbcvr_tag_ram_sp): the lookup, the miss's
// write, a failed line's clear and the valid sweep take it in turn. The
// sweep clears the 384 lines one a clock after reset and on an invalidate
// (and, with ShortTag, after every MDRP write), when no request is in
// service and no fill is out; no request is taken while it runs or waits, nor in the clock
// after a cache register write is on the pins (hold_i).
//
// Tags: {valid, Zb, Yb, Xb}, 22 bits (ShortTag = 0, the contract of
// docs/formats.md). ShortTag = 1: {valid, Zb > Mz, Yb, Xb}, 16 bits: for a
// fixed MDRP the line D and Xb, Yb give |Zb - Mz|, and the sign gives Zb, so
// the 16 bits are exact as long as the valid flags are swept whenever the
// MDRP changes.
//
// Arbitration (req_ready_o is a register, seen by the VU a clock after it
// is decided): the controller offers ready to one VU at a time, the one that
// asked in the previous clock, the one with priority if both did (or none);
// after a take the other VU has priority, so neither starves.
module rbcvr_board_cache_ctrl #(
  parameter integer ShortTag     = 0,  // 1: 16-bit tags, a sweep on every MDRP write
  parameter integer HitUnderMiss = 1,  // 1: the other VU's hits are answered while a fill is out
  parameter integer FillQueue    = 0   // 1 (with HitUnderMiss): a second miss queued behind the fill out
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  // Requests from the VUs' pins, {VU 1, VU 0}.
  input  wire [1:0]  req_valid_i,
  input  wire [15:0] req_x_i,
  input  wire [15:0] req_y_i,
  input  wire [15:0] req_z_i,
  output wire [1:0]  req_ready_o,
  output wire [1:0]  rsp_valid_o,
  // Snooped and cache registers (the device's).
  input  wire [31:0] base_i,        // RegBase
  input  wire [7:0]  sx_i,          // one-hot: sx = bx - 1 (mod 8)
  input  wire [2:0]  sy_i,          // by - 1 (mod 8)
  input  wire [13:0] mask_i,        // {z, y}: the low bz-1, by-1 bits
  input  wire [20:0] mdrp_i,        // {Mz, My, Mx}
  input  wire        invalidate_i,  // pulse: a new volume
  input  wire        err_clear_i,   // pulse: CONTROL bit 1
  input  wire        mdrp_wr_i,     // pulse: the MDRP was written
  input  wire        hold_i,        // a cache register write is on the pins: take nothing next
  // The cache SRAM.
  output wire [15:0] sram_addr_o,
  output wire        sram_we_o,
  output wire        sram_oe_o,
  // Line fills (the PCI device).
  output wire        fill_req_o,
  output wire [27:0] fill_addr_o,   // byte address bits 31:4
  input  wire        fill_valid_i,
  input  wire [1:0]  fill_idx_i,
  input  wire        fill_done_i,
  input  wire        fill_err_i,
  input  wire        fill_perr_i,
  output wire [2:0]  status_o,      // {perr sticky, fill error sticky, sweep running}
  // Observation, registered a clock after the lookup.
  output wire        lookup_o,
  output wire        hit_o,
  output wire [20:0] lookup_blk_o
);
  localparam integer CellW  = 8;
  localparam integer CoordW = 7;
  localparam integer BlkW   = 3 * CoordW;
  localparam integer IdxW   = 9;
  localparam integer SubW   = 2;
  localparam integer SramAw = 16;
  localparam integer LineW  = 28;
  localparam integer AddrW  = 32;
  localparam integer OmegaW = 23;
  localparam integer KeyW   = ShortTag != 0 ? 2 * CoordW + 1 : BlkW;
  localparam integer TagW   = KeyW + 1;   // {valid, key}
  localparam integer Banks  = 12;         // 384 lines in RAM32X1S banks
  localparam [IdxW-1:0] LastLine = 9'd383;
  localparam integer SramPadW = SramAw - IdxW - SubW;
  localparam         Hum = HitUnderMiss != 0;
  localparam         Fq  = Hum && FillQueue != 0;

  // ---- Arbitration and capture ---------------------------------------------
  reg  [1:0]        ready_q, ready_d;
  reg               prio_q;               // the VU that wins if both ask
  reg  [CellW-1:0]  x_q, y_q, z_q;
  reg               vu_q;

  wire [1:0] take_v = req_valid_i & ready_q;
  wire       take   = |take_v;
  // Whom to offer ready next: who asks now (not taken), priority if both or none.
  wire       pick1  = (req_valid_i[1] && !req_valid_i[0]) ||
                      (req_valid_i[1] == req_valid_i[0] && prio_q);

  // The offered VU's pins (ready is one-hot, a register: the select is early).
  wire [CellW-1:0] px = ready_q[1] ? req_x_i[CellW +: CellW] : req_x_i[0 +: CellW];
  wire [CellW-1:0] py = ready_q[1] ? req_y_i[CellW +: CellW] : req_y_i[0 +: CellW];
  wire [CellW-1:0] pz = ready_q[1] ? req_z_i[CellW +: CellW] : req_z_i[0 +: CellW];
  wire [CoordW-1:0] mx = mdrp_i[0 +: CoordW];
  wire [CoordW-1:0] my = mdrp_i[CoordW +: CoordW];
  wire [CoordW-1:0] mz = mdrp_i[2*CoordW +: CoordW];

  // |b - m| from b - m and m - b side by side, picked by the first's borrow:
  // two carry chains an axis and a LUT, no comparator; straight from the
  // pins in the clock of the take (the pins arrive early enough for one
  // chain). The second's borrow is b > m, the short tag's sign.
  wire [CoordW:0] xbm = {1'b0, px[CellW-1:1]} - {1'b0, mx};
  wire [CoordW:0] xmb = {1'b0, mx} - {1'b0, px[CellW-1:1]};
  wire [CoordW:0] ybm = {1'b0, py[CellW-1:1]} - {1'b0, my};
  wire [CoordW:0] ymb = {1'b0, my} - {1'b0, py[CellW-1:1]};
  wire [CoordW:0] zbm = {1'b0, pz[CellW-1:1]} - {1'b0, mz};
  wire [CoordW:0] zmb = {1'b0, mz} - {1'b0, pz[CellW-1:1]};
  wire unused_borrow = xmb[CoordW] ^ ymb[CoordW];
  reg  [CoordW-1:0] ax_q, ay_q, az_q;
  reg               zs_q;   // Zb > Mz: the short tag's third field

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      prio_q <= 1'b0;
      x_q    <= {CellW{1'b0}};
      y_q    <= {CellW{1'b0}};
      z_q    <= {CellW{1'b0}};
      vu_q   <= 1'b0;
      ax_q   <= {CoordW{1'b0}};
      ay_q   <= {CoordW{1'b0}};
      az_q   <= {CoordW{1'b0}};
      zs_q   <= 1'b0;
    end else begin
      if (take) prio_q <= !ready_q[1];
      // While ready is offered; they hold from the take until the answer.
      if (ready_q != 2'b00) begin
        x_q  <= px;
        y_q  <= py;
        z_q  <= pz;
        vu_q <= ready_q[1];
        ax_q <= xbm[CoordW] ? xmb[CoordW-1:0] : xbm[CoordW-1:0];
        ay_q <= ybm[CoordW] ? ymb[CoordW-1:0] : ybm[CoordW-1:0];
        az_q <= zbm[CoordW] ? zmb[CoordW-1:0] : zbm[CoordW-1:0];
        zs_q <= zmb[CoordW];
      end
    end
  end

  wire [CoordW-1:0] bx = x_q[CellW-1:1];
  wire [CoordW-1:0] by = y_q[CellW-1:1];
  wire [CoordW-1:0] bz = z_q[CellW-1:1];
  wire [SubW-1:0]   sub = {z_q[0], y_q[0]};
  // X0 picks the cell inside its element in the VU, not the element.
  wire unused_x0 = x_q[0];

  // ---- Stages: D and Omega, then the tag read and the line address ---------
  reg s1_q, s2_q, s3_q;   // the taken request is in stage 1, 2, 3

  // Omega's high part, ((zh << sy) | yh) << sx | xh, as rbcvr_elem_addr
  // forms it (zh, yh, xh the low sz, sy, sx bits of the block coordinates;
  // hls keeps the low 21 bits). The first shift is LUTs; the second, by sx,
  // is a TBUF multiplexer of the eight shifts on longlines (the XC4000's
  // barrel shifter: no function generators), with xh's bits below each way's
  // shift wired in, so xh needs no mask of its own.
  localparam integer HiW   = OmegaW - SubW;  // 21
  localparam integer ZyW   = 2 * CoordW;     // zh << sy | yh: 14 bits
  localparam integer Shifts = 8;
  wire [CoordW-1:0] yh = by & mask_i[0 +: CoordW];
  wire [CoordW-1:0] zh = bz & mask_i[CoordW +: CoordW];
  wire [ZyW-1:0]    zy_c = ({{CoordW{1'b0}}, zh} << sy_i) | {{CoordW{1'b0}}, yh};
  reg  [ZyW-1:0]    zy;  // registered: the LUT shift and the longline are two clocks
  wire [Shifts*HiW-1:0] shifted;
  genvar w;
  generate
    for (w = 0; w < Shifts; w = w + 1) begin : g_shift
      wire [HiW+CoordW-1:0] way = ({{(HiW+CoordW-ZyW){1'b0}}, zy} << w)
                                | ({{HiW{1'b0}}, bx} & ~({(HiW+CoordW){1'b1}} << w));
      assign shifted[w*HiW +: HiW] = way[HiW-1:0];
      wire unused_way = ^way[HiW+CoordW-1:HiW];
    end
  endgenerate
  wire [HiW-1:0] omega_hi;
  rbcvr_tbuf_mux #(
    .Width(HiW),
    .Ways (Shifts)
  ) u_omega_shift (
    .sel_i (sx_i),
    .data_i(shifted),
    .data_o(omega_hi)
  );
  reg  [HiW-1:0]   omega_q;
  reg  [LineW-1:0] line_q;
  // The line of base + 4*Omega: base is a multiple of 16 (a line; the
  // element's word in its line is {Z0, Y0}, which is where the fill writes
  // it), so the line is base[31:4] + Omega[22:2].
  wire [LineW-1:0] line_addr = base_i[AddrW-1:4] + {{(LineW-HiW){1'b0}}, omega_q};
  wire unused_base_lo = ^base_i[3:0];

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      zy      <= {ZyW{1'b0}};
      omega_q <= {HiW{1'b0}};
    end else begin
      if (s1_q) zy <= zy_c;
      if (s2_q) omega_q <= omega_hi;
    end
  end

  // D = ax + ay + az: a carry-save level, then one 9-bit adder.
  wire [CoordW-1:0] csa_s = ax_q ^ ay_q ^ az_q;
  wire [CoordW-1:0] csa_c = (ax_q & ay_q) | (ax_q & az_q) | (ay_q & az_q);
  wire [IdxW-1:0]   dist_w = {2'b00, csa_s} + {1'b0, csa_c, 1'b0};
  wire              d_now = s1_q;                        // D is formed this clock
  wire              lk    = s3_q;                        // the tag compare's clock

  // ---- Tag RAM ----------------------------------------------------------------
  reg  [IdxW-1:0] tag_addr_q, tag_addr_d;
  reg             tag_we;
  reg  [TagW-1:0] tag_wdata;
  wire [TagW-1:0] tag_rdata;
  wire [KeyW-1:0] key;
  generate
    if (ShortTag != 0) begin : g_short
      assign key = {zs_q, by, bx};
    end else begin : g_full
      assign key = {bz, by, bx};
      wire unused_zsign = zs_q;
    end
  endgenerate

  rbcvr_tag_ram_sp #(
    .IdxW (IdxW),
    .Banks(Banks),
    .TagW (TagW)
  ) u_tag_ram (
    .clk_i  (clk_i),
    .we_i   (tag_we),
    .addr_i (tag_addr_q),
    .wdata_i(tag_wdata),
    .rdata_o(tag_rdata)
  );

  // ---- Control ----------------------------------------------------------------
  // Two slots. The lookup slot holds the request taken last, from its take to
  // its answer (a hit), to its miss (which moves it into the fill slot) or to
  // its deferral (below). The fill slot holds the line being filled, its
  // word {Z0, Y0} and its VU, from the miss to two clocks after its answer
  // (the parity-error window) and until a failed line is cleared. Without
  // HitUnderMiss the lookup slot keeps a miss until its answer, so nothing is
  // taken while a fill is out, and the fill slot is the lookup slot.
  reg              svc_q, svc_d;       // the lookup slot is in use
  reg              hp_q, hp_d;         // its hit waits for CD (a fill word is on it)
  reg              dq_q, dq_d;         // it is deferred: replayed when the fill slot frees
  reg              mwr_q, mwr_d;       // the miss's tag write, a clock after the lookup
  reg              f_q, f_d;           // a fill is out: fill_req_o
  reg              af_q, af_d;         // ... and it is the fill slot's (FillQueue; else f_q)
  reg              ans_q, ans_d;       // the fill has ended: answer from the SRAM
  reg              aerr_q, aerr_d;     // ... with nothing on CD (the fill failed)
  reg              tail_q, tail_d;     // the clock after the fill's answer (its last parity error)
  reg              kill_q, kill_d;     // clear the filled line's valid flag
  reg              kw_q, kw_d;         // ... the tag address walks to the filled line
  reg  [IdxW-1:0]  fline_q;           // the fill slot: the line's D
  reg  [SubW-1:0]  fsub_q;             // ... the element's word in it
  reg              fvu_q;              // ... the VU that waits for it
  // The queue slot (FillQueue): a second miss, its tag written, its fill
  // after the fill slot's.
  reg              q_q, q_d;           // it holds a miss (from the second clock after it)
  reg              qnew_q;             // ... decided in the previous clock
  reg              qend_q, qend_d;     // its fill has ended (the fill slot is still busy)
  reg              qerr_q, qerr_d;     // ... in fill_err_i
  reg              qkill_q, qkill_d;   // ... its line is to be cleared
  reg  [IdxW-1:0]  qline_q;            // its D
  reg  [SubW-1:0]  qsub_q;             // its word {Z0, Y0}
  reg              qvu_q;              // its VU
  reg              clear_q, clear_d;   // the valid sweep runs
  reg              pend_q, pend_d;     // a sweep waits for the request in service
  reg              vol_q, vol_d;       // the waiting sweep is a new volume's
  reg              err_q, err_d, perr_q, perr_d;
  reg  [1:0]       rsp_valid_q, rsp_valid_d;
  reg  [SramAw-1:0] sram_addr_q, sram_addr_d;
  reg              sram_we_q, sram_we_d, sram_oe_q, sram_oe_d;
  reg  [2:0]       status_q;
  reg              lookup_q, hit_q;
  reg  [BlkW-1:0]  lookup_blk_q;

  // The tag read at D is registered, and compared in the next clock.
  reg  [TagW-1:0] tag_q;
  wire [TagW-1:0] tag_cmp = tag_q;
  always @(posedge clk_i) tag_q <= tag_rdata;  // data only: compared when lk says so
  wire tag_hit = lk && tag_cmp == {1'b1, key};
  // The fill slot is in use (HitUnderMiss only: otherwise the lookup slot
  // covers it).
  wire afly  = Fq ? af_q : f_q;
  wire abusy = Hum && (afly || ans_q || tail_q || kill_q);
  // The queue slot is in use; a miss decided into it sets q_q a clock late
  // (qnew_q in between, a clock with no lookup), so that q_q's next value
  // comes from registers, not from the tag compare.
  wire qfull = q_q || qnew_q;
  wire fbusy = Fq ? abusy || qfull : abusy;
  // While it is, a lookup that misses (a second fill waits for the first) or
  // that lands on the line being filled (its tag is already the new block's,
  // its words are not all there yet, or it may still be cleared) is not
  // decided: it is looked up again when the fill slot is free, so the
  // lookups are decided in the order they were taken, as the model has them.
  // With FillQueue a miss is decided while the queue slot is free, unless
  // it lands on the fill slot's line, and then moves into the queue slot if
  // the fill slot is busy; a lookup at either slot's line waits.
  // The slots' lines are compared with D a clock ahead (D is in the tag
  // address from t+2, the compare in t+3), against the values the slots
  // will hold in t+3, and registered with whether the slot may then be busy
  // (a superset: a lookup deferred needlessly is looked up again), so that
  // the compare's clock sees one register for each.
  wire same_line = tag_addr_q == fline_q;
  // The clear's walk (FillQueue) compares the tag address of the next clock
  // with the line a clock ahead, so that the tag address's enable sees a
  // register, not the 9-bit compare: while it steps, the next address is the
  // line when this one is the line minus 1 (mod 384), registered from the
  // fill slot's line, which holds while the slot is busy.
  reg  eqw_q;
  reg  [IdxW-1:0] flm1_q;
  wire walk_at = Fq ? eqw_q : same_line;
  wire same_qline = tag_addr_q == qline_q;
  reg  inf_q, inq_q;   // D is the line of the fill slot / the queue slot in use (FillQueue)
  wire in_fill   = inf_q;
  wire in_queue  = inq_q;
  wire defer = Fq ? lk && (in_fill || in_queue || (q_q && !tag_hit))
                  : fbusy && lk && (!tag_hit || same_line);
  wire hit   = Fq ? tag_hit && !in_fill && !in_queue
                  : tag_hit && !(fbusy && same_line);
  wire miss  = Fq ? lk && !tag_hit && !q_q && !in_fill
                  : lk && !tag_hit && !fbusy;
  wire replay = Fq ? dq_q && !qfull && !kill_q : dq_q && !fbusy;
  // The queue slot moves into the fill slot when that is free (with the
  // queued fill's end if that comes in this clock).
  wire qmove = Fq && qfull && !abusy;
  // A parity error comes at most two clocks after its fill's end, and the
  // next fill's words come later: it belongs to the fill slot while that
  // fill is out, answered or in its last clock (or nothing is queued), else
  // to the queued fill.
  wire to_queue   = Fq && qfull && !(af_q || ans_q || tail_q);
  wire perr_queue = fill_perr_i && to_queue;
  wire answer_fill = ans_q && !fill_valid_i;
  // CD is free for a hit in the next clock unless the PCI device drives a
  // fill word on it or the fill's own answer takes it (always, with no fill).
  wire cd_free = !Hum || (!fill_valid_i && !ans_q);
  wire hit_go = (hit || hp_q) && cd_free;
  // The SRAM address: the fill's line for its words and its answer, else
  // the lookup's (a hit; don't care when neither strobe is high).
  wire fill_addr_sel = fill_valid_i || ans_q;
  wire slot_release = hit_go || (Hum ? miss : answer_fill);
  // The lookup slot does not hold the tag address (it is free and takes
  // nothing now, or its request is deferred and will form D again), nor does
  // the miss's tag write: a failed line may be cleared at the fill slot's D.
  wire port_free = (!svc_q || dq_q) && !take && !mwr_q;
  wire fill_end = f_q && (fill_done_i || fill_err_i);
  wire last_line = tag_addr_q == LastLine;
  wire [IdxW-1:0] walk_next = last_line ? {IdxW{1'b0}} : tag_addr_q + 9'd1;
  wire walk_step = clear_q || (kw_q && !walk_at);

  // Only a lookup that may start a fill loads the line address: a hit under
  // a fill leaves fill_addr_o alone.
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) line_q <= {LineW{1'b0}};
    else if (s3_q && (Fq ? !q_q : !fbusy)) line_q <= line_addr;
  end
  wire sweep_start = pend_q && !svc_q && !kill_q && !clear_q && !fbusy;
  wire sweep_req = invalidate_i || (ShortTag != 0 && mdrp_wr_i);
  // The fill's line in the SRAM: the fill slot's D (without HitUnderMiss the
  // tag address, which holds it for the whole fill).
  wire [IdxW-1:0]   fline = Hum ? fline_q : tag_addr_q;
  wire [SubW-1:0]   fsub  = Hum ? fsub_q : sub;
  wire              fvu   = Hum ? fvu_q : vu_q;
  wire [SramAw-1:0] sram_line = {{SramPadW{1'b0}}, tag_addr_q, {SubW{1'b0}}};
  wire [SramAw-1:0] sram_fline = {{SramPadW{1'b0}}, fline, {SubW{1'b0}}};
  // The words of the queued fill, once the fill slot's has ended, go to the
  // queue slot's line.
  wire [IdxW-1:0]   wline = (Fq && !af_q) ? qline_q : fline;
  wire [SramAw-1:0] sram_wline = {{SramPadW{1'b0}}, wline, {SubW{1'b0}}};

  always @* begin
    hp_d        = hp_q;
    dq_d        = dq_q;
    mwr_d       = 1'b0;
    f_d         = f_q;
    ans_d       = ans_q;
    aerr_d      = aerr_q;
    tail_d      = 1'b0;
    kill_d      = kill_q;
    kw_d        = 1'b0;
    clear_d     = clear_q;
    pend_d      = pend_q | sweep_req;
    vol_d       = vol_q | invalidate_i;
    // A new error in the clock of the host's clear survives it.
    err_d       = (err_q & ~err_clear_i) | (f_q & fill_err_i);
    perr_d      = (perr_q & ~err_clear_i) | fill_perr_i;
    rsp_valid_d = 2'b00;
    if (Fq)
      sram_addr_d = fill_valid_i ? sram_wline | {{(SramAw-SubW){1'b0}}, fill_idx_i}
                  : ans_q        ? sram_fline | {{(SramAw-SubW){1'b0}}, fsub}
                                 : sram_line | {{(SramAw-SubW){1'b0}}, sub};
    else
      sram_addr_d = fill_addr_sel ? sram_fline | {{(SramAw-SubW){1'b0}}, fill_valid_i ? fill_idx_i : fsub}
                                  : sram_line | {{(SramAw-SubW){1'b0}}, sub};
    sram_we_d   = 1'b0;
    sram_oe_d   = 1'b0;
    tag_addr_d  = tag_addr_q;
    tag_we      = 1'b0;
    tag_wdata   = {TagW{1'b0}};

    // A take finds the lookup slot free (ready is offered only then), and a
    // slot in use is freed by its hit's answer, by its miss (HitUnderMiss) or
    // by the fill's answer; written so, the take from the pins is one term of
    // ready_d, not a priority chain behind the compare.
    svc_d = svc_q ? !slot_release : take;
    if (d_now) tag_addr_d = dist_w;

    // Lookup.
    hp_d = (hit || hp_q) && !cd_free;
    if (hit_go) begin
      rsp_valid_d = vu_q ? 2'b10 : 2'b01;
      sram_oe_d   = 1'b1;
    end
    if (miss) begin
      mwr_d = 1'b1;
      f_d   = 1'b1;
    end
    if (defer) dq_d = 1'b1;
    if (replay) dq_d = 1'b0;

    // The fill: each word into the SRAM in the clock it is on CD.
    if (f_q && fill_valid_i) begin
      sram_we_d   = 1'b1;
    end
    if (fill_end) begin
      f_d    = 1'b0;
      ans_d  = 1'b1;
      aerr_d = fill_err_i;
      if (fill_err_i) kill_d = 1'b1;
    end
    if (fill_perr_i) kill_d = 1'b1;
    if (answer_fill) begin
      rsp_valid_d = fvu ? 2'b10 : 2'b01;
      sram_oe_d   = !aerr_q;
      ans_d       = 1'b0;
      tail_d      = Hum;
    end
    // The tag RAM's one port: the miss's tag, a failed line's clear, the sweep.
    if (mwr_q) begin
      tag_we    = 1'b1;
      tag_wdata = {1'b1, key};
    end else if (kw_q) begin
      // The clear walks the tag address up (the sweep's counter) to the
      // filled line and writes there: no multiplexer of its own in front of
      // the tag address, whose D path is the device's longest; it is rare
      // (a failed fill) and no request is taken meanwhile.
      if (walk_at) begin
        tag_we = 1'b1;
        kill_d = fill_perr_i;  // a parity error now needs a clear of its own
      end else begin
        kw_d = 1'b1;
      end
    end else if (kill_q) begin
      if (!Hum) begin
        tag_we = 1'b1;
        kill_d = fill_perr_i;
      end else if (port_free) begin
        // The tag address is the lookup slot's until its lookup is done.
        kw_d = 1'b1;
      end
    end
    if (walk_step) begin
      tag_we     = clear_q;
      tag_addr_d = walk_next;
      if (last_line) clear_d = 1'b0;
    end else if (sweep_start) begin
      clear_d    = 1'b1;
      pend_d     = sweep_req;
      vol_d      = invalidate_i;
      tag_addr_d = {IdxW{1'b0}};
      if (vol_q) begin
        // A new volume: the sticky errors belonged to the old one.
        err_d  = 1'b0;
        perr_d = fill_perr_i;
      end
    end
    if (clear_q && sweep_req) begin
      // A new invalidate (or MDRP) restarts it.
      tag_addr_d = {IdxW{1'b0}};
      clear_d    = 1'b1;
      pend_d     = 1'b0;
      vol_d      = 1'b0;
      if (invalidate_i) begin
        err_d  = 1'b0;
        perr_d = fill_perr_i;
      end
    end

    // The fill slots with FillQueue (in place of the fill statements above),
    // written as sums of products so that the fill pins meet two LUT levels
    // before the registers:
    // - the fill out ends: the fill slot's answer, its error and its clear
    //   (fill_err_i) follow as above; if it was the fill slot's and a miss is
    //   queued, fill_req stays high for the queued fill. If it was the queued
    //   fill (the fill slot still clearing a failed line), its end, error and
    //   clear wait in the queue slot;
    // - a miss goes into the fill slot if that is free, else into the queue
    //   slot; fill_req is high from the next clock either way;
    // - the queue slot moves into the fill slot when that is free, with its
    //   fill out, or ended (answer pending), or ending in this clock;
    // - a parity error clears the fill slot's line, or the queued fill's once
    //   that has the fill out or has ended (to_queue).
    if (Fq) begin
      f_d     = (f_q && !(fill_done_i || fill_err_i)) || (fill_end && af_q && qfull) || miss;
      af_d    = (af_q && !fill_end) || (miss && !abusy) || (qmove && !qend_q && !fill_end);
      ans_d   = (ans_q && fill_valid_i) || (fill_end && (af_q || qmove)) || (qmove && qend_q);
      aerr_d  = (fill_end && (af_q || qmove)) ? fill_err_i : (qmove && qend_q) ? qerr_q : aerr_q;
      kill_d  = (kill_q && !(!mwr_q && kw_q && walk_at)) ||
                (f_q && fill_err_i && (af_q || qmove)) ||
                (fill_perr_i && (qmove || !to_queue)) ||
                (qmove && qkill_q);
      qend_d  = !qmove && (qend_q || (fill_end && !af_q));
      qerr_d  = qmove ? 1'b0 : (fill_end && !af_q) ? fill_err_i : qerr_q;
      qkill_d = !qmove && (qkill_q || (f_q && fill_err_i && !af_q) || perr_queue);
      q_d     = qfull && !qmove;
    end

    // Offer ready for the next clock to one VU, when the lookup slot is free.
    // A cache register write (an invalidate, a new MDRP) holds ready low from
    // the clock after it is on the pins, until its sweep has run: no request
    // is looked up between the write and the sweep. A failed line's clear
    // holds it too, so the clear finds the tag address free.
    ready_d = 2'b00;
    if (!svc_d && !clear_d && !pend_d && !hold_i && !(Hum && kill_q))
      ready_d = pick1 ? 2'b10 : 2'b01;
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ready_q      <= 2'b00;
      s1_q         <= 1'b0;
      s2_q         <= 1'b0;
      s3_q         <= 1'b0;
      svc_q        <= 1'b0;
      hp_q         <= 1'b0;
      dq_q         <= 1'b0;
      mwr_q        <= 1'b0;
      f_q          <= 1'b0;
      af_q         <= 1'b0;
      q_q          <= 1'b0;
      qnew_q       <= 1'b0;
      qend_q       <= 1'b0;
      qerr_q       <= 1'b0;
      qkill_q      <= 1'b0;
      qline_q      <= {IdxW{1'b0}};
      qsub_q       <= {SubW{1'b0}};
      qvu_q        <= 1'b0;
      inf_q        <= 1'b0;
      inq_q        <= 1'b0;
      eqw_q        <= 1'b0;
      flm1_q       <= {IdxW{1'b0}};
      ans_q        <= 1'b0;
      aerr_q       <= 1'b0;
      tail_q       <= 1'b0;
      kill_q       <= 1'b0;
      kw_q         <= 1'b0;
      fline_q      <= {IdxW{1'b0}};
      fsub_q       <= {SubW{1'b0}};
      fvu_q        <= 1'b0;
      clear_q      <= 1'b1;  // the tag RAM powers up random: sweep it first
      pend_q       <= 1'b0;
      vol_q        <= 1'b0;
      err_q        <= 1'b0;
      perr_q       <= 1'b0;
      rsp_valid_q  <= 2'b00;
      sram_addr_q  <= {SramAw{1'b0}};
      sram_we_q    <= 1'b0;
      sram_oe_q    <= 1'b0;
      tag_addr_q   <= {IdxW{1'b0}};
      status_q     <= 3'b001;
      lookup_q     <= 1'b0;
      hit_q        <= 1'b0;
      lookup_blk_q <= {BlkW{1'b0}};
    end else begin
      ready_q      <= ready_d;
      s1_q         <= take || replay;
      s2_q         <= s1_q;
      s3_q         <= s2_q;
      svc_q        <= svc_d;
      hp_q         <= hp_d;
      dq_q         <= dq_d;
      mwr_q        <= mwr_d;
      f_q          <= f_d;
      af_q         <= Fq && af_d;
      q_q          <= Fq && q_d;
      qnew_q       <= Fq && miss && abusy;
      qend_q       <= Fq && qend_d;
      qerr_q       <= Fq && qerr_d;
      qkill_q      <= Fq && qkill_d;
      ans_q        <= ans_d;
      aerr_q       <= aerr_d;
      tail_q       <= tail_d;
      kill_q       <= kill_d;
      kw_q         <= kw_d;
      // The fill slot follows the lookup slot while it is free, so it holds
      // a miss's line, word and VU from the clock after the miss (a shallow
      // enable instead of the compare's).
      // With FillQueue the queue slot follows it the same way while it is
      // free, and moves into the fill slot when that is free.
      if (!abusy) begin
        fline_q <= qfull ? qline_q : tag_addr_q;
        fsub_q  <= qfull ? qsub_q : sub;
        fvu_q   <= qfull ? qvu_q : vu_q;
      end
      if (Fq && !q_q) begin
        qline_q <= tag_addr_q;
        qsub_q  <= sub;
        qvu_q   <= vu_q;
      end
      // The slots in the next clock: the fill slot is busy then only if it
      // is now and not in its last clock (its line held; a parity error
      // keeps it), or the queue slot moves into it, or a (late) parity error
      // clears its line (it follows the lookup, D itself); the queue slot
      // only if it is in use now (no miss is queued in this clock).
      inf_q <= Fq && (abusy ? same_line && (af_q || ans_q || kill_q || fill_perr_i)
                            : qfull ? same_qline : fill_perr_i);
      eqw_q <= Fq && (walk_step ? tag_addr_q == flm1_q : same_line);
      if (Fq) flm1_q <= fline_q == {IdxW{1'b0}} ? LastLine : fline_q - 9'd1;
      inq_q <= Fq && qfull && same_qline;
      clear_q      <= clear_d;
      pend_q       <= pend_d;
      vol_q        <= vol_d;
      err_q        <= err_d;
      perr_q       <= perr_d;
      rsp_valid_q  <= rsp_valid_d;
      sram_addr_q  <= sram_addr_d;
      sram_we_q    <= sram_we_d;
      sram_oe_q    <= sram_oe_d;
      tag_addr_q   <= tag_addr_d;
      status_q     <= {perr_d, err_d, clear_d | pend_d};
      lookup_q     <= lk && !defer;
      hit_q        <= hit;
      lookup_blk_q <= {bz, by, bx};
    end
  end

  assign req_ready_o  = ready_q;
  assign rsp_valid_o  = rsp_valid_q;
  assign sram_addr_o  = sram_addr_q;
  assign sram_we_o    = sram_we_q;
  assign sram_oe_o    = sram_oe_q;
  assign fill_req_o   = f_q;
  assign fill_addr_o  = line_q;
  assign status_o     = status_q;
  assign lookup_o     = lookup_q;
  assign hit_o        = hit_q;
  assign lookup_blk_o = lookup_blk_q;
endmodule
