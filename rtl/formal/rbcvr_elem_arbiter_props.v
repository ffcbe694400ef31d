// Formal property wrapper for rbcvr_elem_arbiter (the k+1 card's element
// arbiter between the two VUs and the cache controller).
//
// Assumed: a VU that raises req_valid keeps it, with the same request, until
// the clock its req_ready is high (a valid/ready handshake), and the cache
// controller is ready at least once in every ReadyGap clocks.  Asserted: one
// grant at a time, a grant only to a requester and only with ready_i, a grant
// whenever the controller is ready and someone asks, the multiplexed fields
// are the granted unit's, and no unit waits longer than 2 * ReadyGap clocks.
`default_nettype none
// Lint: the ports and parameters are read only by the properties (under
// FORMAL), and some outputs of the unit by none; the formal reset is a plain
// register that the unit uses as its asynchronous reset.
/* verilator lint_off UNUSEDSIGNAL */
/* verilator lint_off UNUSEDPARAM */
/* verilator lint_off SYNCASYNCNET */

module rbcvr_elem_arbiter_props #(
  parameter integer ReadyGap = 4
) (
  input wire        clk,
  input wire [1:0]  req_valid_i,
  input wire [63:0] req_addr_i,
  input wire [15:0] req_x_i,
  input wire [15:0] req_y_i,
  input wire [15:0] req_z_i,
  input wire        ready_i
);
`ifdef FORMAL
  // The counters' width (8 bits), so that the compares are of equal widths.
  localparam integer GapLastI = ReadyGap - 1;
  localparam integer WaitMaxI = 2 * ReadyGap;
  localparam [7:0] GapLast = GapLastI[7:0];
  localparam [7:0] WaitMax = WaitMaxI[7:0];
  reg rst_q = 1'b0;
  reg past_q = 1'b0;
  always @(posedge clk) begin
    rst_q <= 1'b1;
    past_q <= rst_q;
  end

  wire [1:0]  req_ready_o;
  wire        valid_o, vu_o;
  wire [31:0] addr_o;
  wire [20:0] blk_o;
  wire [1:0]  sub_o;

  rbcvr_elem_arbiter dut (
    .clk_i(clk), .rst_ni(rst_q),
    .req_valid_i(req_valid_i), .req_addr_i(req_addr_i),
    .req_x_i(req_x_i), .req_y_i(req_y_i), .req_z_i(req_z_i),
    .req_ready_o(req_ready_o), .ready_i(ready_i),
    .valid_o(valid_o), .addr_o(addr_o), .blk_o(blk_o), .sub_o(sub_o), .vu_o(vu_o)
  );

  reg [1:0]  p_valid = 2'b00, p_ready = 2'b00;
  reg [63:0] p_addr = 64'd0;
  reg [7:0]  wait0 = 8'd0, wait1 = 8'd0, rgap = 8'd0;
  always @(posedge clk) begin
    p_valid <= req_valid_i;
    p_ready <= req_ready_o;
    p_addr <= req_addr_i;
    wait0 <= (req_valid_i[0] && !req_ready_o[0]) ? wait0 + 8'd1 : 8'd0;
    wait1 <= (req_valid_i[1] && !req_ready_o[1]) ? wait1 + 8'd1 : 8'd0;
    rgap <= ready_i ? 8'd0 : rgap + 8'd1;
  end

  // The VUs and the controller.
  always @(*) begin
    if (!rst_q) assume(req_valid_i == 2'b00);
    if (p_valid[0] && !p_ready[0]) assume(req_valid_i[0] && req_addr_i[31:0] == p_addr[31:0]);
    if (p_valid[1] && !p_ready[1]) assume(req_valid_i[1] && req_addr_i[63:32] == p_addr[63:32]);
    if (rgap >= GapLast) assume(ready_i);
  end

`ifdef FORMAL_GROUP
  localparam integer Group = `FORMAL_GROUP;
`else
  localparam integer Group = 0;
`endif
  wire g_safe = past_q && (Group == 0 || Group == 1);
  wire g_live = past_q && (Group == 0 || Group == 2);
`ifndef FORMAL_COVER
  always @(*) begin
    if (g_safe) begin
      assert(req_ready_o != 2'b11);                          // one grant at a time
      assert((req_ready_o & ~req_valid_i) == 2'b00);         // only to a requester
      if (req_ready_o != 2'b00) assert(ready_i);             // only when the controller takes it
      if (ready_i && req_valid_i != 2'b00) assert(req_ready_o != 2'b00);  // work-conserving
      assert(valid_o == (req_valid_i != 2'b00));
      if (req_ready_o[0]) assert(!vu_o && addr_o == req_addr_i[31:0]);
      if (req_ready_o[1]) assert(vu_o && addr_o == req_addr_i[63:32]);
    end
    if (g_live) begin
      // Neither VU starves: a waiting request is taken within 2 * ReadyGap.
      assert(wait0 < WaitMax);
      assert(wait1 < WaitMax);
    end
  end
`endif

  // Covers: both asking at once, each served in turn.
  reg both_q = 1'b0;
  always @(posedge clk) both_q <= (req_valid_i == 2'b11 && req_ready_o[0]) || (both_q && !req_ready_o[1]);
`include "rbcvr_formal.vh"
  always @(posedge clk) begin
    if (past_q) begin
      `RBCVR_FCOVER(1, both_q && req_ready_o[1])                      // VU0 then VU1 under contention
      `RBCVR_FCOVER(2, wait1 == WaitMax - 8'd1 && req_ready_o[1])  // the longest wait, reached
    end
  end
`undef RBCVR_FCOVER
`endif
endmodule
/* verilator lint_on SYNCASYNCNET */
/* verilator lint_on UNUSEDPARAM */
/* verilator lint_on UNUSEDSIGNAL */
`default_nettype wire
