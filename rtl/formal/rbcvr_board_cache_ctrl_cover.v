// Functional cover points of the board's cache controller: hits and misses
// of each VU, a hit under the other VU's fill, deferred lookups, a fill's
// error and parity error, the clear of a failed line and the valid sweep.
// Simulation only, bound into every rbcvr_board_cache_ctrl by
// rbcvr_cover_binds.v (RBCVR_COVER); see rbcvr_pci_target_cover.v.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_board_cache_ctrl_cover (
  input wire clk_i,
  input wire lk,
  input wire hit,
  input wire miss,
  input wire defer,
  input wire replay,
  input wire vu_q,
  input wire hit_go,
  input wire hp_q,
  input wire afly,
  input wire fill_end,
  input wire fill_err_i,
  input wire fill_perr_i,
  input wire answer_fill,
  input wire aerr_q,
  input wire kw_q,
  input wire clear_q,
  input wire sweep_start,
  input wire qmove
);
`ifdef RBCVR_COVER
  c_hit_vu0:      cover property (@(posedge clk_i) lk && hit && !vu_q);
  c_hit_vu1:      cover property (@(posedge clk_i) lk && hit && vu_q);
  c_miss_vu0:     cover property (@(posedge clk_i) miss && !vu_q);
  c_miss_vu1:     cover property (@(posedge clk_i) miss && vu_q);
  c_hit_under_fill: cover property (@(posedge clk_i) hit_go && afly);
  c_hit_waits_cd: cover property (@(posedge clk_i) hp_q);
  c_defer:        cover property (@(posedge clk_i) defer);
  c_replay:       cover property (@(posedge clk_i) replay);
  c_fill_answer:  cover property (@(posedge clk_i) answer_fill && !aerr_q);
  c_fill_err_answer: cover property (@(posedge clk_i) answer_fill && aerr_q);
  c_fill_perr:    cover property (@(posedge clk_i) fill_perr_i);
  c_line_clear:   cover property (@(posedge clk_i) kw_q);
  c_sweep_start:  cover property (@(posedge clk_i) sweep_start);
  c_queue_move:   cover property (@(posedge clk_i) qmove);
`endif
endmodule
