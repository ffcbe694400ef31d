// The board on the bench: rbcvr_board with its two weight PROMs
// (rbcvr_weight_proms, loaded from the generator's image), the top that
// sim/rtl/rtl_system.cpp drives under Verilator. The PCI bus, the cache
// SRAM and the observation outputs are the board's.
module rbcvr_board_bench #(
  parameter integer NumVus = 2,
  parameter [8*1024-1:0] Image = "weights.hex"  // fallback; the harness passes +rbcvr_prom_image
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
  // Observation (for the testbench; no trace of the board)
  output wire        dbg_lookup_o,     // a cache lookup was decided in the previous clock
  output wire        dbg_hit_o,        // ... and it hit
  output wire [20:0] dbg_blk_o,        // ... for this block {Zb, Yb, Xb}
  output wire [1:0]  dbg_vu_err_o,     // each VU's sticky error flag
  output wire [1:0]  dbg_vu_idle_o,    // each VU has no ray running
  output wire        dbg_bus_fault_o,  // two drivers on LD or CD in this clock
  // Each VU's element request channel at the cache device's pins (the
  // harness's timeline: a VU waiting for an element). The board has no such
  // pins for the bench: hierarchical references, read only.
  output wire [1:0]  dbg_vu_req_o,     // req_valid: the VU asks for an element
  output wire [1:0]  dbg_vu_ready_o,   // req_ready: the cache device takes it in this clock
  output wire [1:0]  dbg_vu_rsp_o      // rsp_valid: the element is on CD
);
  wire [19:0] prom0_addr, prom1_addr;
  wire [7:0]  prom0_data, prom1_data;

  rbcvr_weight_proms #(
    .Image(Image)
  ) u_proms (
    .clk_i  (clk_i),
    .addr0_i(prom0_addr),
    .data0_o(prom0_data),
    .addr1_i(prom1_addr),
    .data1_o(prom1_data)
  );

  rbcvr_board #(
    .NumVus(NumVus)
  ) u_board (
    .clk_i           (clk_i),
    .rst_ni          (rst_ni),
    .ad_i            (ad_i),
    .ad_o            (ad_o),
    .ad_oe_o         (ad_oe_o),
    .cbe_i           (cbe_i),
    .cbe_o           (cbe_o),
    .cbe_oe_o        (cbe_oe_o),
    .par_i           (par_i),
    .par_o           (par_o),
    .par_oe_o        (par_oe_o),
    .frame_n_i       (frame_n_i),
    .frame_n_o       (frame_n_o),
    .frame_oe_o      (frame_oe_o),
    .irdy_n_i        (irdy_n_i),
    .irdy_n_o        (irdy_n_o),
    .irdy_oe_o       (irdy_oe_o),
    .trdy_n_i        (trdy_n_i),
    .trdy_n_o        (trdy_n_o),
    .trdy_oe_o       (trdy_oe_o),
    .devsel_n_i      (devsel_n_i),
    .devsel_n_o      (devsel_n_o),
    .devsel_oe_o     (devsel_oe_o),
    .stop_n_i        (stop_n_i),
    .stop_n_o        (stop_n_o),
    .stop_oe_o       (stop_oe_o),
    .perr_n_o        (perr_n_o),
    .perr_oe_o       (perr_oe_o),
    .idsel_i         (idsel_i),
    .req_n_o         (req_n_o),
    .gnt_n_i         (gnt_n_i),
    .inta_oe_o       (inta_oe_o),
    .sram_addr_o     (sram_addr_o),
    .sram_wdata_o    (sram_wdata_o),
    .sram_we_o       (sram_we_o),
    .sram_rdata_i    (sram_rdata_i),
    .dbg_lookup_o    (dbg_lookup_o),
    .dbg_hit_o       (dbg_hit_o),
    .dbg_blk_o       (dbg_blk_o),
    .dbg_vu_err_o    (dbg_vu_err_o),
    .dbg_vu_idle_o   (dbg_vu_idle_o),
    .dbg_bus_fault_o (dbg_bus_fault_o),
    .prom0_addr_o (prom0_addr),
    .prom0_data_i (prom0_data),
    .prom1_addr_o (prom1_addr),
    .prom1_data_i (prom1_data)
  );
  assign dbg_vu_req_o   = u_board.req_valid;
  assign dbg_vu_ready_o = u_board.req_ready;
  assign dbg_vu_rsp_o   = u_board.rsp_valid;
endmodule
