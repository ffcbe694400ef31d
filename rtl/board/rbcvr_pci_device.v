// The PCI device of the board (an XC3195A): rbcvr_pci_unit with the board's
// input flip-flops (RegInputs = 1) and its ports as the package pins that
// docs/board.md lists for it (175 of the part's 176 user I/O).
//
//   PCI (49)      the bus as rbcvr_pci_unit has it, CLK and RST#, INTA#
//   LD (32)       local data bus, shared with the VU devices: the host's
//                 register writes to the VUs (wr_valid_o) and to the cache
//                 device (cwr_valid_o: control word 2 CONTROL, 3 MDRP) go out
//                 as wr_addr_o and the word on ld_o with ld_oe_o in the same
//                 clock; a result word comes in on ld_i the clock after
//                 res_rd_o / res_sel_o. ld_oe_o is never high in that clock.
//   VU status     res_valid_i, shadow_free_i, idle_i a VU; vu_err_i wired OR
//   CD (32)       the cache SRAM's data bus: fill word fill_idx_o, announced
//                 by fill_valid_o in clock t, is driven on cd_o in t+1
//   fill (35)     fill_req_i and the line's byte address bits 31:4 from the
//                 cache device; fill_valid/idx/done/err/perr to it
//   cache_status  {parity error (sticky), fill error (sticky), valid sweep
//                 running}: STATUS bits 25, 24 and 26 (the k+1 card's order)
//
// Every output is a register. NumVus = 1: the board carries VU 0 only, and the
// unit sees slot 1 as never free, idle and without a result (as rbcvr_top).
// StreamResults = 1: a result read runs at one data phase a clock, res_sel_o
// two words ahead of the word on AD (0: a wait state after each word, as
// configuration and register reads keep; docs/rtl_pci.md).
`include "rbcvr_card_defs.vh"

module rbcvr_pci_device #(
  parameter integer NumVus       = 2,
  parameter integer StreamResults = 1,
  parameter [15:0]  VendorId = `RBCVR_CARD_VENDOR_ID,
  parameter [15:0]  DeviceId = `RBCVR_CARD_DEVICE_ID
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  // PCI
  input  wire [31:0] ad_i,
  output wire [31:0] ad_o,
  output wire        ad_oe_o,
  input  wire [3:0]  cbe_i,
  output wire [3:0]  cbe_o,
  output wire        cbe_oe_o,
  input  wire        par_i,
  output wire        par_o,
  output wire        par_oe_o,
  input  wire        frame_n_i,
  output wire        frame_n_o,
  output wire        frame_oe_o,
  input  wire        irdy_n_i,
  output wire        irdy_n_o,
  output wire        irdy_oe_o,
  input  wire        trdy_n_i,
  output wire        trdy_n_o,
  output wire        trdy_oe_o,
  input  wire        devsel_n_i,
  output wire        devsel_n_o,
  output wire        devsel_oe_o,
  input  wire        stop_n_i,
  output wire        stop_n_o,
  output wire        stop_oe_o,
  output wire        perr_n_o,
  output wire        perr_oe_o,
  input  wire        idsel_i,
  output wire        req_n_o,
  input  wire        gnt_n_i,
  output wire        inta_oe_o,        // INTA#: open drain, low while this is 1
  // Local data bus LD and the VU devices
  input  wire [31:0] ld_i,
  output wire [31:0] ld_o,
  output wire        ld_oe_o,
  output wire [1:0]  wr_valid_o,
  output wire        cwr_valid_o,
  output wire [6:0]  wr_addr_o,
  output wire [1:0]  res_rd_o,
  output wire [2:0]  res_sel_o,
  output wire [1:0]  res_pop_o,
  input  wire [1:0]  res_valid_i,
  input  wire [1:0]  shadow_free_i,
  input  wire [1:0]  idle_i,
  input  wire        vu_err_i,
  // Cache SRAM data bus CD (fill words)
  output wire [31:0] cd_o,
  output wire        cd_oe_o,
  // Line fills for the cache device
  input  wire        fill_req_i,
  input  wire [27:0] fill_addr_i,      // byte address bits 31:4 of the line
  output wire        fill_valid_o,
  output wire [1:0]  fill_idx_o,
  output wire        fill_done_o,
  output wire        fill_err_o,
  output wire        fill_perr_o,
  input  wire [2:0]  cache_status_i    // {parity error, fill error, valid sweep running}
);
  localparam integer CsPerr  = 2;
  localparam integer CsFill  = 1;
  localparam integer CsSweep = 0;
  localparam [1:0]   VuCount = NumVus == 1 ? 2'd1 : 2'd2;
  localparam [1:0]   VuOn    = NumVus == 1 ? 2'b01 : 2'b11;

  // STATUS[31:24]: 31:30 the number of VUs, 27 a VU's error, 26 the valid
  // sweep, 25 a fill parity error, 24 a failed fill (as rbcvr_top).
  wire [7:0] top_status = {VuCount, 2'b00, vu_err_i, cache_status_i[CsSweep], cache_status_i[CsPerr],
                           cache_status_i[CsFill]};
  wire       top_error = vu_err_i | cache_status_i[CsPerr] | cache_status_i[CsFill];

  wire        fill_valid;
  wire [31:0] fill_data;
  /* verilator lint_off UNUSEDSIGNAL */
  // The cache device takes CONTROL and MDRP from LD (cwr_valid_o), so the
  // unit's own copies of them are read back by the host only.
  wire [20:0] unused_mdrp;
  wire        unused_invalidate, unused_err_clear;
  /* verilator lint_on UNUSEDSIGNAL */

  rbcvr_pci_unit #(
    .VendorId (VendorId),
    .DeviceId (DeviceId),
    .RegInputs(1),
    .StreamResults(StreamResults)
  ) u_unit (
    .clk_i             (clk_i),
    .rst_ni            (rst_ni),
    .ad_i              (ad_i),
    .ad_o              (ad_o),
    .ad_oe_o           (ad_oe_o),
    .cbe_i             (cbe_i),
    .cbe_o             (cbe_o),
    .cbe_oe_o          (cbe_oe_o),
    .par_i             (par_i),
    .par_o             (par_o),
    .par_oe_o          (par_oe_o),
    .frame_n_i         (frame_n_i),
    .frame_n_o         (frame_n_o),
    .frame_oe_o        (frame_oe_o),
    .irdy_n_i          (irdy_n_i),
    .irdy_n_o          (irdy_n_o),
    .irdy_oe_o         (irdy_oe_o),
    .trdy_n_i          (trdy_n_i),
    .trdy_n_o          (trdy_n_o),
    .trdy_oe_o         (trdy_oe_o),
    .devsel_n_i        (devsel_n_i),
    .devsel_n_o        (devsel_n_o),
    .devsel_oe_o       (devsel_oe_o),
    .stop_n_i          (stop_n_i),
    .stop_n_o          (stop_n_o),
    .stop_oe_o         (stop_oe_o),
    .perr_n_o          (perr_n_o),
    .perr_oe_o         (perr_oe_o),
    .idsel_i           (idsel_i),
    .req_n_o           (req_n_o),
    .gnt_n_i           (gnt_n_i),
    .fill_req_i        (fill_req_i),
    .fill_addr_i       ({fill_addr_i, 4'h0}),
    .fill_valid_o      (fill_valid),
    .fill_idx_o        (fill_idx_o),
    .fill_data_o       (fill_data),
    .fill_done_o       (fill_done_o),
    .fill_err_o        (fill_err_o),
    .fill_perr_o       (fill_perr_o),
    .vu_wr_valid_o     (wr_valid_o),
    .cwr_valid_o       (cwr_valid_o),
    .vu_wr_addr_o      (wr_addr_o),
    .vu_wr_data_o      (ld_o),
    .ld_oe_o           (ld_oe_o),
    .vu_shadow_free_i  (shadow_free_i & VuOn),
    .vu_idle_i         (idle_i | ~VuOn),
    .vu_res_valid_i    (res_valid_i & VuOn),
    .vu_res_rd_o       (res_rd_o),
    .vu_res_sel_o      (res_sel_o),
    .res_word_i        (ld_i),
    .vu_res_pop_o      (res_pop_o),
    .mdrp_o            (unused_mdrp),
    .cache_invalidate_o(unused_invalidate),
    .err_clear_o       (unused_err_clear),
    .top_status_i      (top_status),
    .top_error_i       (top_error),
    .inta_oe_o         (inta_oe_o)
  );

  // The unit's fill word follows fill_valid by a clock (it comes from the AD
  // input flip-flops), which is when the cache writes it into the SRAM.
  reg cd_oe_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) cd_oe_q <= 1'b0;
    else         cd_oe_q <= fill_valid;
  end
  assign fill_valid_o = fill_valid;
  assign cd_o = fill_data;
  assign cd_oe_o = cd_oe_q;
endmodule
