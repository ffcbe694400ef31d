// The board (paper figure 9, docs/board.md): the PCI device (XC3195A), the
// cache device (XC4013) with the cache SRAM, and one or two VU devices
// (XC4013), each with its weight PROM, wired as the printed circuit board
// wires them. Every device is a module whose ports are its package pins,
// the same modules the area flow measures, so what is simulated here is the
// design that is counted.
//
// Outside the devices, and so ports here: the PCI bus (split into _i, _o
// and _oe_o as the PCI device has it), the cache SRAM (2 x 64K x 16 as one
// 32-bit word, asynchronous: the data for sram_addr_o comes back on
// sram_rdata_i in the same clock; it drives the CD bus while the cache
// device raises its output enable, and writes sram_wdata_o, the CD bus, when
// sram_we_o) and each VU's weight PROM (synchronous: promN_data_i is the
// data for the address promN_addr_o had in the previous clock).
//
// LD and CD are shared traces: each is the OR of its drivers' values, each
// gated by that driver's enable. Two enables on one trace in one clock is a
// board fault, raised on dbg_bus_fault_o for the harness.
//
// NumVus = 1 leaves VU 1's socket empty: its status reads idle with nothing
// free and no result, and it never requests.
//
// Waiver: rtl/ holds more than one top on purpose: this board, the k+1
// study card (rtl/top/rbcvr_top) and the area flow's study device wrappers
// (rtl/study), each verilated or synthesized on its own (sim/rtl/*.cmake,
// scripts/area), so a lint of the whole tree without --top-module sees them
// all. scripts/lint_rtl.sh lints each top on its own.
// The cache device's fill queue and 16-bit tags (docs/rtl_cache.md, "Fill
// queue"): off unless RBCVR_CACHE_FILL_QUEUE / RBCVR_CACHE_SHORT_TAG are
// defined to 1 (board models built to measure them, sim/rtl/board.cmake).
`ifndef RBCVR_CACHE_FILL_QUEUE
`define RBCVR_CACHE_FILL_QUEUE 0
`endif
`ifndef RBCVR_CACHE_SHORT_TAG
`define RBCVR_CACHE_SHORT_TAG 0
`endif
/* verilator lint_off MULTITOP */
module rbcvr_board #(
  parameter integer NumVus = 2,
  parameter integer CacheFillQueue = `RBCVR_CACHE_FILL_QUEUE,
  parameter integer CacheShortTag  = `RBCVR_CACHE_SHORT_TAG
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
  output wire        inta_oe_o,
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
  // Observation (for the testbench; no trace of the board)
  output wire        dbg_lookup_o,     // a cache lookup was decided in the previous clock
  output wire        dbg_hit_o,        // ... and it hit
  output wire [20:0] dbg_blk_o,        // ... for this block {Zb, Yb, Xb}
  output wire [1:0]  dbg_vu_err_o,     // each VU's sticky error flag
  output wire [1:0]  dbg_vu_idle_o,    // each VU has no ray running
  output wire        dbg_bus_fault_o   // two drivers on LD or CD in this clock
);
  `include "rbcvr_vu_pkg.vh"
  localparam integer Units  = 2;
  localparam integer LineW  = 28;

  // ---- Traces ------------------------------------------------------------------
  wire [DataW-1:0]  pci_ld, pci_cd;
  wire              pci_ld_oe, pci_cd_oe;
  wire [Units*DataW-1:0] vu_ld;
  wire [Units-1:0]  vu_ld_oe;
  wire [1:0]        wr_valid;
  wire              cwr_valid;
  wire [6:0]        wr_addr;
  wire [1:0]        res_rd, res_pop;
  wire [2:0]        res_sel;
  wire [Units-1:0]  res_valid, shadow_free, idle, vu_err;
  wire [Units-1:0]  req_valid, req_ready, rsp_valid;
  wire [Units*CellW-1:0] req_x, req_y, req_z;
  wire [Units*PromAddrW-1:0] prom_addr;
  wire [Units*PromDataW-1:0] prom_data = {prom1_data_i, prom0_data_i};
  wire              sram_oe;
  wire              fill_req, fill_valid, fill_done, fill_err, fill_perr;
  wire [LineW-1:0]  fill_addr;
  wire [1:0]        fill_idx;
  wire [2:0]        cache_status;

  // LD: the PCI device's register writes or one VU's result word.
  wire [DataW-1:0] ld = ({DataW{pci_ld_oe}} & pci_ld)
                      | ({DataW{vu_ld_oe[0]}} & vu_ld[0 +: DataW])
                      | ({DataW{vu_ld_oe[1]}} & vu_ld[DataW +: DataW]);
  // CD: the SRAM's read data or the PCI device's fill word.
  wire [DataW-1:0] cd = ({DataW{sram_oe}} & sram_rdata_i) | ({DataW{pci_cd_oe}} & pci_cd);

  wire [2:0] ld_drivers = {pci_ld_oe, vu_ld_oe};
  wire       ld_fault = (ld_drivers & (ld_drivers - 3'd1)) != 3'd0;
  wire       cd_fault = sram_oe && (pci_cd_oe || sram_we_o);

  // ---- PCI device ----------------------------------------------------------------
  rbcvr_pci_device #(
    .NumVus(NumVus)
  ) u_pci (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .ad_i           (ad_i),
    .ad_o           (ad_o),
    .ad_oe_o        (ad_oe_o),
    .cbe_i          (cbe_i),
    .cbe_o          (cbe_o),
    .cbe_oe_o       (cbe_oe_o),
    .par_i          (par_i),
    .par_o          (par_o),
    .par_oe_o       (par_oe_o),
    .frame_n_i      (frame_n_i),
    .frame_n_o      (frame_n_o),
    .frame_oe_o     (frame_oe_o),
    .irdy_n_i       (irdy_n_i),
    .irdy_n_o       (irdy_n_o),
    .irdy_oe_o      (irdy_oe_o),
    .trdy_n_i       (trdy_n_i),
    .trdy_n_o       (trdy_n_o),
    .trdy_oe_o      (trdy_oe_o),
    .devsel_n_i     (devsel_n_i),
    .devsel_n_o     (devsel_n_o),
    .devsel_oe_o    (devsel_oe_o),
    .stop_n_i       (stop_n_i),
    .stop_n_o       (stop_n_o),
    .stop_oe_o      (stop_oe_o),
    .perr_n_o       (perr_n_o),
    .perr_oe_o      (perr_oe_o),
    .idsel_i        (idsel_i),
    .req_n_o        (req_n_o),
    .gnt_n_i        (gnt_n_i),
    .inta_oe_o      (inta_oe_o),
    .ld_i           (ld),
    .ld_o           (pci_ld),
    .ld_oe_o        (pci_ld_oe),
    .wr_valid_o     (wr_valid),
    .cwr_valid_o    (cwr_valid),
    .wr_addr_o      (wr_addr),
    .res_rd_o       (res_rd),
    .res_sel_o      (res_sel),
    .res_pop_o      (res_pop),
    .res_valid_i    (res_valid),
    .shadow_free_i  (shadow_free),
    .idle_i         (idle),
    .vu_err_i       (|vu_err),
    .cd_o           (pci_cd),
    .cd_oe_o        (pci_cd_oe),
    .fill_req_i     (fill_req),
    .fill_addr_i    (fill_addr),
    .fill_valid_o   (fill_valid),
    .fill_idx_o     (fill_idx),
    .fill_done_o    (fill_done),
    .fill_err_o     (fill_err),
    .fill_perr_o    (fill_perr),
    .cache_status_i (cache_status)
  );

  // ---- Cache device ------------------------------------------------------------
  rbcvr_cache_device #(
    .ShortTag (CacheShortTag),
    .FillQueue(CacheFillQueue)
  ) u_cache (
    .clk_i         (clk_i),
    .rst_ni        (rst_ni),
    .ld_i          (ld),
    .wr_valid_i    (wr_valid[0]),
    .cwr_valid_i   (cwr_valid),
    .wr_addr_i     (wr_addr),
    .req0_valid_i  (req_valid[0]),
    .req0_x_i      (req_x[0 +: CellW]),
    .req0_y_i      (req_y[0 +: CellW]),
    .req0_z_i      (req_z[0 +: CellW]),
    .req0_ready_o  (req_ready[0]),
    .rsp0_valid_o  (rsp_valid[0]),
    .req1_valid_i  (req_valid[1]),
    .req1_x_i      (req_x[CellW +: CellW]),
    .req1_y_i      (req_y[CellW +: CellW]),
    .req1_z_i      (req_z[CellW +: CellW]),
    .req1_ready_o  (req_ready[1]),
    .rsp1_valid_o  (rsp_valid[1]),
    .sram_addr_o   (sram_addr_o),
    .sram_we_o     (sram_we_o),
    .sram_oe_o     (sram_oe),
    .fill_req_o    (fill_req),
    .fill_addr_o   (fill_addr),
    .fill_valid_i  (fill_valid),
    .fill_idx_i    (fill_idx),
    .fill_done_i   (fill_done),
    .fill_err_i    (fill_err),
    .fill_perr_i   (fill_perr),
`ifdef RBCVR_OBSERVE
    .dbg_lookup_o  (dbg_lookup_o),
    .dbg_hit_o     (dbg_hit_o),
    .dbg_blk_o     (dbg_blk_o),
