// The accelerator card (paper figure 9): the PCI-Interface Unit, the Cache
// Controller with its element-request arbiter, and one or two Visualization
// Units, each with its weight PROM port and its result register as eight
// words for the PCI unit's result window. docs/rtl.md has the block diagram.
//
// Outside the card's logic, and so ports here: the PCI bus (split into _i,
// _o and _oe_o as rbcvr_pci_unit has it), the cache SRAM (the paper's
// 2 x 64K x 16 high-speed SRAM, as one 32-bit word; asynchronous read: the
// data for sram_addr_o must come back on sram_rdata_i in the same clock) and
// each VU's weight PROM (a synchronous 2^20 x 8 ROM: promN_data_i is the
// data for the address promN_addr_o had in the previous clock).
//
// NumVus = 1 builds the card with VU 0 only: VU 1's register window takes no
// ray (its shadow set never frees, so a ray write to it is retried), its
// idle bit reads 1 and it never has a result.
//
// STATUS[31:24] (top_status of rbcvr_pci_unit):
//   24 fill error (sticky)        25 fill parity error (sticky)
//   26 cache valid sweep running  27 a VU's sticky error flag
//   31:30 number of VUs
`include "rbcvr_card_defs.vh"

module rbcvr_top #(
  parameter integer  NumVus       = 2,
  parameter integer  HitUnderMiss = 0,  // 1: the cache serves hits while a fill is on the bus
  parameter [15:0]   VendorId = `RBCVR_CARD_VENDOR_ID,
  parameter [15:0]   DeviceId = `RBCVR_CARD_DEVICE_ID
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
  // Cache SRAM
  output wire [15:0] sram_addr_o,
  output wire [31:0] sram_wdata_o,
  output wire        sram_we_o,
  input  wire [31:0] sram_rdata_i,
  // Weight PROMs
  output wire [19:0] prom0_addr_o,
  input  wire [7:0]  prom0_data_i,
  output wire [19:0] prom1_addr_o,
  input  wire [7:0]  prom1_data_i,
  // Observation (registered; for the testbench, unconnected on a card)
  output wire        dbg_lookup_o,     // a cache lookup was decided in the previous clock
  output wire        dbg_hit_o,        // ... and it hit
  output wire [20:0] dbg_blk_o,        // ... for this block {Zb, Yb, Xb}
  output wire [1:0]  dbg_vu_err_o,     // each VU's sticky error flags, ORed
  output wire [1:0]  dbg_vu_idle_o     // each VU has no ray running
);
  `include "rbcvr_vu_pkg.vh"
  localparam integer Units   = 2;      // VU slots of the PCI unit's map
  localparam [1:0]   VuCount = NumVus == 1 ? 2'd1 : 2'd2;

  // ---- Wires between the units ---------------------------------------------
  wire [1:0]         vu_wr_valid;
  wire [6:0]         vu_wr_addr;
  wire [31:0]        vu_wr_data;
  wire [1:0]         vu_shadow_free, vu_idle, vu_res_valid, vu_res_pop, vu_err;
  wire [2:0]         vu_res_sel;
  wire [Units*DataW-1:0] vu_res_word;
  wire [1:0]         vu_req_valid, vu_req_ready;
  wire [Units*AddrW-1:0] vu_req_addr;
  wire [Units*CellW-1:0] vu_req_x, vu_req_y, vu_req_z;
  wire [Units*PromAddrW-1:0] prom_addr;
  wire [Units*PromDataW-1:0] prom_data = {prom1_data_i, prom0_data_i};
  wire [20:0]        mdrp;
  wire               cache_invalidate, err_clear;
  wire               fill_req, fill_valid, fill_done, fill_err, fill_perr;
  wire [31:0]        fill_addr, fill_data;
  wire [1:0]         fill_idx;
  wire               arb_valid, arb_vu, cache_ready;
  wire [31:0]        arb_addr;
  wire [20:0]        arb_blk;
  wire [1:0]         arb_sub;
  wire [1:0]         rsp_valid;
  wire [Units*DataW-1:0] rsp_data;
  wire               cache_clearing, cache_fill_err, cache_perr;

  wire [7:0] top_status = {VuCount, 2'b00, |vu_err, cache_clearing, cache_perr, cache_fill_err};
  // The unit asks for a result word with res_rd (VU u's word in the same
  // clock here); the board's LD signals (cwr_valid, ld_oe) are not needed on
  // this card, where the cache takes MDRP and the control pulses directly.
  wire [1:0] vu_res_rd;
  /* verilator lint_off UNUSEDSIGNAL */
  wire       unused_cwr_valid, unused_ld_oe;
  wire       unused_res_rd0 = vu_res_rd[0];  // one VU's bit selects between the two
  /* verilator lint_on UNUSEDSIGNAL */

  // ---- PCI-Interface Unit ---------------------------------------------------
  rbcvr_pci_unit #(
    .VendorId(VendorId),
    .DeviceId(DeviceId)
  ) u_pci (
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
    .fill_req_i        (fill_req),
    .fill_addr_i       (fill_addr),
    .fill_valid_o      (fill_valid),
    .fill_idx_o        (fill_idx),
    .fill_data_o       (fill_data),
    .fill_done_o       (fill_done),
    .fill_err_o        (fill_err),
    .fill_perr_o       (fill_perr),
    .vu_wr_valid_o     (vu_wr_valid),
    .cwr_valid_o       (unused_cwr_valid),
    .vu_wr_addr_o      (vu_wr_addr),
    .vu_wr_data_o      (vu_wr_data),
    .ld_oe_o           (unused_ld_oe),
    .vu_shadow_free_i  (vu_shadow_free),
    .vu_idle_i         (vu_idle),
    .vu_res_valid_i    (vu_res_valid),
    .vu_res_rd_o       (vu_res_rd),
    .vu_res_sel_o      (vu_res_sel),
    .res_word_i        (vu_res_rd[1] ? vu_res_word[DataW +: DataW] : vu_res_word[0 +: DataW]),
    .vu_res_pop_o      (vu_res_pop),
    .mdrp_o            (mdrp),
    .cache_invalidate_o(cache_invalidate),
    .err_clear_o       (err_clear),
    .top_status_i      (top_status),
    .top_error_i       (cache_fill_err | cache_perr | (|vu_err)),
    .inta_oe_o         (inta_oe_o)
  );

  // ---- Element requests: arbiter and cache controller -----------------------
  rbcvr_elem_arbiter u_arb (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .req_valid_i(vu_req_valid),
    .req_addr_i (vu_req_addr),
    .req_x_i    (vu_req_x),
    .req_y_i    (vu_req_y),
    .req_z_i    (vu_req_z),
    .req_ready_o(vu_req_ready),
    .ready_i    (cache_ready),
    .valid_o    (arb_valid),
    .addr_o     (arb_addr),
    .blk_o      (arb_blk),
    .sub_o      (arb_sub),
    .vu_o       (arb_vu)
  );

  rbcvr_cache_ctrl #(
    .HitUnderMiss(HitUnderMiss)
  ) u_cache (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .req_valid_i (arb_valid),
    .req_ready_o (cache_ready),
    .req_addr_i  (arb_addr),
    .req_blk_i   (arb_blk),
    .req_sub_i   (arb_sub),
    .req_vu_i    (arb_vu),
    .rsp_valid_o (rsp_valid),
    .rsp_data_o  (rsp_data),
    .mdrp_i      (mdrp),
    .invalidate_i(cache_invalidate),
    .err_clear_i (err_clear),
    .fill_req_o  (fill_req),
    .fill_addr_o (fill_addr),
    .fill_valid_i(fill_valid),
    .fill_idx_i  (fill_idx),
    .fill_data_i (fill_data),
    .fill_done_i (fill_done),
    .fill_err_i  (fill_err),
    .fill_perr_i (fill_perr),
    .sram_addr_o (sram_addr_o),
    .sram_wdata_o(sram_wdata_o),
    .sram_we_o   (sram_we_o),
    .sram_rdata_i(sram_rdata_i),
    .clearing_o  (cache_clearing),
    .fill_err_o  (cache_fill_err),
    .perr_o      (cache_perr),
    .lookup_o    (dbg_lookup_o),
    .hit_o       (dbg_hit_o),
    .lookup_blk_o(dbg_blk_o)
  );

  // ---- Visualization Units ----------------------------------------------------
  genvar u;
  generate
    for (u = 0; u < Units; u = u + 1) begin : g_vu
      if (u < NumVus) begin : g_on
        wire [79:0] res_acc;
        wire [59:0] res_count;
        wire [31:0] res_id;
        wire [7:0]  res_opaque;
        wire        res_landed, err_mult_hazard, err_protocol, rsp_ready;

        rbcvr_vu u_vu (
          .clk_i            (clk_i),
          .rst_ni           (rst_ni),
          .wr_valid_i       (vu_wr_valid[u]),
          .wr_addr_i        (vu_wr_addr),
          .wr_data_i        (vu_wr_data),
          .req_ready_i      (vu_req_ready[u]),
          .rsp_valid_i      (rsp_valid[u]),
          .rsp_data_i       (rsp_data[u*DataW +: DataW]),
          .prom_data_i      (prom_data[u*PromDataW +: PromDataW]),
          .res_ready_i      (vu_res_pop[u]),
          .shadow_free_o    (vu_shadow_free[u]),
          .idle_o           (vu_idle[u]),
          .req_valid_o      (vu_req_valid[u]),
          .req_addr_o       (vu_req_addr[u*AddrW +: AddrW]),
          .req_x_o          (vu_req_x[u*CellW +: CellW]),
          .req_y_o          (vu_req_y[u*CellW +: CellW]),
          .req_z_o          (vu_req_z[u*CellW +: CellW]),
          .rsp_ready_o      (rsp_ready),
          .prom_addr_o      (prom_addr[u*PromAddrW +: PromAddrW]),
          .res_valid_o      (vu_res_valid[u]),
          .res_id_o         (res_id),
          .res_acc_o        (res_acc),
          .res_opaque_o     (res_opaque),
          .res_landed_o     (res_landed),
          .res_count_o      (res_count),
          .err_mult_hazard_o(err_mult_hazard),
          .err_protocol_o   (err_protocol)
        );
        assign vu_err[u] = err_mult_hazard | err_protocol;

        rbcvr_result_mux u_res (
          .sel_i   (vu_res_sel),
          .id_i    (res_id),
          .acc_i   (res_acc),
          .opaque_i(res_opaque),
          .landed_i(res_landed),
          .count_i (res_count),
          .word_o  (vu_res_word[u*DataW +: DataW])
        );
        // The unit takes every response (rsp_ready_o is constant 1).
        wire unused_rsp_ready = rsp_ready;
      end else begin : g_off
        // An empty slot: never free for a ray, idle, no request, no result.
        assign vu_shadow_free[u] = 1'b0;
        assign vu_idle[u] = 1'b1;
        assign vu_req_valid[u] = 1'b0;
        assign vu_req_addr[u*AddrW +: AddrW] = {AddrW{1'b0}};
        assign vu_req_x[u*CellW +: CellW] = {CellW{1'b0}};
        assign vu_req_y[u*CellW +: CellW] = {CellW{1'b0}};
        assign vu_req_z[u*CellW +: CellW] = {CellW{1'b0}};
        assign prom_addr[u*PromAddrW +: PromAddrW] = {PromAddrW{1'b0}};
        assign vu_res_valid[u] = 1'b0;
        assign vu_res_word[u*DataW +: DataW] = {DataW{1'b0}};
        assign vu_err[u] = 1'b0;
        wire unused_slot = ^{vu_wr_valid[u], vu_req_ready[u], vu_res_pop[u], prom_data[u*PromDataW +: PromDataW],
                             rsp_valid[u], rsp_data[u*DataW +: DataW]};
      end
    end
  endgenerate

  assign prom0_addr_o = prom_addr[0 +: PromAddrW];
  assign prom1_addr_o = prom_addr[PromAddrW +: PromAddrW];
  assign dbg_vu_err_o = vu_err;
  assign dbg_vu_idle_o = vu_idle;
endmodule
