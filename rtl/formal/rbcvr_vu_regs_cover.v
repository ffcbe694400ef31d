// Functional cover points of rbcvr_vu_regs: a ray started from each of the
// two shadow sets (the increment-SRAM banks the START swaps). (A write while
// a start is pending is no cover point: the PCI device retries a ray write
// until the shadow set is free, so the VU never sees one.)
// Simulation only: bound into every rbcvr_vu_regs by rbcvr_cover_binds.v in the
// coverage build (RBCVR_COVER), ports connected by name (.*) to the unit's
// own signals; see rbcvr_pci_target_cover.v.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_vu_regs_cover (
  input wire       clk_i,
  input wire       start_i,
  input wire       abank_q
);
`ifdef RBCVR_COVER
  c_start_set0:  cover property (@(posedge clk_i) start_i && !abank_q);
  c_start_set1:  cover property (@(posedge clk_i) start_i && abank_q);
`endif
endmodule
