// A stand-in for rtl/cache/rbcvr_tag_ram_sp.v in the cache controller's
// proofs (scripts/formal.sh, unit board_cache): the same module name and
// ports, but every read returns any value (the undriven wire becomes a free
// input in the formal flow). The properties proven with it hold whatever the
// tag RAM holds, so they hold for the real one; it keeps the 384 x 23 bits
// of the RAM out of the model. Never part of a build: it lives outside rtl/.
`default_nettype none
/* verilator lint_off UNUSEDSIGNAL */
/* verilator lint_off UNDRIVEN */
module rbcvr_tag_ram_sp #(
  parameter integer IdxW  = 9,
  parameter integer Banks = 12,
  parameter integer TagW  = 22
) (
  input  wire            clk_i,
  input  wire            we_i,
  input  wire [IdxW-1:0] addr_i,
  input  wire [TagW-1:0] wdata_i,
  output wire [TagW-1:0] rdata_o
);
  wire [TagW-1:0] any_tag;
  assign rdata_o = any_tag;
endmodule
/* verilator lint_on UNDRIVEN */
/* verilator lint_on UNUSEDSIGNAL */
`default_nettype wire
