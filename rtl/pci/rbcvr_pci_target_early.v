// The target's early terms for rbcvr_pci_target_late, from registers only
// (and wait_i, the register port's answer): the pointer enable
// ptr_mv = s_idle || can_present && (pres_first || next_phase) as
// (s_idle || can_present) && (s_idle || pres_first || next_phase), the second
// factor in the two cases IRDY# and FRAME# leave (a phase completes into
// another one, or not).
//
// keep_hierarchy: ABC maps this module on its own, at its own depth (a LUT
// level for the first factor, two for the second), so that these terms and
// the late stage stay within the levels a clock enable allows from a
// register (docs/rtl_pci.md).
(* keep_hierarchy *)
module rbcvr_pci_target_early (
  input  wire s_idle_i,
  input  wire s_dec_i,
  input  wire s_data_i,
  input  wire retry_i,
  input  wire first_i,
  input  wire write_i,
  input  wire wait_i,
  input  wire rd_valid_i,
  input  wire trdy_i,       // trdy_q, stop_q: asserted = 1
  input  wire stop_i,
  output wire cp_idle_o,    // s_idle || can_present
  output wire pf_wait_o,    // s_idle || pres_first: no phase completes into another
  output wire pf_next_o     // ... or next_phase if one does
);
  wire can_present = write_i ? !wait_i : rd_valid_i;
  wire pres_first = (s_dec_i && !retry_i) || (s_data_i && first_i);
  assign cp_idle_o = s_idle_i || can_present;
  assign pf_wait_o = s_idle_i || pres_first;
  assign pf_next_o = s_idle_i || pres_first || (trdy_i && !stop_i);
endmodule
