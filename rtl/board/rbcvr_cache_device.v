// The cache device of the board (docs/board.md, docs/rtl_cache.md): one
// XC4013 beside the cache SRAM (2 x 64K x 16, asynchronous), its ports the
// package pins (153). It holds the board's cache controller
// (rbcvr_board_cache_ctrl): the arbiter between the two VUs' request pins,
// the element and line address formation, the Manhattan distance, the
// single-ported tag RAM and the fill control.
//
// - The device has no data pins: a hit holds the element's SRAM address with
//   sram_oe_o high and raises rsp_valid_o of the requesting VU in the same
//   clock, and the VU device takes the element off the SRAM data bus CD. Fill
//   words go from the PCI device to the SRAM on CD; this device only
//   addresses and strobes the SRAM.
// - The element address base + 4*Omega is formed here, once for both VUs,
//   from VU 0's RegBase and RegBits, which the device snoops on LD when the
//   PCI device writes them to VU 0 (wr_valid_i, wr_addr_i; a broadcast write
//   strobes VU 0 too).
// - CONTROL (cache register 2: bit 0 invalidate, bit 1 clear the sticky
//   errors) and MDRP (cache register 3, {Mz, My, Mx} 7 bits each) are cache
//   register writes on LD (cwr_valid_i).
// - Every output is a register (an IOB output flip-flop).
// - dbg_* exist only under RBCVR_OBSERVE (Verilator), so they are no pins:
//   a lookup decided in the previous clock, whether it hit, and its block.
module rbcvr_cache_device #(
  parameter integer ShortTag     = 0,  // rbcvr_board_cache_ctrl's: 16-bit tags
  parameter integer HitUnderMiss = 1,  // ... its hits under a fill (0: one request at a time)
  parameter integer FillQueue    = 0   // ... a second miss's fill queued behind the fill out
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  // Local data bus LD: register writes from the PCI device.
  input  wire [31:0] ld_i,
  input  wire        wr_valid_i,    // VU 0's register write strobe (snooped)
  input  wire        cwr_valid_i,   // a cache register write
  input  wire [6:0]  wr_addr_i,
  // VU 0's request bus.
  input  wire        req0_valid_i,
  input  wire [7:0]  req0_x_i,
  input  wire [7:0]  req0_y_i,
  input  wire [7:0]  req0_z_i,
  output wire        req0_ready_o,
  output wire        rsp0_valid_o,
  // VU 1's request bus.
  input  wire        req1_valid_i,
  input  wire [7:0]  req1_x_i,
  input  wire [7:0]  req1_y_i,
  input  wire [7:0]  req1_z_i,
  output wire        req1_ready_o,
  output wire        rsp1_valid_o,
  // The cache SRAM (its data bus CD is not on this device).
  output wire [15:0] sram_addr_o,
  output wire        sram_we_o,
  output wire        sram_oe_o,
  // Line fills by the PCI device.
  output wire        fill_req_o,
  output wire [27:0] fill_addr_o,   // byte address bits 31:4 of the line
  input  wire        fill_valid_i,  // fill word fill_idx_i is on CD in the next clock
  input  wire [1:0]  fill_idx_i,
  input  wire        fill_done_i,
  input  wire        fill_err_i,
  input  wire        fill_perr_i,
  output wire [2:0]  cache_status_o // {parity error sticky, fill error sticky, sweep running}
