// The target's pointer enable and rdv_q's next value, the last stage before
// ptr_q, last_q, the result select and rdv_q: IRDY# and FRAME# choose
// between two terms of registers only (rbcvr_pci_target_early); rdv_q's
// next value is one of two terms of registers, chosen by the enable.
//
// IRDY# and FRAME# come from the pins about one LUT level later than the
// flip-flops, and both values see them (a phase that completes with FRAME#
// still asserted presents the next one). Split at the pins (a Shannon
// expansion), the enable is one five-input LUT (the XC3000 CLB's F mode) of
// the two pins and three early terms, rdv_q's next value one more LUT.
// keep_hierarchy makes the boundary hold in the area flow: ABC maps this
// module on its own, so the pins meet only these LUTs before the flip-flops
// wherever ABC places the rest of the logic; a designer would place and
// constrain the same LUTs (docs/rtl_pci.md).
(* keep_hierarchy *)
module rbcvr_pci_target_late (
  input  wire irdy_n_i,
  input  wire frame_n_i,
  input  wire cp_idle_i,   // s_idle || can_present
  input  wire pf_wait_i,   // s_idle || pres_first
  input  wire pf_next_i,   // s_idle || pres_first || trdy_q && !stop_q
  input  wire rdv_mv_i,    // the data at ptr_o is there next clock if the pointer moves
  input  wire rdv_st_i,    // ... if it stays
  output wire ptr_mv_o,    // s_idle || present
  output wire rdv_d_o
);
  wire next = !irdy_n_i && !frame_n_i;
  assign ptr_mv_o = cp_idle_i && (next ? pf_next_i : pf_wait_i);
  assign rdv_d_o = ptr_mv_o ? rdv_mv_i : rdv_st_i;
endmodule
