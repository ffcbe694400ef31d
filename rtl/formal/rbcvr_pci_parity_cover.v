// Functional cover points of the parity unit: a parity error detected in a
// received data phase, in a fill word, and PERR# driven. Simulation only,
// bound by rbcvr_cover_binds.v (RBCVR_COVER); see rbcvr_pci_target_cover.v.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_pci_parity_cover (
  input wire clk_i,
  input wire perr_det_o,
  input wire perr_master_o,
  input wire perr_n_o,
  input wire perr_oe_o
);
`ifdef RBCVR_COVER
  c_perr_detected: cover property (@(posedge clk_i) perr_det_o);
  c_perr_fill:     cover property (@(posedge clk_i) perr_master_o);
  c_perr_driven:   cover property (@(posedge clk_i) perr_oe_o && !perr_n_o);
`endif
endmodule
