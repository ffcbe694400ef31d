// Functional cover points of rbcvr_cache_ctrl: the k+1 card's cache
// controller: hits and misses of each VU, a hit on the block being filled, a
// miss waiting behind a fill, a fill's error.
// Simulation only: bound into every rbcvr_cache_ctrl by rbcvr_cover_binds.v in the
// coverage build (RBCVR_COVER), ports connected by name (.*) to the unit's
// own signals; see rbcvr_pci_target_cover.v.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_cache_ctrl_cover (
  input wire       clk_i,
  input wire       tag_hit,
  input wire       lk_miss,
  input wire       lk_wait,
  input wire       vu_q,
  input wire       m_q,
  input wire       f_end,
  input wire       fill_err_i
);
`ifdef RBCVR_COVER
  c_hit_vu0:   cover property (@(posedge clk_i) tag_hit && !vu_q);
  c_hit_vu1:   cover property (@(posedge clk_i) tag_hit && vu_q);
  c_miss_vu0:  cover property (@(posedge clk_i) lk_miss && !vu_q);
  c_miss_vu1:  cover property (@(posedge clk_i) lk_miss && vu_q);
  c_hit_wait:  cover property (@(posedge clk_i) lk_wait);
  c_miss_wait: cover property (@(posedge clk_i) m_q);
  c_fill_err:  cover property (@(posedge clk_i) f_end && fill_err_i);
`endif
endmodule
