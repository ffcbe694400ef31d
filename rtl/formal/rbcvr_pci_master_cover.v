// Functional cover points of the PCI master (the line fills): how a fill's
// transactions end and the target's wait states. Simulation only, bound
// into every rbcvr_pci_master by rbcvr_cover_binds.v (RBCVR_COVER); see
// rbcvr_pci_target_cover.v.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_pci_master_cover (
  input wire       clk_i,
  input wire       s_data_q,
  input wire       s_addr_q,
  input wire [2:0] rcv_q,
  input wire       frame_q,
  input wire       trdy,
  input wire       stop,
  input wire       dev,
  input wire       gnt,
  input wire       lt_zero_q,
  input wire       m_abort,
  input wire       t_abort,
  input wire       fill_done_o,
  input wire       fill_err_o
);
`ifdef RBCVR_COVER
  // A word has moved in this transaction.
  reg data_seen_q = 1'b0;
  always @(posedge clk_i) data_seen_q <= s_data_q && (data_seen_q || (trdy && dev));

  c_fill_done:    cover property (@(posedge clk_i) fill_done_o);
  c_fill_err:     cover property (@(posedge clk_i) fill_err_o);
  c_m_completion: cover property (@(posedge clk_i) s_data_q && !frame_q && trdy && dev && !stop);
  c_m_retry:      cover property (@(posedge clk_i) s_data_q && stop && dev && !trdy && !data_seen_q);
  c_m_disc_data:  cover property (@(posedge clk_i) s_data_q && stop && dev && trdy && rcv_q != 3'd3);
  c_m_disc_nodata: cover property (@(posedge clk_i) s_data_q && stop && dev && !trdy && data_seen_q);
  c_m_target_abort: cover property (@(posedge clk_i) t_abort);
  c_m_master_abort: cover property (@(posedge clk_i) m_abort);
  c_m_resume:     cover property (@(posedge clk_i) s_addr_q && rcv_q != 3'd0);
  c_m_lat_timer:  cover property (@(posedge clk_i) s_data_q && frame_q && trdy && dev && lt_zero_q && !gnt);
  c_m_target_wait: cover property (@(posedge clk_i) s_data_q && dev && !trdy && !stop);
`endif
endmodule
