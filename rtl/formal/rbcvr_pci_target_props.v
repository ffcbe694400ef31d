// Formal property wrapper for rbcvr_pci_target as the board's PCI device has
// it (RegInputs = 1: the decode from the input flip-flops, slow DEVSEL#;
// StreamResults = 1). The wrapper forms the decode as rbcvr_pci_unit does
// (the address phase, the command's direction and AD[11:0] from registered
// pins); whether the cycle is for the card (IDSEL, BAR0), the register
// file's answers (window ends, Retry, the read data) are free but for
// the window ends at each region's last word.
//
// Assumed of the bus: any legal host master (an address phase only after an
// idle clock, IRDY# held until its data phase completes, FRAME# deasserted
// only with IRDY# and then kept so, FRAME# deasserted after STOP#, IRDY#
// released after the final phase); the other targets' TRDY#/STOP# are free
// in transactions that are not the card's. Of the register file: the write wait
// and the local-bus busy each last at most 3 clocks (a ray tail), and the
// result window is ptr_o's regions 6 and 7, as rbcvr_pci_regs has them.
//
// Groups (FORMAL_GROUP): 1 the handshake (TRDY#/STOP# only with DEVSEL#,
// each held until its phase or transaction ends, DEVSEL# to the end), the
// sustained tri-state and the turnaround of the control lines and AD;
// 2 the latency limits (the first TRDY#/STOP# by A+16, each later one within
// 8 clocks of the previous completed data phase); 3 the completed data phases
// (a write or read strobe exactly for each, at the next word address, with
// that phase's byte enables).
`default_nettype none
// Lint: the ports are read only by the properties (under FORMAL), and some
// outputs of the unit by none; the formal reset is a plain register that the
// unit uses as its asynchronous reset.
/* verilator lint_off UNUSEDSIGNAL */
/* verilator lint_off SYNCASYNCNET */

module rbcvr_pci_target_props (
  input wire        clk,
  input wire [31:0] ad_i,
  input wire [3:0]  cbe_i,
  input wire        frame_n_i,
  input wire        irdy_n_i,
  input wire        cfg_pin_i,     // a configuration cycle for the card (IDSEL, type 0)
  input wire        mem_pin_i,     // a memory command at BAR0
  input wire        mem_en_i,
  input wire [31:0] rd_data_i,
  input wire        last_i,
  input wire        last_next_i,
  input wire        chk_last_i,
  input wire        retry_i,
  input wire        wait_i,
  input wire        ld_busy_i,
  input wire        o_trdy_n_i,    // another target's TRDY#, STOP#
  input wire        o_stop_n_i
);
`ifdef FORMAL
  reg rst_q = 1'b0;
  reg past_q = 1'b0;
  always @(posedge clk) begin
    rst_q <= 1'b1;
    past_q <= rst_q;
  end

  // The unit's input flip-flops and decode (rbcvr_pci_unit, RegInputs = 1).
  reg [31:0] ad_r_q = 32'd0;
  reg [3:0]  cbe_r_q = 4'hF;
  reg        frame_r_q = 1'b1, irdy_r_q = 1'b1;
  reg        ap_r_q = 1'b0, cfg_r_q = 1'b0, mem_r_q = 1'b0;
  wire ap_pin = !frame_n_i && frame_r_q && irdy_r_q;
  always @(posedge clk) begin
    ad_r_q <= ad_i;
    cbe_r_q <= cbe_i;
    frame_r_q <= frame_n_i;
    irdy_r_q <= irdy_n_i;
    ap_r_q <= rst_q && ap_pin;
    cfg_r_q <= cfg_pin_i;
    mem_r_q <= mem_pin_i;
  end

  wire [31:0] ad_o;
  wire        ad_oe_o, trdy_n_o, stop_n_o, devsel_n_o, ctl_oe_o, cfg_o, write_o;
  wire [9:0]  ptr_o, wr_addr_o, rd_addr_o;
  wire [1:0]  res_rd_o;
  wire [2:0]  sel_o;
  wire        wr_o, rd_o;
  wire [31:0] wr_data_o;
  wire [3:0]  wr_be_o;
  rbcvr_pci_target #(.RegInputs(1), .StreamResults(1)) dut (
    .clk_i(clk), .rst_ni(rst_q),
    .ad_i(ad_i), .cbe_i(cbe_i), .frame_n_i(frame_n_i), .irdy_n_i(irdy_n_i),
    .dec_addr_phase_i(ap_r_q), .dec_cfg_i(cfg_r_q), .dec_mem_i(mem_r_q),
    .dec_write_i(cbe_r_q[0]), .dec_ad_i(ad_r_q[11:0]), .ld_busy_i(ld_busy_i),
    .ad_o(ad_o), .ad_oe_o(ad_oe_o), .trdy_n_o(trdy_n_o), .stop_n_o(stop_n_o),
    .devsel_n_o(devsel_n_o), .ctl_oe_o(ctl_oe_o), .mem_en_i(mem_en_i), .master_own_i(1'b0),
    .cfg_o(cfg_o), .write_o(write_o), .ptr_o(ptr_o), .rd_data_i(rd_data_i),
    .last_i(last_i), .last_next_i(last_next_i), .chk_last_i(chk_last_i), .retry_i(retry_i),
    .wait_i(wait_i), .res_i(ptr_o[9:8] == 2'b11), .res_rd_o(res_rd_o), .sel_o(sel_o),
    .wr_o(wr_o), .wr_addr_o(wr_addr_o), .wr_data_o(wr_data_o), .wr_be_o(wr_be_o),
    .rd_o(rd_o), .rd_addr_o(rd_addr_o)
  );

  // The bus as the host sees it: the card's lines while it drives them.
  wire trdy_n = ctl_oe_o ? trdy_n_o : o_trdy_n_i;
  wire stop_n = ctl_oe_o ? stop_n_o : o_stop_n_i;
  wire irdy = !irdy_n_i;
  wire done = irdy && (!trdy_n || !stop_n);         // a data phase completes
  wire final_done = done && frame_n_i;               // ... the transaction's last

  // The monitor: the card's transaction from its address phase (ap_pin with
  // the card's decode), the clocks since it and since the last completed
  // data phase, the word address the next phase completes at, the direction.
  reg        p_frame_n = 1'b1, p_irdy_n = 1'b1, p_done = 1'b0, p_final = 1'b0, p_final2 = 1'b0;
  reg        p_stop_n = 1'b1, p_trdy_n = 1'b1, p_devsel_n = 1'b1, p_ctl_oe = 1'b0, p_ad_oe = 1'b0;
  reg        p_ap = 1'b0, p_bus_stop = 1'b0;
  reg        txn_q = 1'b0;       // a transaction on the bus (address phase to its final phase)
  reg        mine_q = 1'b0;      // ... that the card claimed (DEVSEL# seen)
  reg        rd_txn_q = 1'b0;    // ... a read
  reg        first_q = 1'b1;     // no data phase of it has completed yet
  reg [4:0]  since_a = 5'd0, since_d = 5'd0;
  reg [9:0]  exp_q = 10'd0;
  reg        linear_q = 1'b1;
  wire       mine = mine_q || (ctl_oe_o && !devsel_n_o);
  always @(posedge clk) begin
    p_frame_n <= frame_n_i;
    p_irdy_n <= irdy_n_i;
    p_done <= done;
    p_final <= final_done;
    p_final2 <= p_final;
    p_stop_n <= stop_n_o;
    p_trdy_n <= trdy_n_o;
    p_devsel_n <= devsel_n_o;
    p_ctl_oe <= ctl_oe_o;
    p_ad_oe <= ad_oe_o;
    p_ap <= ap_pin;
    // STOP# seen in this transaction: the host must then end it.
    p_bus_stop <= txn_q && !final_done && (p_bus_stop || !stop_n);
    txn_q <= (txn_q && !final_done) || (rst_q && ap_pin);
    mine_q <= (ap_pin ? 1'b0 : mine_q || (ctl_oe_o && !devsel_n_o)) && !final_done;
    if (ap_pin) begin
      rd_txn_q <= !cbe_i[0];
      first_q <= 1'b1;
      since_a <= 5'd0;
    end else begin
      if (done) first_q <= 1'b0;
      if (since_a != 5'd31) since_a <= since_a + 5'd1;
    end
    since_d <= (done || ap_pin) ? 5'd0 : (since_d != 5'd31 ? since_d + 5'd1 : since_d);
    // The decode clock (A+1): the first word address, as the target takes it.
    if (ap_r_q) begin
      exp_q <= cfg_r_q ? {4'h0, ad_r_q[7:2]} : ad_r_q[11:2];
      linear_q <= cfg_r_q || ad_r_q[1:0] == 2'b00;
    end else if (done && !trdy_n && mine) begin
      exp_q <= exp_q + 10'd1;
    end
  end

  // ---- The host master (any legal one) -------------------------------------
  reg [2:0] wcnt0 = 3'd0, wcnt1 = 3'd0;
  // The transaction is the card's (its decode, in the clock after the
  // address phase): no other target answers it.
  reg  card_q = 1'b0;
  wire card = ap_r_q ? (cfg_r_q || (mem_r_q && mem_en_i)) : card_q;
  always @(posedge clk) begin
    wcnt0 <= wait_i ? wcnt0 + 3'd1 : 3'd0;
    wcnt1 <= ld_busy_i ? wcnt1 + 3'd1 : 3'd0;
    card_q <= card && !final_done && !ap_pin;
  end
  always @(*) begin
    if (!rst_q) assume(frame_n_i && irdy_n_i);
    // A new address phase only after an idle clock; IRDY# deasserted in it.
    if (!frame_n_i && p_frame_n) assume(p_irdy_n && irdy_n_i);
    if (past_q) begin
      // FRAME# deasserted only with IRDY# asserted, and kept so until the
      // transaction ends (the bus idle).
      if (frame_n_i && !p_frame_n) assume(irdy);
      if (p_frame_n && !p_irdy_n && !p_done) assume(frame_n_i);
      // IRDY# held from its assertion until the data phase completes;
      // released in the clock after the final one.
      if (!p_irdy_n && !p_done) assume(irdy);
      if (p_final) assume(irdy_n_i && frame_n_i);
      // After STOP#, the next phase the host completes is the last.
      if (p_bus_stop && irdy) assume(frame_n_i);
      // IRDY# only inside a transaction.
      if (!txn_q) assume(irdy_n_i);
      // Only the card answers its own transactions.
      if (card) assume(o_trdy_n_i && o_stop_n_i);
    end
    // The register file: every 128-word region ends a window (its windows
    // may end earlier, anywhere), so no burst runs from one region into the
    // next; the write wait and the local-bus busy are short.
    if (ptr_o[6:0] == 7'h7E) assume(last_next_i);
    if (ptr_o[6:0] == 7'h7F) assume(last_i);
    if (ad_r_q[8:2] == 7'h7F) assume(chk_last_i);
    if (wcnt0 >= 3'd3) assume(!wait_i);
    if (wcnt1 >= 3'd3) assume(!ld_busy_i);
  end

`ifdef FORMAL_GROUP
  localparam integer Group = `FORMAL_GROUP;
`else
  localparam integer Group = 0;
`endif
  wire g1 = past_q && (Group == 0 || Group == 1);
  wire g2 = past_q && (Group == 0 || Group == 2);
  wire g3 = past_q && (Group == 0 || Group == 3);
`ifndef FORMAL_COVER
  always @(*) begin
    if (g1) begin
      // TRDY# and STOP# only with DEVSEL#, all three only while driven.
      if (ctl_oe_o && !trdy_n_o) assert(!devsel_n_o);
      if (ctl_oe_o && !stop_n_o) assert(!devsel_n_o);
      if (!ctl_oe_o) assert(trdy_n_o && stop_n_o && devsel_n_o);
      // TRDY# held until its data phase completes (IRDY#); STOP# until
      // FRAME# is deasserted and then until the final phase completes;
      // DEVSEL# until the final phase (the card never target-aborts).
      if (p_ctl_oe && !p_trdy_n && !p_done) assert(!trdy_n_o);
      if (p_ctl_oe && !p_stop_n && !p_final) assert(!stop_n_o);
      if (p_ctl_oe && !p_devsel_n && !p_final) assert(!devsel_n_o);
      // After the final phase: the lines driven high for one clock, then
      // released (sustained tri-state); no line is released while low.
      if (p_final && p_ctl_oe) assert(ctl_oe_o && trdy_n_o && stop_n_o && devsel_n_o);
      if (p_final2) assert(!ctl_oe_o);
      if (p_ctl_oe && !ctl_oe_o) assert(p_trdy_n && p_stop_n && p_devsel_n);
      // Turnaround: nothing driven in the address phase or the clock after
      // it; AD only in a read the card claimed, and released in the clock
      // after the final phase.
      if (ap_pin || p_ap) assert(!ctl_oe_o && !ad_oe_o);
      if (ad_oe_o) assert(txn_q && rd_txn_q && !devsel_n_o);
      if (p_final) assert(!ad_oe_o);
      // The card drives the control lines only in a transaction, or in the
      // clock after its final phase.
      if (ctl_oe_o) assert(txn_q || p_final);
    end
    if (g2) begin
      // Initial latency: TRDY# or STOP# by A+16; subsequent: within 8
      // clocks of the previous completed data phase.
      // (since_a is k - 1 in clock A+k, since_d likewise.)
      if (txn_q && mine && first_q && since_a >= 5'd15) assert(!trdy_n_o || !stop_n_o);
      if (txn_q && mine && !first_q && since_d >= 5'd7) assert(!trdy_n_o || !stop_n_o);
    end
    if (g3) begin
      // A strobe exactly for each completed data phase with data, at the
      // next word address, with that phase's byte enables.
      if (mine && irdy && !trdy_n_o) assert(wr_o || rd_o);
      if (wr_o || rd_o) assert(mine && irdy && !trdy_n_o);
      if (wr_o) assert(!rd_txn_q && wr_be_o == ~cbe_i && wr_data_o == ad_i && wr_addr_o == exp_q);
      if (rd_o) assert(rd_txn_q && rd_addr_o == exp_q);
      // A burst in an order the target does not take ends with the first.
      if ((wr_o || rd_o) && !linear_q && !first_q) assert(1'b0);
    end
  end
`endif

  // Covers.
  reg burst_be_q = 1'b0, seen_wait_q = 1'b0, moved_q = 1'b0;
  reg [3:0] p_be = 4'h0;
  always @(posedge clk) begin
    if (wr_o) p_be <= cbe_i;
    burst_be_q <= txn_q && !final_done && (burst_be_q || (wr_o && !first_q && cbe_i != p_be));
    seen_wait_q <= txn_q && !final_done && (seen_wait_q || (mine_q && !first_q && irdy_n_i));
    moved_q <= !ap_pin && (moved_q || (done && !trdy_n));
  end
`include "rbcvr_formal.vh"
  always @(posedge clk) begin
    if (past_q) begin
      `RBCVR_FCOVER(1, wr_o && frame_n_i && burst_be_q)               // a burst write, byte enables changed
      `RBCVR_FCOVER(2, p_final && !p_stop_n && p_trdy_n && !moved_q)  // a Retry
      `RBCVR_FCOVER(3, rd_o && rd_addr_o[9:8] == 2'b11 && frame_n_i && seen_wait_q)  // a result burst with a master wait
      `RBCVR_FCOVER(4, p_final && !p_stop_n && p_trdy_n && moved_q)   // a disconnect without data
    end
  end
`undef RBCVR_FCOVER
`endif
endmodule
/* verilator lint_on SYNCASYNCNET */
/* verilator lint_on UNUSEDSIGNAL */
`default_nettype wire
