// Formal property wrapper for rbcvr_pci_config (the type-0 configuration
// header), with the board device's parameters (slow DEVSEL#, the default
// IDs).  Every input is free: any sequence of configuration writes, reads,
// status events and clears.
`default_nettype none
// Lint: the ports and parameters are read only by the properties (under
// FORMAL), and some outputs of the unit by none; the formal reset is a plain
// register that the unit uses as its asynchronous reset.
/* verilator lint_off UNUSEDSIGNAL */
/* verilator lint_off UNUSEDPARAM */
/* verilator lint_off SYNCASYNCNET */

module rbcvr_pci_config_props (
  input wire        clk,
  input wire        wr_i,
  input wire [3:0]  wr_sel_i,
  input wire [31:0] wr_data_i,
  input wire [3:0]  wr_be_i,
  input wire [5:0]  rd_num_i,
  input wire        ev_master_abort_i,
  input wire        ev_target_abort_i,
  input wire        ev_master_perr_i,
  input wire        ev_perr_det_i,
  input wire        clear_i,
  input wire        int_pending_i
);
`ifdef FORMAL
  reg rst_q = 1'b0;
  reg past_q = 1'b0;
  always @(posedge clk) begin
    rst_q <= 1'b1;
    past_q <= rst_q;
  end

  wire [31:0] rd;
  wire        mem_en_o, bm_en_o, per_en_o, int_disable_o;
  wire [19:0] bar0_o;
  wire [7:0]  lat_timer_o;
  wire [3:0]  sticky_o;
  rbcvr_pci_config #(.DevselTiming(2'b10)) dut (
    .clk_i(clk), .rst_ni(rst_q),
    .wr_i(wr_i), .wr_sel_i(wr_sel_i), .wr_data_i(wr_data_i), .wr_be_i(wr_be_i),
    .rd_num_i(rd_num_i), .rd_data_o(rd),
    .ev_master_abort_i(ev_master_abort_i), .ev_target_abort_i(ev_target_abort_i),
    .ev_master_perr_i(ev_master_perr_i), .ev_perr_det_i(ev_perr_det_i),
    .clear_i(clear_i), .int_pending_i(int_pending_i),
    .mem_en_o(mem_en_o), .bm_en_o(bm_en_o), .per_en_o(per_en_o), .int_disable_o(int_disable_o),
    .bar0_o(bar0_o), .lat_timer_o(lat_timer_o), .sticky_o(sticky_o)
  );

  // The unit decodes one register number into wr_sel_i (one-hot).
  always @(*) assume(wr_sel_i == 4'b0000 || wr_sel_i == 4'b0001 || wr_sel_i == 4'b0010 ||
                     wr_sel_i == 4'b0100 || wr_sel_i == 4'b1000);

  wire wr_cmd = wr_i && wr_sel_i[0];
  wire wr_bar = wr_i && wr_sel_i[2];
  reg p_size = 1'b0;            // last clock: BAR0 written with all ones, all bytes
  reg [3:0] p_ev = 4'h0, p_clr = 4'h0, p_st = 4'h0;
  wire [3:0] ev = {ev_perr_det_i, ev_master_perr_i, ev_master_abort_i, ev_target_abort_i};
  // The RW1C clears of {15, 8, 13, 12} in sticky_o's order.
  wire [3:0] clr = {4{clear_i}} | ({4{wr_cmd && wr_be_i[3]}} &
                    {wr_data_i[31], wr_data_i[24], wr_data_i[29], wr_data_i[28]});
  always @(posedge clk) begin
    p_size <= wr_bar && wr_be_i == 4'b1111 && wr_data_i == 32'hFFFF_FFFF;
    p_ev <= ev;
    p_clr <= clr;
    p_st <= sticky_o;
  end

`ifndef FORMAL_COVER
  always @(*) begin
    if (past_q) begin
      // Read-only fields.
      if (rd_num_i == 6'd0 || rd_num_i == 6'd11) assert(rd == 32'h5643_5242);
      if (rd_num_i == 6'd2) assert(rd == 32'h0B40_0001);
      if (rd_num_i == 6'd3) assert(rd[31:16] == 16'h0000);
      if (rd_num_i == 6'd15) assert(rd[31:8] == 24'h04_02_01);
      if (rd_num_i == 6'd1) begin
        // Command: only bits 1, 2, 6, 10; status: DEVSEL timing 10 (slow),
        // the RW1C bits, interrupt status; everything else 0.
        assert((rd[15:0] & ~16'h0446) == 16'h0000);
        assert(rd[26:25] == 2'b10);
        assert((rd[31:16] & ~16'hB708) == 16'h0000 && rd[19] == int_pending_i);
        assert({rd[31], rd[24], rd[29], rd[28]} == sticky_o);
        assert(rd[1] == mem_en_o && rd[2] == bm_en_o && rd[6] == per_en_o && rd[10] == int_disable_o);
      end
      if (rd_num_i == 6'd3) assert(rd[15:8] == lat_timer_o);
      // BAR0: bits 11:0 read 0; after all ones are written it reads the size
      // mask of 4 KiB.
      if (rd_num_i == 6'd4) assert(rd == {bar0_o, 12'h000});
      if (rd_num_i == 6'd4 && p_size) assert(rd == 32'hFFFF_F000);
      // Unimplemented registers (BAR1..5, the rest) read 0.
      if (rd_num_i != 6'd0 && rd_num_i != 6'd1 && rd_num_i != 6'd2 && rd_num_i != 6'd3 &&
          rd_num_i != 6'd4 && rd_num_i != 6'd11 && rd_num_i != 6'd15) assert(rd == 32'h0);
      // Sticky status: set by its event (which wins over a clear), kept
      // until a clear, and set only so.
      assert(sticky_o == (p_ev | (p_st & ~p_clr)));
    end
  end
`endif

`include "rbcvr_formal.vh"
  always @(posedge clk) begin
    if (past_q) begin
      `RBCVR_FCOVER(1, rd_num_i == 6'd4 && p_size)     // BAR0 sized
    end
  end
`undef RBCVR_FCOVER
`endif
endmodule
/* verilator lint_on SYNCASYNCNET */
/* verilator lint_on UNUSEDPARAM */
/* verilator lint_on UNUSEDSIGNAL */
`default_nettype wire
