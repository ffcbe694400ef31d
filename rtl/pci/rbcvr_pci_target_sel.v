// The result select's last stage (rbcvr_pci_target, StreamResults = 1):
// sel_q's next value is one of two terms of registers, chosen by the
// pointer enable ptr_mv from rbcvr_pci_target_late. The enable sees IRDY#
// and FRAME# through one LUT, so the select must take it through one more
// and no deeper.
//
// keep_hierarchy: ABC maps this module on its own (one LUT3 a bit), so that
// the pins meet two LUT levels before sel_q and the terms one, however the
// target's netlist maps around it (docs/rtl_pci.md, "Measured").
(* keep_hierarchy *)
module rbcvr_pci_target_sel (
  input  wire       ptr_mv_i,   // s_idle || present
  input  wire [2:0] sel_mv_i,   // the select if the pointer moves (or loads while idle)
  input  wire [2:0] sel_st_i,   // ... if it stays
  output wire [2:0] sel_d_o
);
  assign sel_d_o = ptr_mv_i ? sel_mv_i : sel_st_i;
endmodule
