// Formal property wrapper for rbcvr_board_cache_ctrl as the board's cache
// device has it (HitUnderMiss = 1, 22-bit tags, no fill queue). The proofs
// (scripts/formal.sh, unit board_cache) replace the tag RAM by one whose
// reads return any value (tests/formal/rbcvr_tag_ram_free.v): what is proven
// here holds whatever the tags are, so every lookup may hit or miss.
//
// Assumed: each VU holds req_valid and its cell until the clock of its
// req_ready and has one request out at a time (a new one only after its
// rsp_valid); the PCI device (the master's fill interface, proven in
// rbcvr_pci_master_props.v) delivers the words of a fill it was asked for
// in order, at most one a clock, fill_done_i with the fourth, fill_err_i in
// a clock without a word, and nothing else; no parity error (fill_perr_i
// low); SX one-hot (a register of the device); everything else free.
//
// Groups (FORMAL_GROUP): 1 the answers: rsp_valid only for a VU with a taken,
// unanswered request, and at most one VU a clock; req_ready to one VU at a
// time; 2 the cache data bus CD: the
// SRAM's output enable never in a clock after fill_valid_i (the PCI device
// drives CD then), a write only there and then never with the output enable;
// 3 a fill that ends in fill_err_i is answered two clocks later, to a VU with
// a request out, with the SRAM output disabled (nothing on CD: the empty
// element the board's pull-downs give), and no write of the SRAM after it.
`default_nettype none
// Lint: the ports are read only by the properties (under FORMAL), and some
// outputs of the unit by none; the formal reset is a plain register that the
// unit uses as its asynchronous reset.
/* verilator lint_off UNUSEDSIGNAL */
/* verilator lint_off SYNCASYNCNET */

module rbcvr_board_cache_ctrl_props (
  input wire        clk,
  input wire [1:0]  req_valid_i,
  input wire [15:0] req_x_i,
  input wire [15:0] req_y_i,
  input wire [15:0] req_z_i,
  input wire [31:0] base_i,
  input wire [7:0]  sx_i,
  input wire [2:0]  sy_i,
  input wire [13:0] mask_i,
  input wire [20:0] mdrp_i,
  input wire        invalidate_i,
  input wire        err_clear_i,
  input wire        mdrp_wr_i,
  input wire        hold_i,
  input wire        fill_valid_i,
  input wire [1:0]  fill_idx_i,
  input wire        fill_done_i,
  input wire        fill_err_i
);
`ifdef FORMAL
  reg rst_q = 1'b0;
  reg past_q = 1'b0;
  always @(posedge clk) begin
    rst_q <= 1'b1;
    past_q <= rst_q;
  end

  wire [1:0]  req_ready_o, rsp_valid_o;
  wire [15:0] sram_addr_o;
  wire        sram_we_o, sram_oe_o, fill_req_o;
  wire [27:0] fill_addr_o;
  wire [2:0]  status_o;
  wire        lookup_o, hit_o;
  wire [20:0] lookup_blk_o;
  rbcvr_board_cache_ctrl #(.ShortTag(0), .HitUnderMiss(1), .FillQueue(0)) dut (
    .clk_i(clk), .rst_ni(rst_q),
    .req_valid_i(req_valid_i), .req_x_i(req_x_i), .req_y_i(req_y_i), .req_z_i(req_z_i),
    .req_ready_o(req_ready_o), .rsp_valid_o(rsp_valid_o),
    .base_i(base_i), .sx_i(sx_i), .sy_i(sy_i), .mask_i(mask_i), .mdrp_i(mdrp_i),
    .invalidate_i(invalidate_i), .err_clear_i(err_clear_i), .mdrp_wr_i(mdrp_wr_i), .hold_i(hold_i),
    .sram_addr_o(sram_addr_o), .sram_we_o(sram_we_o), .sram_oe_o(sram_oe_o),
    .fill_req_o(fill_req_o), .fill_addr_o(fill_addr_o),
    .fill_valid_i(fill_valid_i), .fill_idx_i(fill_idx_i), .fill_done_i(fill_done_i),
    .fill_err_i(fill_err_i), .fill_perr_i(1'b0),
    .status_o(status_o), .lookup_o(lookup_o), .hit_o(hit_o), .lookup_blk_o(lookup_blk_o)
  );

  // The VUs: a request held until taken; one out at a time.
  reg [1:0]  p_valid = 2'b00, p_ready = 2'b00;
  reg [47:0] p_cell = 48'd0;
  reg [1:0]  out_q = 2'b00;   // a request taken and not yet answered
  wire [1:0] take = req_valid_i & req_ready_o;
  always @(posedge clk) begin
    p_valid <= req_valid_i;
    p_ready <= req_ready_o;
    p_cell <= {req_z_i, req_y_i, req_x_i};
    out_q <= (out_q | take) & ~rsp_valid_o;
  end

  // The fill interface: a fill is out from fill_req_o (not in the clock
  // after a fill's end, which the master does not take as a new one) to
  // fill_done_i or fill_err_i; its words in order.
  reg        fill_on_q = 1'b0, ended_q = 1'b0;
  reg [2:0]  words_q = 3'd0;
  wire       fill_on = fill_on_q || (fill_req_o && !ended_q);
  always @(posedge clk) begin
    ended_q <= fill_on && (fill_done_i || fill_err_i);
    fill_on_q <= fill_on && !fill_done_i && !fill_err_i;
    if (!fill_on) words_q <= 3'd0;
    else if (fill_valid_i) words_q <= words_q + 3'd1;
    if (fill_on && (fill_done_i || fill_err_i)) words_q <= 3'd0;
  end

  always @(*) begin
    if (!rst_q) assume(req_valid_i == 2'b00);
    if (p_valid[0] && !p_ready[0]) assume(req_valid_i[0] && req_x_i[7:0] == p_cell[7:0] &&
                                          req_y_i[7:0] == p_cell[23:16] && req_z_i[7:0] == p_cell[39:32]);
    if (p_valid[1] && !p_ready[1]) assume(req_valid_i[1] && req_x_i[15:8] == p_cell[15:8] &&
                                          req_y_i[15:8] == p_cell[31:24] && req_z_i[15:8] == p_cell[47:40]);
    if (out_q[0]) assume(!req_valid_i[0]);
    if (out_q[1]) assume(!req_valid_i[1]);
    assume(sx_i != 8'd0 && (sx_i & (sx_i - 8'd1)) == 8'd0);
    if (!fill_on) assume(!fill_valid_i && !fill_done_i && !fill_err_i);
    if (fill_valid_i) assume(fill_idx_i == words_q[1:0] && !fill_err_i);
    assume(fill_done_i == (fill_valid_i && words_q == 3'd3));
    if (!rst_q) assume(!fill_valid_i && !fill_done_i && !fill_err_i);
  end

  reg p_fill_valid = 1'b0, p_err = 1'b0, p_err2 = 1'b0;
  always @(posedge clk) begin
    p_fill_valid <= fill_valid_i;
    p_err <= fill_on && fill_err_i;
    p_err2 <= p_err;
  end

`ifdef FORMAL_GROUP
  localparam integer Group = `FORMAL_GROUP;
`else
  localparam integer Group = 0;
`endif
  wire g1 = past_q && (Group == 0 || Group == 1);
  wire g2 = past_q && (Group == 0 || Group == 2);
  wire g3 = past_q && (Group == 0 || Group == 3);
`ifndef FORMAL_COVER
  always @(*) begin
    if (g1) begin
      assert((rsp_valid_o & ~out_q) == 2'b00);    // only to a VU with a request out
      assert(rsp_valid_o != 2'b11);               // one answer a clock
      assert(req_ready_o != 2'b11);               // ready to one VU at a time
    end
    if (g2) begin
      // CD: the PCI device drives it in the clock after fill_valid_i.
      if (p_fill_valid) assert(!sram_oe_o);
      assert(sram_we_o == p_fill_valid);
    end
    if (g3) begin
      // The answer of a failed fill: two clocks after fill_err_i, with
      // nothing on CD; no SRAM write in between.
      if (p_err2) assert(rsp_valid_o != 2'b00 && !sram_oe_o);
      if (p_err || p_err2) assert(!sram_we_o);
    end
  end
`endif

  // Covers.
  reg hit_ans_q = 1'b0;
  always @(posedge clk) hit_ans_q <= hit_ans_q || (rsp_valid_o != 2'b00 && sram_oe_o && !fill_req_o);
`include "rbcvr_formal.vh"
  always @(posedge clk) begin
    if (past_q) begin
      `RBCVR_FCOVER(1, p_err2 && rsp_valid_o != 2'b00)                      // a failed fill answered
      `RBCVR_FCOVER(2, rsp_valid_o[1] && sram_oe_o && fill_req_o && out_q[0])  // VU 1's hit under VU 0's fill
    end
  end
`undef RBCVR_FCOVER
`endif
endmodule
/* verilator lint_on SYNCASYNCNET */
/* verilator lint_on UNUSEDSIGNAL */
`default_nettype wire
