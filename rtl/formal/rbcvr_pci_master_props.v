// Formal property wrapper for rbcvr_pci_master (the card's line-fill master),
// set up as the board's PCI device has it (RegInputs = 1, Memory Read Line).
//
// The wrapper is the rest of the PCI system around the master: it resolves
// FRAME#, IRDY# and AD from the master's drive and from one other bus master
// (a small nondeterministic model, below), and it constrains the free inputs
// (the target's TRDY#/STOP#/DEVSEL#, GNT#, the cache controller's fill
// request) to what a legal partner may do.  The rules the master itself must
// keep are asserted on its pins.  Everything is inside `ifdef FORMAL; see
// docs/formal.md for the list in words and scripts/formal.sh for the runs.
//
// Defines:
//   FORMAL       always (read_verilog -formal sets it)
//   MASTER_LIVE  the liveness environment: no other master, bus mastering
//                enabled, GNT# within LiveGnt clocks of REQ#, a target that
//                claims within 4 clocks, answers within LiveT1 / LiveT2
//                clocks and never answers Retry (a disconnect after data is
//                allowed); then every fill ends within LiveBound clocks.
`default_nettype none
// Lint: the ports and parameters are read only by the properties (under
// FORMAL), and some outputs of the unit by none; the formal reset is a plain
// register that the unit uses as its asynchronous reset.
/* verilator lint_off UNUSEDSIGNAL */
/* verilator lint_off UNUSEDPARAM */
/* verilator lint_off SYNCASYNCNET */

module rbcvr_pci_master_props #(
  parameter integer LiveGnt   = 3,   // GNT# at the latest this many clocks after REQ#
  parameter integer LiveT1    = 16,  // first TRDY#/STOP# at the latest A + LiveT1
  parameter integer LiveT2    = 8,   // later ones within LiveT2 of the previous
  parameter integer LiveBound = 89   // clocks from fill_req to fill_done/fill_err
) (
  input wire        clk,
  input wire [31:0] ad_t,         // AD as a target or another master drives it
  input wire        gnt_n_i,
  input wire        trdy_n_i,
  input wire        stop_n_i,
  input wire        devsel_n_i,
  input wire        bm_en_i,
  input wire [7:0]  lat_timer_i,
  input wire        fill_req_i,
  input wire [31:0] fill_addr_i,
  input wire        f_go,         // the other master's choices
  input wire        f_irdy_n,
  input wire        f_last
);
`ifdef FORMAL
  // ---- Reset: asserted in the first clock only ------------------------------
  reg rst_q = 1'b0;
  reg past_q = 1'b0;  // a clock has passed since the reset clock
  always @(posedge clk) begin
    rst_q <= 1'b1;
    past_q <= rst_q;
  end
  wire rst_ni = rst_q;

  // ---- The unit under proof -------------------------------------------------
  wire [31:0] ad_o, fill_data_o;
  wire [3:0]  cbe_o;
  wire [1:0]  fill_idx_o;
  wire        ad_oe_o, cbe_oe_o, frame_n_o, frame_oe_o, irdy_n_o, irdy_oe_o, req_n_o;
  wire        fill_valid_o, fill_done_o, fill_err_o;
  wire        rx_xfer_o, own_o, addr_phase_o, busy_o, ev_ma_o, ev_ta_o;

  // The other master (F_*), drawn as a small state machine: it starts only
  // from an idle bus when GNT# is not ours, keeps IRDY# asserted in its last
  // phase, drives IRDY# high for a clock after it and FRAME# high in it.
  localparam [2:0] FIdle = 3'd0, FAddr = 3'd1, FData = 3'd2, FLast = 3'd3, FTa = 3'd4;
  reg [2:0] f_st = FIdle;
  wire f_frame_oe = f_st == FAddr || f_st == FData || f_st == FLast;
  wire f_irdy_oe = f_st != FIdle;
  wire f_frame_n = f_st == FLast;
  wire f_irdy_n_o = f_st == FData ? f_irdy_n : f_st != FLast;

  // The resolved bus (pull-ups on FRAME# and IRDY#).
  wire frame_n_bus = frame_oe_o ? frame_n_o : (f_frame_oe ? f_frame_n : 1'b1);
  wire irdy_n_bus = irdy_oe_o ? irdy_n_o : (f_irdy_oe ? f_irdy_n_o : 1'b1);
  wire [31:0] ad_bus = ad_oe_o ? ad_o : ad_t;
  wire bus_idle = frame_n_bus && irdy_n_bus;

  // The IOB input flip-flop of AD (rbcvr_pci_unit's ad_r_q with RegInputs = 1).
  reg [31:0] ad_r_q = 32'd0;
  always @(posedge clk) ad_r_q <= ad_bus;

  rbcvr_pci_master #(.RegInputs(1)) dut (
    .clk_i(clk), .rst_ni(rst_ni),
    .ad_i(ad_bus), .ad_r_i(ad_r_q),
    .frame_n_i(frame_n_bus), .irdy_n_i(irdy_n_bus),
    .trdy_n_i(trdy_n_i), .devsel_n_i(devsel_n_i), .stop_n_i(stop_n_i), .gnt_n_i(gnt_n_i),
    .ad_o(ad_o), .ad_oe_o(ad_oe_o), .cbe_o(cbe_o), .cbe_oe_o(cbe_oe_o),
    .frame_n_o(frame_n_o), .frame_oe_o(frame_oe_o), .irdy_n_o(irdy_n_o), .irdy_oe_o(irdy_oe_o),
    .req_n_o(req_n_o), .bm_en_i(bm_en_i), .lat_timer_i(lat_timer_i),
    .fill_req_i(fill_req_i), .fill_addr_i(fill_addr_i),
    .fill_valid_o(fill_valid_o), .fill_idx_o(fill_idx_o), .fill_data_o(fill_data_o),
    .fill_done_o(fill_done_o), .fill_err_o(fill_err_o),
    .rx_xfer_o(rx_xfer_o), .own_o(own_o), .addr_phase_o(addr_phase_o), .busy_o(busy_o),
    .ev_master_abort_o(ev_ma_o), .ev_target_abort_o(ev_ta_o)
  );

  // ---- The master's transaction, as the pins show it --------------------------
  wire trdy = !trdy_n_i;
  wire stop = !stop_n_i;
  wire dev = !devsel_n_i;
  wire irdy_a = !irdy_n_bus;
  wire frame_a = !frame_n_bus;
  wire gnt = !gnt_n_i;

  reg        p_frame_oe = 1'b0;   // frame_oe_o last clock
  reg        tx_q = 1'b0;         // in the master's data phases (address phase + 1 .. final phase)
  reg [4:0]  t_cnt = 5'd0;        // clocks since the address phase (saturating at 31)
  reg [3:0]  t_wait = 4'd0;       // clocks since the last completed phase (saturating)
  reg        t_dseen = 1'b0;      // DEVSEL# was asserted in this transaction
  reg        t_anyc = 1'b0;       // a data phase has completed in this transaction
  reg        t_anyx = 1'b0;       // a word has been transferred in this transaction
  reg        t_stop_q = 1'b0;     // STOP# was asserted last clock and the transaction goes on
  reg        t_ta_q = 1'b0;       // a target abort is under way
  reg [7:0]  t_lat = 8'd0;        // latency timer: clocks left until it expires (loaded at the address phase)
  reg        fin_q = 1'b0, fin_qq = 1'b0;  // the final phase completed 1, 2 clocks ago
  reg        stopfin_q = 1'b0;    // ... and it was a target termination (STOP#)

  wire ap = frame_oe_o && !frame_n_o && !p_frame_oe;     // the master's address phase
  wire compl = tx_q && irdy_a && (trdy || stop);          // a data phase completes
  wire fin = compl && !frame_a;                           // the final one
  wire xfer = tx_q && irdy_a && trdy && dev;              // a word is read
  wire mab_ok = tx_q && t_cnt >= 5'd4 && !t_dseen && !dev;// no DEVSEL# for 4 clocks
  wire mab_ev = tx_q && t_cnt == 5'd4 && !t_dseen && !dev;
  wire ta_ev = tx_q && stop && !dev && t_dseen && !t_ta_q;
  wire mab_fin = mab_ok && !frame_a;                      // ... and FRAME# is deasserted: the last clock
  // Expired from A + LT on (t_lat is LT - k at A + k, stopping at 0).
  wire expired = t_lat == 8'd0;

  always @(posedge clk) begin
    p_frame_oe <= frame_oe_o;
    tx_q <= ap || (tx_q && !fin && !mab_fin);
    t_cnt <= ap ? 5'd1 : (t_cnt != 5'h1F ? t_cnt + 5'd1 : t_cnt);
    t_wait <= (ap || compl) ? 4'd1 : (t_wait != 4'hF ? t_wait + 4'd1 : t_wait);
    t_dseen <= !ap && (t_dseen || (tx_q && dev));
    t_anyc <= !ap && (t_anyc || compl);
    t_anyx <= !ap && (t_anyx || xfer);
    t_stop_q <= tx_q && stop && !fin;
    t_ta_q <= !ap && tx_q && !fin && (t_ta_q || ta_ev);
    t_lat <= ap ? (lat_timer_i != 8'd0 ? lat_timer_i - 8'd1 : 8'd0) : (t_lat != 8'd0 ? t_lat - 8'd1 : 8'd0);
    fin_q <= fin || mab_fin;
    fin_qq <= fin_q;
    stopfin_q <= fin && stop;
  end

  // The other master's state machine.
  always @(posedge clk) begin
    case (f_st)
      FIdle: if (f_go && bus_idle && !gnt && rst_q) f_st <= FAddr;
      FAddr: f_st <= f_last ? FLast : FData;
      FData: if (f_last) f_st <= FLast;
      FLast: if (f_last) f_st <= FTa;
      default: f_st <= FIdle;
    endcase
  end
  wire f_busy = f_st == FData || f_st == FLast;

  // ---- The fill, as the cache controller sees it ------------------------------
  reg        p_req = 1'b0;        // fill_req_i last clock
  reg        p_end = 1'b0;        // fill_done_o or fill_err_o last clock
  reg [2:0]  w_cnt = 3'd0;        // words read on the bus in this fill
  reg [2:0]  v_cnt = 3'd0;        // fill_valid_o in this fill
  reg        ab_q = 1'b0;         // an abort has happened in this fill
  reg        p_valid = 1'b0;
  reg [31:0] p_xfer_ad = 32'd0;   // AD of the word read last clock
  reg [31:0] pp_xfer_ad = 32'd0;
  reg        p_xfer = 1'b0;
  wire fill_end = fill_done_o || fill_err_o;
  always @(posedge clk) begin
    p_req <= fill_req_i;
    p_end <= fill_end;
    w_cnt <= fill_end ? 3'd0 : w_cnt + {2'b0, xfer};
    v_cnt <= fill_end ? 3'd0 : v_cnt + {2'b0, fill_valid_o};
    ab_q <= !fill_end && (ab_q || mab_ev || ta_ev);
    p_valid <= fill_valid_o;
    p_xfer <= xfer;
    p_xfer_ad <= ad_bus;
    pp_xfer_ad <= p_xfer_ad;
  end

  // ---- Assumptions: a legal system around the master --------------------------
  always @(*) begin
    // The cache controller holds the request and its address until the
    // clock of fill_done_o / fill_err_o (and may ask again in the next).
    if (past_q && p_req && !p_end) assume(fill_req_i);
  end
  reg [31:0] p_fill_addr = 32'd0;
  always @(posedge clk) p_fill_addr <= fill_addr_i;
  always @(*) if (past_q && p_req && !p_end) assume(fill_addr_i == p_fill_addr);

  // The target.  Outside a transaction of the master or of the other master
  // nobody drives TRDY#, STOP#, DEVSEL# low.
  always @(*) begin
    if (!tx_q && !f_busy) assume(!trdy && !stop && !dev);
    if (tx_q) begin
      assume(!trdy || dev);                          // TRDY# only with DEVSEL#
      assume(t_cnt != 5'd1 || !trdy);                // read turnaround: no TRDY# at A + 1
      assume(!stop || dev || t_dseen);               // STOP# alone only after a claim (target abort)
      if (t_dseen && !dev) assume(stop && !trdy);    // DEVSEL# dropped: target abort
      if (t_ta_q) assume(stop && !dev);              // ... which lasts to the end
      if (t_stop_q) assume(stop && !trdy);           // STOP# held, no more data after it
      if (!t_dseen && t_cnt >= 5'd5) assume(!dev);   // no claim after A + 4
      // Target latency: the first phase by A + 16, later ones within 8.
      if ((t_dseen || dev) && !t_anyc && t_cnt >= 5'd16) assume(trdy || stop);
      if (t_anyc && t_wait >= 4'd8) assume(trdy || stop);
    end
  end

  // ---- Liveness environment ---------------------------------------------------
  reg [7:0] r_wait = 8'd0;   // clocks REQ# has been asserted without GNT#
  reg [7:0] fw_q = 8'd0;     // clocks since this fill was asked for
  always @(posedge clk) begin
    r_wait <= (!req_n_o && !gnt) ? (r_wait != 8'hFF ? r_wait + 8'd1 : r_wait) : 8'd0;
    fw_q <= (fill_req_i && !fill_end) ? (fw_q != 8'hFF ? fw_q + 8'd1 : fw_q) : 8'd0;
  end
`ifdef MASTER_LIVE
  // The environment's numbers may be set from the command line.
`ifdef MASTER_LIVE_GNT
  localparam integer LGnt = `MASTER_LIVE_GNT;
`else
  localparam integer LGnt = LiveGnt;
`endif
`ifdef MASTER_LIVE_T1
  localparam integer Lt1 = `MASTER_LIVE_T1;
`else
  localparam integer Lt1 = LiveT1;
`endif
`ifdef MASTER_LIVE_T2
  localparam integer Lt2 = `MASTER_LIVE_T2;
`else
  localparam integer Lt2 = LiveT2;
`endif
  always @(*) begin
    assume(!f_go);
    assume(bm_en_i);
    if (r_wait >= LGnt) assume(gnt);
    if (tx_q) begin
      if ((t_dseen || dev) && !t_anyc && t_cnt >= Lt1) assume(trdy || stop);
      if (t_anyc && t_wait >= Lt2) assume(trdy || stop);
      if (stop && dev) assume(trdy || t_anyx);      // no Retry
    end
  end
`ifdef MASTER_LIVE_BOUND
  localparam integer Bound = `MASTER_LIVE_BOUND;
`else
  localparam integer Bound = LiveBound;
`endif
`ifndef FORMAL_COVER
  always @(*) if (past_q) assert(fw_q <= Bound);
`endif
`endif

  // ---- Assertions: the master's rules -------------------------------------
  // FORMAL_GROUP selects one group (scripts/formal.sh proves them one by
  // one); without it every group is on.
`ifdef FORMAL_GROUP
  localparam integer Group = `FORMAL_GROUP;
`else
  localparam integer Group = 0;
`endif
  wire g_own  = past_q && (Group == 0 || Group == 1);  // bus ownership
  wire g_hs   = past_q && (Group == 0 || Group == 2);  // FRAME#/IRDY# handshake, turnaround
  wire g_term = past_q && (Group == 0 || Group == 3);  // target terminations, resume
  wire g_abt  = past_q && (Group == 0 || Group == 4);  // master and target abort
  wire g_lat  = past_q && (Group == 0 || Group == 5);  // latency timer
  wire g_fill = past_q && (Group == 0 || Group == 6);  // the fill interface
`ifndef FORMAL_COVER
  always @(*) begin
    // 1. Ownership.  AD only in the address phase or parked (never in the
    // data phases of a read); FRAME#, IRDY#, C/BE# only in its own
    // transaction; no clash with the other master; REQ# only for a fill.
    if (g_own) begin
      if (tx_q) assert(!ad_oe_o);
      if (frame_oe_o && !frame_n_o) assert(ap || tx_q);
      if (irdy_oe_o && !irdy_n_o) assert(tx_q);
      assert(!(frame_oe_o && f_frame_oe));
      assert(!(irdy_oe_o && f_irdy_oe));
      assert(!(ad_oe_o && f_st != FIdle));
      assert(!(cbe_oe_o && f_st != FIdle && f_st != FTa));
      if (!req_n_o) assert(fill_req_i);
    end
    // 2. Handshake: IRDY# asserted and C/BE# driven (all bytes) through every
    // data phase; after the final one IRDY# driven high for a clock while
    // FRAME# and C/BE# are released, then IRDY# released.
    if (g_hs) begin
      if (tx_q) assert(irdy_oe_o && !irdy_n_o);
      if (tx_q) assert(cbe_oe_o && cbe_o == 4'b0000);
      if (fin_q) assert(!frame_oe_o && !cbe_oe_o && irdy_oe_o && irdy_n_o);
      if (fin_qq) assert(!irdy_oe_o);
    end
    // 3. Terminations and resume: each address phase carries the line
    // address plus the words already had and Memory Read Line, for an
    // asked-for fill; no burst runs past the line; REQ# off in the final
    // phase of a target termination and in the clock after it.
    if (g_term) begin
      if (ap) assert(ad_oe_o && cbe_oe_o && cbe_o == 4'b1110 && fill_req_i);
      if (ap) assert(w_cnt < 3'd4 && ad_o == {fill_addr_i[31:4], w_cnt[1:0], 2'b00});
      if (xfer) assert(w_cnt < 3'd4);
      if (fin && stop) assert(req_n_o);
      if (stopfin_q) assert(req_n_o);
    end
    // 4. Aborts: FRAME# deasserted by A + 5 without DEVSEL#; no new
    // address phase and no word after an abort in the same fill.
    if (g_abt) begin
      if (tx_q && t_cnt == 5'd5 && !t_dseen) assert(frame_n_o);
      if (ap) assert(!ab_q);
      if (fill_valid_o) assert(!ab_q);
    end
    // 6. The fill interface: four words, indices 0..3 in order, fill_done_o
    // with the fourth, fill_err_o alone, a word for each read data phase a
    // clock later, the data (RegInputs = 1) a clock after its fill_valid_o.
    if (g_fill) begin
      if (fill_valid_o) assert(fill_req_i && v_cnt < 3'd4 && fill_idx_o == v_cnt[1:0]);
      if (fill_done_o) assert(fill_valid_o && fill_idx_o == 2'd3);
      if (fill_valid_o && fill_idx_o == 2'd3) assert(fill_done_o);
      if (fill_err_o) assert(fill_req_i && !fill_valid_o && !fill_done_o);
      assert(fill_valid_o == p_xfer);
      if (p_valid) assert(fill_data_o == pp_xfer_ad);
    end
  end

  // Rules over two clocks.
  always @(posedge clk) begin
    if (g_own) begin
      // Start only with GNT# on a bus idle in the clock before (so one idle
      // clock between transactions, no fast back-to-back); AD and C/BE#
      // outside the data phases only after GNT# on an idle bus (parking).
      if (ap) assert($past(gnt) && $past(bus_idle));
      if (ad_oe_o) assert($past(gnt) && $past(bus_idle));
      if (cbe_oe_o && !tx_q) assert($past(gnt) && $past(bus_idle));
    end
    if (g_hs) begin
      // FRAME# deasserted only while IRDY# is asserted (and driven high then);
      // once deasserted it stays so for the rest of the transaction.
      if ($past(frame_oe_o && !frame_n_o) && frame_n_o) assert(frame_oe_o && irdy_oe_o && !irdy_n_o);
      if ($past(tx_q && frame_n_o) && tx_q) assert(frame_n_o);
      // IRDY# deasserted only after the final phase completed or a master abort.
      if ($past(irdy_oe_o && !irdy_n_o) && irdy_n_o) assert($past(frame_n_bus) && ($past(fin) || $past(mab_fin)));
      // Sustained tri-state: driven high for a clock before release.
      if ($past(frame_oe_o) && !frame_oe_o) assert($past(frame_n_o));
      if ($past(irdy_oe_o) && !irdy_oe_o) assert($past(irdy_n_o));
    end
    if (g_term) begin
      // After STOP# with FRAME# still asserted, the next phase is the last.
      if ($past(compl && stop && frame_a)) assert(frame_n_o);
    end
    if (g_abt) begin
      // Master abort over by A + 6; fill_err_o in the clock after an abort,
      // and only then.
      if ($past(tx_q && t_cnt == 5'd5 && !t_dseen)) assert(irdy_n_o);
      assert(fill_err_o == $past(mab_ev || ta_ev));
    end
    if (g_lat) begin
      // Timer expired and GNT# deasserted at a phase boundary (or in the
      // address phase with the timer at 0): the next phase is the last.
      if ($past(compl && frame_a && expired && !gnt)) assert(frame_n_o);
      if ($past(ap && lat_timer_i == 8'd0 && !gnt)) assert(frame_n_o);
    end
  end
`endif

  // ---- Covers -------------------------------------------------------------------
  reg c_retry = 1'b0, c_split = 1'b0, c_mab = 1'b0, c_tab = 1'b0, c_disc = 1'b0;
  always @(posedge clk) begin
    c_retry <= !fill_end && (c_retry || (fin && stop && !trdy && !t_anyx && dev));
    c_disc <= !fill_end && (c_disc || (fin && stop && (trdy || t_anyx) && dev));
    c_split <= !fill_end && (c_split || (fin && !stop && w_cnt + {2'b0, xfer} < 3'd4 && !mab_ok));
    c_mab <= !fill_end && (c_mab || mab_ev);
    c_tab <= !fill_end && (c_tab || ta_ev);
  end
  // Each cover: rbcvr_formal.vh.
`include "rbcvr_formal.vh"
  always @(posedge clk) begin
    if (past_q) begin
      `RBCVR_FCOVER(1, fill_done_o)                        // a whole fill
      `RBCVR_FCOVER(2, fill_done_o && c_retry)             // a Retry, resumed, the fill done
      `RBCVR_FCOVER(3, ap && c_retry && w_cnt != 3'd0)     // resumed mid-line after a Retry
      `RBCVR_FCOVER(4, fill_done_o && c_disc)              // a disconnect, resumed, done
      `RBCVR_FCOVER(5, fill_err_o && c_mab)                // a master abort
      `RBCVR_FCOVER(6, fill_err_o && c_tab)                // a target abort
      `RBCVR_FCOVER(7, fill_done_o && c_split)             // a latency-timer end, resumed, done
      `RBCVR_FCOVER(8, ap && $past(req_n_o))               // a start while parked (no REQ#)
`ifdef MASTER_LIVE
      `RBCVR_FCOVER(9, fill_end && fw_q == Bound)          // the liveness bound is reached (it is exact)
`endif
    end
  end
`undef RBCVR_FCOVER
`endif
endmodule
/* verilator lint_on SYNCASYNCNET */
/* verilator lint_on UNUSEDPARAM */
/* verilator lint_on UNUSEDSIGNAL */
`default_nettype wire