`endif
    .cache_status_o(cache_status)
  );
`ifndef RBCVR_OBSERVE
  assign dbg_lookup_o = 1'b0;
  assign dbg_hit_o    = 1'b0;
  assign dbg_blk_o    = 21'd0;
`endif

  // ---- VU devices --------------------------------------------------------------
  genvar u;
  generate
    for (u = 0; u < Units; u = u + 1) begin : g_vu
      if (u < NumVus) begin : g_on
        rbcvr_vu_device u_vu (
          .clk_i        (clk_i),
          .rst_ni       (rst_ni),
          .ld_i         (ld),
          .ld_o         (vu_ld[u*DataW +: DataW]),
          .ld_oe_o      (vu_ld_oe[u]),
          .wr_valid_i   (wr_valid[u]),
          .wr_addr_i    (wr_addr),
          .res_rd_i     (res_rd[u]),
          .res_sel_i    (res_sel),
          .res_pop_i    (res_pop[u]),
          .res_valid_o  (res_valid[u]),
          .shadow_free_o(shadow_free[u]),
          .idle_o       (idle[u]),
          .err_o        (vu_err[u]),
          .req_valid_o  (req_valid[u]),
          .req_x_o      (req_x[u*CellW +: CellW]),
          .req_y_o      (req_y[u*CellW +: CellW]),
          .req_z_o      (req_z[u*CellW +: CellW]),
          .req_ready_i  (req_ready[u]),
          .rsp_valid_i  (rsp_valid[u]),
          .cd_i         (cd),
          .prom_addr_o  (prom_addr[u*PromAddrW +: PromAddrW]),
          .prom_data_i  (prom_data[u*PromDataW +: PromDataW])
        );
      end else begin : g_off
        // An empty socket: never free for a ray, idle, no request, no result.
        assign vu_ld[u*DataW +: DataW] = {DataW{1'b0}};
        assign vu_ld_oe[u] = 1'b0;
        assign res_valid[u] = 1'b0;
        assign shadow_free[u] = 1'b0;
        assign idle[u] = 1'b1;
        assign vu_err[u] = 1'b0;
        assign req_valid[u] = 1'b0;
        assign req_x[u*CellW +: CellW] = {CellW{1'b0}};
        assign req_y[u*CellW +: CellW] = {CellW{1'b0}};
        assign req_z[u*CellW +: CellW] = {CellW{1'b0}};
        assign prom_addr[u*PromAddrW +: PromAddrW] = {PromAddrW{1'b0}};
        wire unused_socket = ^{wr_valid[u], res_rd[u], res_pop[u], req_ready[u], rsp_valid[u],
                               prom_data[u*PromDataW +: PromDataW]};
      end
    end
  endgenerate

  assign sram_wdata_o    = cd;
  assign prom0_addr_o    = prom_addr[0 +: PromAddrW];
  assign prom1_addr_o    = prom_addr[PromAddrW +: PromAddrW];
  assign dbg_vu_err_o    = vu_err;
  assign dbg_vu_idle_o   = idle;
  assign dbg_bus_fault_o = ld_fault || cd_fault;
endmodule
