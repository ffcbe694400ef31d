// The PCI master: one cache line fill (four code elements, 16 bytes) per
// request, as a Memory Read Line burst of up to four data phases.
//
// It asks for the bus with REQ#, starts when GNT# is asserted and the bus is
// idle (at once when the arbiter parks the bus on the card), keeps IRDY#
// asserted from the first data phase on, and takes a word on every TRDY#.
// What ends a transaction before the fourth word (Retry, disconnect with or
// without data, the latency timer expired while GNT# is deasserted) makes it
// ask again after two clocks without REQ# (the PCI rule after a target
// termination) and go on at the first word it does not have. No DEVSEL# in
// the four clocks after the address phase (master abort) and a target abort
// end the fill with fill_err_o. Words are delivered in address order as they
// arrive; fill_done_o comes with the fourth.
//
// Clock by clock from a request in clock f with the bus free and not parked,
// and the host memory's 8 clocks from FRAME# to the first TRDY#:
//   f+1 REQ#, f+2 GNT#, f+3 address phase, f+11..f+14 data phases,
//   f+12..f+15 fill_valid_o (fill_done_o in f+15): 15 clocks, 450 ns.
//
// The state is one-hot and each control register has its own equation, so
// that TRDY#, STOP#, DEVSEL# and GNT# meet at most a few LUT levels before a
// register (the XC3195A at 30 ns, docs/rtl_pci.md).
//
// RegInputs = 1 (the board device): the word is taken from the AD input
// flip-flops (ad_r_i, last clock's AD) instead of the pins, so fill_data_o
// follows fill_valid_o by a clock, as the board's CD bus wants it.
// keep_hierarchy: the area flow maps this module as a netlist of its own, so
// that GNT#, FRAME#, IRDY#, TRDY#, STOP#, DEVSEL# and fill_req meet only its
// depth (three LUT levels) before its registers, however the rest of the device maps (docs/rtl_pci.md).
(* keep_hierarchy *)
module rbcvr_pci_master #(
  parameter [3:0] FillCmd = 4'b1110,  // Memory Read Line
  parameter integer RegInputs = 0
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  input  wire [31:0] ad_i,
  input  wire [31:0] ad_r_i,
  input  wire        frame_n_i,
  input  wire        irdy_n_i,
  input  wire        trdy_n_i,
  input  wire        devsel_n_i,
  input  wire        stop_n_i,
  input  wire        gnt_n_i,
  output wire [31:0] ad_o,
  output wire        ad_oe_o,
  output wire [3:0]  cbe_o,
  output wire        cbe_oe_o,
  output wire        frame_n_o,
  output wire        frame_oe_o,
  output wire        irdy_n_o,
  output wire        irdy_oe_o,
  output wire        req_n_o,
  input  wire        bm_en_i,        // command register bit 2
  input  wire [7:0]  lat_timer_i,
  input  wire        fill_req_i,
  input  wire [31:0] fill_addr_i,
  output wire        fill_valid_o,
  output wire [1:0]  fill_idx_o,
  output wire [31:0] fill_data_o,
  output wire        fill_done_o,
  output wire        fill_err_o,
  output wire        rx_xfer_o,      // a read data phase completes this clock
  output wire        own_o,          // the master is on the bus (its own address phase too)
  output wire        addr_phase_o,   // ... and this clock is its address phase
  output wire        busy_o,         // a fill is in progress
  output wire        ev_master_abort_o,
  output wire        ev_target_abort_o
);
  localparam [2:0] Words = 3'd4;
  localparam [3:0] BytesAll = 4'b0000;

  // One-hot state: idle, waiting for the bus, address phase, data phases,
  // the clock after the final data phase.
  reg        s_idle_q, s_req_q, s_addr_q, s_data_q, s_end_q;
  reg [27:0] blk_q;             // fill_addr_i[31:4]
  reg [2:0]  rcv_q;             // words received, 0..4
  reg        frame_q, frame_oe_q;  // asserted = 1
  reg        irdy_q, irdy_oe_q;
  reg [31:0] ad_q;
  reg        ad_oe_q;
  reg [3:0]  cbe_q;
  reg        cbe_oe_q;
  reg        req_q;
  reg [7:0]  lt_q;
  reg        lt_zero_q;         // lt_q == 0, kept as a register (it meets pins in M_DATA)
  reg [2:0]  dcnt_q;            // clocks since the address phase, up to 4
  reg        dev_seen_q;
  reg        mab_q;             // master abort: FRAME# deasserted, ending
  reg        err_pend_q;        // this fill ends with fill_err_o
  reg        valid_q, done_q, err_q;
  reg [1:0]  idx_q;
  reg [31:0] data_q;
  reg        ev_ma_q, ev_ta_q;

  wire bus_idle = frame_n_i && irdy_n_i;
  wire gnt = !gnt_n_i;
  wire trdy = !trdy_n_i;
  wire stop = !stop_n_i;
  wire dev = !devsel_n_i;
  wire gnt_idle = gnt && bus_idle;
  // fill_req_i is still high in the clock of fill_done_o / fill_err_o.
  wire fill_new = fill_req_i && !done_q && !err_q && bm_en_i;
  wire start_idle = s_idle_q && fill_new && gnt_idle;
  wire start = start_idle || (s_req_q && gnt_idle);
  // Terms of registers only, ready before the pins of the clock arrive.
  wire ma_arm = !dev_seen_q && dcnt_q[2] && !err_pend_q;  // DEVSEL# later than A+4: master abort
  wire ta_arm = dev_seen_q && !err_pend_q;                 // STOP# without DEVSEL# now: target abort
  wire rcv2 = rcv_q == 3'd2;
  wire rcv3 = rcv_q == 3'd3;
  wire lt_cfg_zero = lat_timer_i == 8'd0;
  // IRDY# is asserted throughout M_DATA, so the pins decide the phase.
  wire xfer = s_data_q && trdy && dev;
  wire m_abort = s_data_q && ma_arm && !dev;
  wire t_abort = s_data_q && ta_arm && stop && !dev;
  wire done = s_data_q && (trdy || stop);
  // The phase just completed was the last one needed, or the bus must go.
  wire end_burst = done && (stop || rcv3 || (rcv2 && trdy && dev) || (lt_zero_q && !gnt));
  // The final data phase has completed (or a master abort ends): IRDY# is
  // driven high for a clock, FRAME# and C/BE# released.
  wire end_txn = s_data_q && (mab_q || (!frame_q && (trdy || stop || (ma_arm && !dev))));
  wire all_words = rcv_q == Words;

  // FRAME# is deasserted exactly at the start of the last phase needed: in the
  // address phase when one word is missing or the latency timer (loaded here)
  // has expired without GNT#, later with the phase before the last.
  wire frame_addr = !(rcv3 || (lt_cfg_zero && !gnt));
  wire frame_data = frame_q && !m_abort && !t_abort && !end_burst;
  wire frame_d = start || (s_addr_q && frame_addr) || (s_data_q && frame_data);
  // REQ# is held while FRAME# is; after a target termination it stays off
  // for the final phase and the idle clock, then asks again.
  wire req_d = (s_idle_q && fill_new) || s_req_q || (s_addr_q && frame_addr) ||
               (s_data_q && frame_data && !err_pend_q) || (s_end_q && !err_pend_q && !all_words);

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s_idle_q <= 1'b1;
      s_req_q <= 1'b0;
      s_addr_q <= 1'b0;
      s_data_q <= 1'b0;
      s_end_q <= 1'b0;
      blk_q <= 28'd0;
      rcv_q <= 3'd0;
      frame_q <= 1'b0;
      frame_oe_q <= 1'b0;
      irdy_q <= 1'b0;
      irdy_oe_q <= 1'b0;
      ad_q <= 32'd0;
      ad_oe_q <= 1'b0;
      cbe_q <= 4'h0;
      cbe_oe_q <= 1'b0;
      req_q <= 1'b0;
      lt_q <= 8'd0;
      lt_zero_q <= 1'b1;
      dcnt_q <= 3'd0;
      dev_seen_q <= 1'b0;
      mab_q <= 1'b0;
      err_pend_q <= 1'b0;
      valid_q <= 1'b0;
      done_q <= 1'b0;
      err_q <= 1'b0;
      idx_q <= 2'd0;
      data_q <= 32'd0;
      ev_ma_q <= 1'b0;
      ev_ta_q <= 1'b0;
    end else begin
      s_idle_q <= (s_idle_q && !fill_new) || (s_end_q && (err_pend_q || all_words));
      s_req_q <= (s_idle_q && fill_new && !gnt_idle) || (s_req_q && !gnt_idle) ||
                 (s_end_q && !err_pend_q && !all_words);
      s_addr_q <= start;
      s_data_q <= s_addr_q || (s_data_q && !end_txn);
      s_end_q <= end_txn;
      if (s_idle_q && fill_new) blk_q <= fill_addr_i[31:4];
      if (s_idle_q && fill_new) rcv_q <= 3'd0;
      else if (xfer) rcv_q <= rcv_q + 3'd1;
      frame_q <= frame_d;
      frame_oe_q <= start || (frame_oe_q && !end_txn);
      irdy_q <= s_addr_q || (irdy_q && !end_txn);
      irdy_oe_q <= s_addr_q || (irdy_oe_q && !s_end_q);
      // Bus parking: with GNT# on an idle bus the card drives AD and C/BE#
      // (0, the address when a fill starts); the address phase's turnaround
      // releases AD.
      ad_oe_q <= (s_idle_q || s_req_q) && gnt_idle;
      if (s_idle_q) ad_q <= fill_new ? {fill_addr_i[31:4], 4'h0} : 32'd0;
      else if (s_req_q) ad_q <= {blk_q, rcv_q[1:0], 2'b00};
      cbe_q <= start ? FillCmd : BytesAll;
      cbe_oe_q <= ((s_idle_q || s_req_q) && gnt_idle) || s_addr_q || (s_data_q && !end_txn);
      req_q <= req_d;
      // The latency timer starts at the address phase: loaded there, so that
      // no pin is on its path.
      // Once expired it stays so (and lt_q stops) until the next address phase.
      if (s_addr_q) lt_q <= lat_timer_i - 8'd1;
      else if (!lt_zero_q) lt_q <= lt_q - 8'd1;
      lt_zero_q <= s_addr_q ? lat_timer_i[7:1] == 7'd0 : (lt_zero_q || lt_q[7:1] == 7'd0);
      // Counts to 4 and stays (only "4 clocks and more" is asked).
      dcnt_q <= {!start && (dcnt_q[2] || (dcnt_q[1] && dcnt_q[0])),
                 !start && !dcnt_q[2] && (dcnt_q[1] ^ dcnt_q[0]),
                 !start && !dcnt_q[2] && !dcnt_q[0]};
      dev_seen_q <= !start && (dev_seen_q || dev);
      mab_q <= !start && (mab_q || (m_abort && frame_q));
      err_pend_q <= !(s_idle_q && fill_new) && (err_pend_q || m_abort || t_abort);
      valid_q <= xfer;
      if (xfer) idx_q <= rcv_q[1:0];
      done_q <= xfer && rcv3;
      err_q <= m_abort || t_abort;
      if (RegInputs == 0) begin
        if (xfer) data_q <= ad_i;
      end else if (valid_q) begin
        data_q <= ad_r_i;
      end
      ev_ma_q <= m_abort;
      ev_ta_q <= t_abort;
    end
  end

  // The state as one number (0 idle, 1 REQ#, 2 address, 3 data, 4 end) for
  // the waveform views (sim/rtl/*.gtkw); the logic uses the one-hot bits.
  /* verilator lint_off UNUSEDSIGNAL */
  wire [2:0] state_q = {s_end_q, s_addr_q || s_data_q, s_req_q || s_data_q};
  /* verilator lint_on UNUSEDSIGNAL */

  assign ad_o = ad_q;
  assign ad_oe_o = ad_oe_q;
  assign cbe_o = cbe_q;
  assign cbe_oe_o = cbe_oe_q;
  assign frame_n_o = !frame_q;
  assign frame_oe_o = frame_oe_q;
  assign irdy_n_o = !irdy_q;
  assign irdy_oe_o = irdy_oe_q;
  assign req_n_o = !req_q;
  assign fill_valid_o = valid_q;
  assign fill_idx_o = idx_q;
  assign fill_data_o = data_q;
  assign fill_done_o = done_q;
  assign fill_err_o = err_q;
  assign rx_xfer_o = xfer;
  assign own_o = s_addr_q || s_data_q || s_end_q;
  assign addr_phase_o = s_addr_q;
  assign busy_o = !s_idle_q;
  assign ev_master_abort_o = ev_ma_q;
  assign ev_target_abort_o = ev_ta_q;
  // A fill is a whole 16-byte block: the low address bits are not used.
  wire unused_fill_addr = ^fill_addr_i[3:0];
endmodule
