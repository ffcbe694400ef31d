// Functional cover points of rbcvr_grey_proc: every raypoint class of the
// paper's VU at its retire (empty, discarded, below the threshold, full
// opaque, full translucent).
// Simulation only: bound into every rbcvr_grey_proc by rbcvr_cover_binds.v in the
// coverage build (RBCVR_COVER), ports connected by name (.*) to the unit's
// own signals; see rbcvr_pci_target_cover.v.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_grey_proc_cover (
  input wire       clk_i,
  input wire       retire,
  input wire       st3_empty_q,
  input wire       st3_discard_q,
  input wire       st3_below_q,
  input wire       st3_opaque_q
);
`ifdef RBCVR_COVER
  wire full = retire && !st3_empty_q && !st3_discard_q && !st3_below_q;
  c_rp_empty:       cover property (@(posedge clk_i) retire && st3_empty_q);
  c_rp_discarded:   cover property (@(posedge clk_i) retire && st3_discard_q);
  c_rp_below:       cover property (@(posedge clk_i) retire && st3_below_q);
  c_rp_full_opaque: cover property (@(posedge clk_i) full && st3_opaque_q);
  c_rp_full_transl: cover property (@(posedge clk_i) full && !st3_opaque_q);
`endif
endmodule
