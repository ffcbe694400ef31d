// Formal property wrapper for rbcvr_pci_parity (PAR generation, the read
// and write data parity check, PERR#).  Every input is free (the unit has no
// protocol of its own to assume); only the reset is fixed: asserted in the
// first clock and never again.
`default_nettype none
// Lint: the ports and parameters are read only by the properties (under
// FORMAL), and some outputs of the unit by none; the formal reset is a plain
// register that the unit uses as its asynchronous reset.
/* verilator lint_off UNUSEDSIGNAL */
/* verilator lint_off UNUSEDPARAM */
/* verilator lint_off SYNCASYNCNET */

module rbcvr_pci_parity_props (
  input wire        clk,
  input wire [31:0] ad_i,
  input wire [3:0]  cbe_i,
  input wire        par_i,
  input wire        ad_oe_i,
  input wire        rx_xfer_i,
  input wire        rx_master_i,
  input wire        per_en_i
);
`ifdef FORMAL
  reg rst_q = 1'b0;
  reg past_q = 1'b0, past2_q = 1'b0;
  always @(posedge clk) begin
    rst_q <= 1'b1;
    past_q <= rst_q;
    past2_q <= past_q;
  end

  wire par_o, par_oe_o, perr_n_o, perr_oe_o, perr_det_o, perr_master_o;
  rbcvr_pci_parity dut (
    .clk_i(clk), .rst_ni(rst_q),
    .ad_i(ad_i), .cbe_i(cbe_i), .par_i(par_i), .ad_oe_i(ad_oe_i),
    .rx_xfer_i(rx_xfer_i), .rx_master_i(rx_master_i), .per_en_i(per_en_i),
    .par_o(par_o), .par_oe_o(par_oe_o), .perr_n_o(perr_n_o), .perr_oe_o(perr_oe_o),
    .perr_det_o(perr_det_o), .perr_master_o(perr_master_o)
  );

  // The parity of a clock's AD and C/BE#, and whether a received data
  // phase's PAR (one clock later) disagrees with it.
  reg p_par = 1'b0, p_oe = 1'b0, p_rx = 1'b0, p_rxm = 1'b0;
  reg bad_q = 1'b0, bad_m_q = 1'b0, perr_q = 1'b0;
  wire bad = past_q && p_rx && (par_i != p_par);
  always @(posedge clk) begin
    p_par <= ^{ad_i, cbe_i};
    p_oe <= ad_oe_i;
    p_rx <= rx_xfer_i;
    p_rxm <= rx_master_i;
    bad_q <= bad;
    bad_m_q <= bad && p_rxm;
    perr_q <= bad && per_en_i;
  end

`ifndef FORMAL_COVER
  always @(*) begin
    if (past_q) begin
      // PAR: driven in the clock after the unit drove AD, and then even
      // parity over AD, C/BE# and PAR of the clock before.
      assert(par_oe_o == p_oe);
      if (par_oe_o) assert(par_o == p_par);
    end
    if (past2_q) begin
      // PERR# two clocks after a received data phase with bad parity, when
      // parity error response is on; the error reported either way.
      assert(perr_n_o == !perr_q);
      assert(perr_det_o == bad_q);
      assert(perr_master_o == bad_m_q);
      // PERR# is driven while asserted and for one clock after, never else.
      if (!perr_n_o) assert(perr_oe_o);
    end
  end
  reg p_perr_oe = 1'b0, p_perr_n = 1'b1;
  always @(posedge clk) begin
    p_perr_oe <= perr_oe_o;
    p_perr_n <= perr_n_o;
  end
  always @(*) begin
    if (past2_q && perr_oe_o) assert(!perr_n_o || !p_perr_n);
    if (past2_q && p_perr_oe && !perr_oe_o) assert(p_perr_n);
  end
`endif

`include "rbcvr_formal.vh"
  always @(posedge clk) begin
    if (past2_q) begin
      `RBCVR_FCOVER(1, !perr_n_o && perr_master_o)   // PERR# for a fill word
    end
  end
`undef RBCVR_FCOVER
`endif
endmodule
/* verilator lint_on SYNCASYNCNET */
/* verilator lint_on UNUSEDPARAM */
/* verilator lint_on UNUSEDSIGNAL */
`default_nettype wire
