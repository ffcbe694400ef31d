// Functional cover points of the PCI target (docs/formal.md, "Coverage"):
// every transaction kind it claims and every way a transaction ends, the
// wait states of both sides and byte enables. Simulation only: bound into
// every rbcvr_pci_target by rbcvr_cover_binds.v in the coverage build
// (RBCVR_COVER), where its ports connect by name (.*) to the target's own
// signals; synthesis never reads this file. The user coverage of the
// simulator build counts the points, scripts/coverage.sh checks them.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_pci_target_cover (
  input wire       clk_i,
  input wire       frame_n_i,
  input wire       irdy_n_i,
  input wire [3:0] cbe_i,
  input wire       s_data_q,
  input wire       s_turn_q,
  input wire       cfg_q,
  input wire       write_q,
  input wire       strm_q,
  input wire       trdy_q,
  input wire       stop_q,
  input wire       devsel_q,
  input wire       first_q,
  input wire       xfer
);
`ifdef RBCVR_COVER
  // A word has moved in this transaction (Retry versus a disconnect
  // without data), and the previous clock's phase completed with FRAME#
  // asserted (a burst).
  reg data_seen_q = 1'b0;
  reg burst_q = 1'b0;
  always @(posedge clk_i) begin
    data_seen_q <= s_data_q && !s_turn_q && (data_seen_q || xfer);
    burst_q <= xfer && !frame_n_i;
  end
  wire irdy = !irdy_n_i;
  wire final_phase = s_data_q && frame_n_i && irdy;

  // Kinds (a completed data phase of each).
  c_cfg_read:     cover property (@(posedge clk_i) xfer && cfg_q && !write_q);
  c_cfg_write:    cover property (@(posedge clk_i) xfer && cfg_q && write_q);
  c_mem_write:    cover property (@(posedge clk_i) xfer && !cfg_q && write_q);
  c_mem_read:     cover property (@(posedge clk_i) xfer && !cfg_q && !write_q && !strm_q);
  c_result_read:  cover property (@(posedge clk_i) xfer && !cfg_q && !write_q && strm_q);
  c_burst_write:  cover property (@(posedge clk_i) xfer && write_q && burst_q);
  c_burst_read:   cover property (@(posedge clk_i) xfer && !write_q && burst_q);
  // Terminations: the final phase of each.
  c_completion:   cover property (@(posedge clk_i) final_phase && trdy_q && !stop_q);
  c_retry:        cover property (@(posedge clk_i) irdy && s_data_q && stop_q && !trdy_q && !data_seen_q);
  c_disc_data:    cover property (@(posedge clk_i) irdy && s_data_q && stop_q && trdy_q);
  c_disc_nodata:  cover property (@(posedge clk_i) irdy && s_data_q && stop_q && !trdy_q && data_seen_q);
  // Wait states: the target's (DEVSEL# without TRDY# or STOP#, the master
  // ready) and the master's (IRDY# deasserted in a data phase).
  c_target_wait:  cover property (@(posedge clk_i) s_data_q && devsel_q && irdy && !trdy_q && !stop_q);
  c_master_wait:  cover property (@(posedge clk_i) s_data_q && devsel_q && !first_q && irdy_n_i && !frame_n_i);
  // Byte enables: a partial write. (Byte enables that change between two
  // phases of one burst are no cover point here: the host model never does
  // it; the target's proof, group 3, covers and proves it.)
  c_partial_write: cover property (@(posedge clk_i) xfer && write_q && cbe_i != 4'h0);
`endif
endmodule
