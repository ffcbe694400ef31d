// The board's two weight PROMs (paper section 2.2: 1 MByte, one EPROM beside
// each VU), programmed from the one image the generator writes
// (gen_weights: build/weights.hex, $readmemh format). Both chips hold the
// same bytes, so one array serves both read ports. Synchronous: data_o is
// the byte at the address of the previous clock, as the VU's PROM interface
// expects. A bench part, not an FPGA: no reset, no area. The harness names
// the image at run time with +rbcvr_prom_image=PATH; Image is the fallback.
module rbcvr_weight_proms #(
  parameter [8*1024-1:0] Image = "weights.hex"
) (
  input  wire        clk_i,
  input  wire [19:0] addr0_i,
  output wire [7:0]  data0_o,
  input  wire [19:0] addr1_i,
  output wire [7:0]  data1_o
);
  localparam integer Entries = 1 << 20;
  localparam integer PathChars = 1024;

  reg [7:0] rom_q [0:Entries-1];
  reg [7:0] data0_q, data1_q;

  reg [8*PathChars-1:0] image;
  initial begin
    if (!$value$plusargs("rbcvr_prom_image=%s", image)) image = Image;
    $readmemh(image, rom_q);
  end

  always @(posedge clk_i) begin
    data0_q <= rom_q[addr0_i];
    data1_q <= rom_q[addr1_i];
  end

  assign data0_o = data0_q;
  assign data1_o = data1_q;
endmodule
