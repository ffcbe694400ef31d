// The greyvalue processor's 8x8 multiplier in two pipeline stages, for a
// 30 ns clock (rtl/vu/rbcvr_mul8r.v is the same product in one clock).
//
//   S1  four pair sums q_j = a*b[2j] + 2*a*b[2j+1] (four 9-bit carry chains)
//   S2  x = q0 + 4*q1 + 16*q2 + 64*q3: two carry-save levels (LUTs), one
//       16-bit carry chain
//
// The rounding (x + 128) >> 8 equals x[15:8] + x[7], so the unit leaves the
// high byte and x[7] apart, and its users fold x[7] into the carry-in of the
// adder that consumes the product. The operands presented in clock n give
// hi_o and b7_o in clock n + 2; a new pair can be presented every clock.
module rbcvr_fit_mul8r2 (
  input  wire       clk_i,
  input  wire       rst_ni,
  input  wire [7:0] a_i,
  input  wire [7:0] b_i,
  output wire [7:0] hi_o,   // x[15:8] of x = a*b
  output wire       b7_o    // x[7]: the rounded product is hi_o + b7_o
);
  `include "rbcvr_vu_pkg.vh"

  localparam integer PairW = GreyW + 2;   // a*b0 + 2*a*b1 < 2^10
  localparam integer ProdW = 2 * GreyW;

  reg [PairW-1:0] q0_q, q1_q, q2_q, q3_q;
  reg [GreyW-1:0] hi_q;
  reg             b7_q;

  // --- S1 -----------------------------------------------------------------
  function [PairW-1:0] pair(input [GreyW-1:0] a, input lo, input hi);
    pair = {2'b00, a & {GreyW{lo}}} + {1'b0, a & {GreyW{hi}}, 1'b0};
  endfunction

  // --- S2: carry-save 4 -> 3 -> 2, then one adder ---------------------------
  wire [ProdW-1:0] o0 = {6'b0, q0_q};
  wire [ProdW-1:0] o1 = {4'b0, q1_q, 2'b0};
  wire [ProdW-1:0] o2 = {2'b0, q2_q, 4'b0};
  wire [ProdW-1:0] o3 = {q3_q, 6'b0};
  wire [ProdW-1:0] s1 = o0 ^ o1 ^ o2;
  wire [ProdW:0]   c1w = {((o0 & o1) | (o0 & o2) | (o1 & o2)), 1'b0};
  wire [ProdW-1:0] c1 = c1w[ProdW-1:0];
  wire [ProdW-1:0] s2 = s1 ^ c1 ^ o3;
  wire [ProdW:0]   c2w = {((s1 & c1) | (s1 & o3) | (c1 & o3)), 1'b0};
  wire [ProdW-1:0] c2 = c2w[ProdW-1:0];
  // The sum is below 2^16 (255 * 255), so the carries shifted out of bit 15 are 0.
  wire unused_carry_out = c1w[ProdW] ^ c2w[ProdW];
  wire [ProdW-1:0] x  = s2 + c2;
  wire [6:0] unused_low = x[6:0];

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      q0_q <= {PairW{1'b0}};
      q1_q <= {PairW{1'b0}};
      q2_q <= {PairW{1'b0}};
      q3_q <= {PairW{1'b0}};
      hi_q <= {GreyW{1'b0}};
      b7_q <= 1'b0;
    end else begin
      q0_q <= pair(a_i, b_i[0], b_i[1]);
      q1_q <= pair(a_i, b_i[2], b_i[3]);
      q2_q <= pair(a_i, b_i[4], b_i[5]);
      q3_q <= pair(a_i, b_i[6], b_i[7]);
      hi_q <= x[ProdW-1:GreyW];
      b7_q <= x[GreyW-1];
    end
  end

  assign hi_o = hi_q;
  assign b7_o = b7_q;
endmodule
