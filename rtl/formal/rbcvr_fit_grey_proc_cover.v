// Functional cover points of rbcvr_fit_grey_proc: every raypoint class of the
// board's VU at its retire (empty, discarded, below the threshold, full
// opaque, full translucent).
// Simulation only: bound into every rbcvr_fit_grey_proc by rbcvr_cover_binds.v in the
// coverage build (RBCVR_COVER), ports connected by name (.*) to the unit's
// own signals; see rbcvr_pci_target_cover.v.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_fit_grey_proc_cover (
  input wire       clk_i,
  input wire       ret8_q,
  input wire       e8_q,
  input wire       d8_q,
  input wire       b8_q,
  input wire       o8_q
);
`ifdef RBCVR_COVER
  wire full = ret8_q && !e8_q && !d8_q && !b8_q;
  c_rp_empty:       cover property (@(posedge clk_i) ret8_q && e8_q);
  c_rp_discarded:   cover property (@(posedge clk_i) ret8_q && d8_q);
  c_rp_below:       cover property (@(posedge clk_i) ret8_q && b8_q);
  c_rp_full_opaque: cover property (@(posedge clk_i) full && o8_q);
  c_rp_full_transl: cover property (@(posedge clk_i) full && !o8_q);
`endif
endmodule