`ifdef RBCVR_OBSERVE
  ,
  output wire        dbg_lookup_o,
  output wire        dbg_hit_o,
  output wire [20:0] dbg_blk_o
`endif
);
  `include "rbcvr_vu_pkg.vh"
  `include "rbcvr_card_pkg.vh"

  localparam integer CoordW = 7;
  localparam integer ShiftW = 3;
  localparam integer MdrpW = 3 * CoordW;

  // ---- Snooped VU registers and the cache registers --------------------------
  // The per-axis shifts and masks of Omega are registered when RegBits is
  // written, so the request path sees no subtraction: s = b - 1 (mod 8, as
  // rbcvr_elem_addr's uintw<3>), mask = the low s bits; sx one-hot, the
  // select of the controller's TBUF shifter.
  localparam integer Shifts = 8;
  reg  [AddrW-1:0]  base_q;
  reg  [Shifts-1:0] sx_q;
  reg  [ShiftW-1:0] sy_q;
  reg  [2*CoordW-1:0] mask_q;
  reg  [MdrpW-1:0]  mdrp_q;
  reg               inv_q, eclr_q, mdrp_wr_q;

  wire [ShiftW-1:0] wsx = ld_i[0 +: ShiftW] - 3'd1;
  wire [ShiftW-1:0] wsy = ld_i[BitsByLsb +: ShiftW] - 3'd1;
  wire [ShiftW-1:0] wsz = ld_i[BitsBzLsb +: ShiftW] - 3'd1;
  wire [CoordW-1:0] ones = {CoordW{1'b1}};
  wire base_wr = wr_valid_i && wr_addr_i == RegBase;
  wire bits_wr = wr_valid_i && wr_addr_i == RegBits;
  wire ctl_wr  = cwr_valid_i && wr_addr_i == WordControl;
  wire mdrp_wr = cwr_valid_i && wr_addr_i == WordMdrp;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      base_q    <= {AddrW{1'b0}};
      // RegBits resets to 0: every s is 7 (mod 8), every mask all ones.
      sx_q      <= 8'h80;
      sy_q      <= 3'd7;
      mask_q    <= {(2*CoordW){1'b1}};
      mdrp_q    <= {MdrpW{1'b0}};
      inv_q     <= 1'b0;
      eclr_q    <= 1'b0;
      mdrp_wr_q <= 1'b0;
    end else begin
      if (base_wr) base_q <= ld_i;
      if (bits_wr) begin
        sx_q   <= 8'h01 << wsx;
        sy_q   <= wsy;
        mask_q <= {~(ones << wsz), ~(ones << wsy)};
      end
      if (mdrp_wr) mdrp_q <= ld_i[MdrpW-1:0];
      inv_q     <= ctl_wr && ld_i[CtlInvalidate];
      eclr_q    <= ctl_wr && ld_i[CtlClearErrors];
      mdrp_wr_q <= mdrp_wr;
    end
  end

  // ---- The controller -----------------------------------------------------------
  wire [1:0] ready, rsp_valid;
  wire        lookup, hit;
  wire [20:0] lookup_blk;

  rbcvr_board_cache_ctrl #(
    .ShortTag    (ShortTag),
    .HitUnderMiss(HitUnderMiss),
    .FillQueue   (FillQueue)
  ) u_ctrl (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .req_valid_i ({req1_valid_i, req0_valid_i}),
    .req_x_i     ({req1_x_i, req0_x_i}),
    .req_y_i     ({req1_y_i, req0_y_i}),
    .req_z_i     ({req1_z_i, req0_z_i}),
    .req_ready_o (ready),
    .rsp_valid_o (rsp_valid),
    .base_i      (base_q),
    .sx_i        (sx_q),
    .sy_i        (sy_q),
    .mask_i      (mask_q),
    .mdrp_i      (mdrp_q),
    .invalidate_i(inv_q),
    .err_clear_i (eclr_q),
    .mdrp_wr_i   (mdrp_wr_q),
    .hold_i      (cwr_valid_i),
    .sram_addr_o (sram_addr_o),
    .sram_we_o   (sram_we_o),
    .sram_oe_o   (sram_oe_o),
    .fill_req_o  (fill_req_o),
    .fill_addr_o (fill_addr_o),
    .fill_valid_i(fill_valid_i),
    .fill_idx_i  (fill_idx_i),
    .fill_done_i (fill_done_i),
    .fill_err_i  (fill_err_i),
    .fill_perr_i (fill_perr_i),
    .status_o    (cache_status_o),
    .lookup_o    (lookup),
    .hit_o       (hit),
    .lookup_blk_o(lookup_blk)
  );

  assign req0_ready_o = ready[0];
  assign req1_ready_o = ready[1];
  assign rsp0_valid_o = rsp_valid[0];
  assign rsp1_valid_o = rsp_valid[1];

`ifdef RBCVR_OBSERVE
  assign dbg_lookup_o = lookup;
  assign dbg_hit_o    = hit;
  assign dbg_blk_o    = lookup_blk;
`else
  // Observation only: no pins on the board.
  wire unused_dbg = lookup ^ hit ^ (^lookup_blk);
`endif
endmodule
