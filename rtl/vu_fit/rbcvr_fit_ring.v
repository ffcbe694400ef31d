// A four-entry ring of W-bit words in distributed RAM (one XC4000 CLB a bit,
// 16x1 dual port): written in order at one pipeline stage, read in the same
// order at a later one. It replaces a chain of stage registers for a field
// that only a late stage reads: the raypoints in between are at least four
// clocks apart, so no more than four are ever between the two stages. The
// RAM is not reset: a word is always written before it is read.
module rbcvr_fit_ring #(
  parameter integer W = 8
) (
  input  wire         clk_i,
  input  wire         rst_ni,
  input  wire         push_i,   // write wdata_i at the write pointer, advance it
  input  wire [W-1:0] wdata_i,
  input  wire         pop_i,    // the reader is done with rdata_o: advance
  output wire [W-1:0] rdata_o   // the oldest word not yet popped
);
  localparam integer Depth = 4;

  // Distributed RAM even this small (Yosys would otherwise make flip-flops of it).
  (* ram_style = "distributed" *)
  reg [W-1:0] mem_q [0:Depth-1];
  reg [1:0]   wp_q, rp_q;

  always @(posedge clk_i) begin
    if (push_i) mem_q[wp_q] <= wdata_i;
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wp_q <= 2'd0;
      rp_q <= 2'd0;
    end else begin
      if (push_i) wp_q <= wp_q + 2'd1;
      if (pop_i)  rp_q <= rp_q + 2'd1;
    end
  end

  assign rdata_o = mem_q[rp_q];
endmodule
