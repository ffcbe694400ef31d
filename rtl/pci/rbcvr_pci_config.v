// The type-0 configuration header of the card (PCI Local Bus 2.x/3.0 layout):
// enough for a host to enumerate it like any card.
//
//   0x00 device ID | vendor ID                 read-only (parameters)
//   0x04 status | command                      command bits 1 (memory space),
//                                              2 (bus master), 6 (parity error
//                                              response), 10 (interrupt disable)
//                                              are RW, the rest 0; status: 3
//                                              interrupt status, DEVSEL timing
//                                              (parameter), RW1C bits 8, 12, 13, 15
//   0x08 class code | revision ID              0x0B4000: processor, co-processor
//   0x0C BIST | header type | latency | CLS    latency timer and cache line size RW
//   0x10 BAR0                                  32-bit non-prefetchable memory,
//                                              4 KiB: bits 31:12 RW, 11:0 read 0
//   0x2C subsystem ID | subsystem vendor ID    read-only (parameters)
//   0x3C max_lat | min_gnt | int pin | int line   interrupt pin 1 (INTA#); line RW
//   everything else reads 0, writes are ignored
//
// Writes honour the byte enables (enumeration software writes single bytes).
`include "rbcvr_card_defs.vh"

module rbcvr_pci_config #(
  parameter [15:0] VendorId    = `RBCVR_CARD_VENDOR_ID,   // placeholder, not an assigned ID
  parameter [15:0] DeviceId    = `RBCVR_CARD_DEVICE_ID,
  parameter [7:0]  RevisionId  = `RBCVR_CARD_REVISION_ID,
  parameter [23:0] ClassCode   = `RBCVR_CARD_CLASS_CODE, // processor / co-processor
  parameter [7:0]  MinGnt      = 8'h02,      // a fill holds the bus about 0.4 us (units of 0.25 us)
  parameter [7:0]  MaxLat      = 8'h04,      // and wants it again within about 1 us
  parameter [1:0]  DevselTiming = 2'b01      // 01 medium, 10 slow (the board device)
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  input  wire        wr_i,          // a configuration write data phase completes
  input  wire [3:0]  wr_sel_i,      // one-hot: {15, 4 BAR0, 3, 1} (the unit decodes the number)
  input  wire [31:0] wr_data_i,
  input  wire [3:0]  wr_be_i,       // byte enables, active high
  input  wire [5:0]  rd_num_i,
  output reg  [31:0] rd_data_o,
  // Status events (one-clock pulses) and the memory-mapped clear.
  input  wire        ev_master_abort_i,  // received master abort (fill)
  input  wire        ev_target_abort_i,  // received target abort (fill)
  input  wire        ev_master_perr_i,   // data parity error in the master's read data
  input  wire        ev_perr_det_i,      // any data parity error detected
  input  wire        clear_i,
  input  wire        int_pending_i,      // the card's interrupt condition (status bit 3)
  output wire        mem_en_o,
  output wire        bm_en_o,
  output wire        per_en_o,
  output wire        int_disable_o,      // command bit 10: INTA# stays released
  output wire [19:0] bar0_o,        // BAR0[31:12]
  output wire [7:0]  lat_timer_o,
  output wire [3:0]  sticky_o       // {detected perr, master data perr, master abort, target abort}
);
  localparam [5:0] RegId      = 6'd0;
  localparam [5:0] RegCmd     = 6'd1;
  localparam [5:0] RegClass   = 6'd2;
  localparam [5:0] RegMisc    = 6'd3;
  localparam [5:0] RegBar0    = 6'd4;
  localparam [5:0] RegSubsys  = 6'd11;
  localparam [5:0] RegInt     = 6'd15;
  localparam [7:0] HeaderType0  = 8'h00;
  localparam [7:0] IntPinInta  = 8'h01;

  reg        mem_en_q, bm_en_q, per_en_q, int_dis_q;
  reg        st_perr_q, st_mabort_q, st_tabort_q, st_mdperr_q;
  reg [7:0]  cls_q, lat_q, int_line_q;
  reg [19:0] bar0_q;

  localparam integer SelCmd = 0, SelMisc = 1, SelBar0 = 2, SelInt = 3;
  wire wr_cmd  = wr_i && wr_sel_i[SelCmd];
  wire wr_misc = wr_i && wr_sel_i[SelMisc];
  wire wr_bar  = wr_i && wr_sel_i[SelBar0];
  wire wr_int  = wr_i && wr_sel_i[SelInt];
  // Status bits 8, 12, 13, 15 (dword bits 24..31, byte lane 3) are cleared by
  // writing 1 to them.
  wire clr_mdperr = clear_i | (wr_cmd & wr_be_i[3] & wr_data_i[16+8]);
  wire clr_tabort = clear_i | (wr_cmd & wr_be_i[3] & wr_data_i[16+12]);
  wire clr_mabort = clear_i | (wr_cmd & wr_be_i[3] & wr_data_i[16+13]);
  wire clr_perr   = clear_i | (wr_cmd & wr_be_i[3] & wr_data_i[16+15]);

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      mem_en_q    <= 1'b0;
      bm_en_q     <= 1'b0;
      per_en_q    <= 1'b0;
      int_dis_q   <= 1'b0;
      st_perr_q   <= 1'b0;
      st_mabort_q <= 1'b0;
      st_tabort_q <= 1'b0;
      st_mdperr_q <= 1'b0;
      cls_q       <= 8'h00;
      lat_q       <= 8'h00;
      int_line_q  <= 8'h00;
      bar0_q      <= 20'h00000;
    end else begin
      if (wr_cmd && wr_be_i[0]) begin
        mem_en_q <= wr_data_i[1];
        bm_en_q  <= wr_data_i[2];
        per_en_q <= wr_data_i[6];
      end
      if (wr_cmd && wr_be_i[1]) int_dis_q <= wr_data_i[10];
      // An event in the same clock as its clear wins: nothing is lost.
      st_mdperr_q <= ev_master_perr_i  | (st_mdperr_q & ~clr_mdperr);
      st_tabort_q <= ev_target_abort_i | (st_tabort_q & ~clr_tabort);
      st_mabort_q <= ev_master_abort_i | (st_mabort_q & ~clr_mabort);
      st_perr_q   <= ev_perr_det_i     | (st_perr_q   & ~clr_perr);
      if (wr_misc && wr_be_i[0]) cls_q <= wr_data_i[7:0];
      if (wr_misc && wr_be_i[1]) lat_q <= wr_data_i[15:8];
      if (wr_bar) begin
        if (wr_be_i[1]) bar0_q[3:0]   <= wr_data_i[15:12];
        if (wr_be_i[2]) bar0_q[11:4]  <= wr_data_i[23:16];
        if (wr_be_i[3]) bar0_q[19:12] <= wr_data_i[31:24];
      end
      if (wr_int && wr_be_i[0]) int_line_q <= wr_data_i[7:0];
    end
  end

  // 15 detected parity error, 14 signaled SERR# (none), 13 received master
  // abort, 12 received target abort, 11 signaled target abort (never),
  // 10:9 DEVSEL timing, 8 master data parity error, 3 interrupt status.
  wire [15:0] status  = {st_perr_q, 1'b0, st_mabort_q, st_tabort_q, 1'b0, DevselTiming,
                         st_mdperr_q, 4'h0, int_pending_i, 3'b000};
  wire [15:0] command = {5'h00, int_dis_q, 3'b000, per_en_q, 3'b000, bm_en_q, mem_en_q, 1'b0};

  always @* begin
    case (rd_num_i)
      RegId:     rd_data_o = {DeviceId, VendorId};
      RegCmd:    rd_data_o = {status, command};
      RegClass:  rd_data_o = {ClassCode, RevisionId};
      RegMisc:   rd_data_o = {8'h00, HeaderType0, lat_q, cls_q};
      RegBar0:   rd_data_o = {bar0_q, 12'h000};
      RegSubsys: rd_data_o = {DeviceId, VendorId};
      RegInt:    rd_data_o = {MaxLat, MinGnt, IntPinInta, int_line_q};
      default:    rd_data_o = 32'h0000_0000;
    endcase
  end

  assign mem_en_o    = mem_en_q;
  assign bm_en_o     = bm_en_q;
  assign per_en_o    = per_en_q;
  assign int_disable_o = int_dis_q;
  assign bar0_o      = bar0_q;
  assign lat_timer_o = lat_q;
  assign sticky_o    = {st_perr_q, st_mdperr_q, st_mabort_q, st_tabort_q};
endmodule
