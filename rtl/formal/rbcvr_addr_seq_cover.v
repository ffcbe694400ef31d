// Functional cover points of rbcvr_addr_seq: every skip code (0 to 7) of an
// empty element taken, and a request held by the controller (req_valid without
// req_ready).
// Simulation only: bound into every rbcvr_addr_seq by rbcvr_cover_binds.v in the
// coverage build (RBCVR_COVER), ports connected by name (.*) to the unit's
// own signals; see rbcvr_pci_target_cover.v.
`default_nettype none
// Lint: without RBCVR_COVER the module is an empty shell.
/* verilator lint_off UNUSEDSIGNAL */
module rbcvr_addr_seq_cover (
  input wire       clk_i,
  input wire       accept,
  input wire       empty,
  input wire [2:0] skip_code,
  input wire       req_valid_q,
  input wire       req_ready_i
);
`ifdef RBCVR_COVER
  c_skip0: cover property (@(posedge clk_i) accept && empty && skip_code == 3'd0);
  c_skip1: cover property (@(posedge clk_i) accept && empty && skip_code == 3'd1);
  c_skip2: cover property (@(posedge clk_i) accept && empty && skip_code == 3'd2);
  c_skip3: cover property (@(posedge clk_i) accept && empty && skip_code == 3'd3);
  c_skip4: cover property (@(posedge clk_i) accept && empty && skip_code == 3'd4);
  c_skip5: cover property (@(posedge clk_i) accept && empty && skip_code == 3'd5);
  c_skip6: cover property (@(posedge clk_i) accept && empty && skip_code == 3'd6);
  c_skip7: cover property (@(posedge clk_i) accept && empty && skip_code == 3'd7);
  c_req_stall: cover property (@(posedge clk_i) req_valid_q && !req_ready_i);
`endif
endmodule
