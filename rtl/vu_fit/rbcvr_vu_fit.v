// The Visualization Unit for a 30 ns clock on one XC4013 (docs/area.md,
// "Beside the paper"): the ports of rtl/vu/rbcvr_vu.v, so the same
// clock loop, host and device wrapper drive it, and the same results, with
// the loop-carried path cut into three clocks and the multiplier into two:
// k + 3 clocks a raypoint (k the memory latency) instead of k + 1.
//
// Reused unchanged from rtl/vu: rbcvr_vu_regs, rbcvr_inc_sram, rbcvr_ray_ctrl,
// rbcvr_prom_if, rbcvr_vu_result (and rbcvr_elem_addr in the sequencer).
// New here: rbcvr_fit_addr_seq (loop in stages A, B, C), rbcvr_fit_grey_proc
// (stages st0..st8) and rbcvr_fit_mul8r2 (the two-stage multiplier).
//
// Stats = 0 (the default, the variant that is measured for the XC4013) leaves
// out the five statistics counters, which the paper does not have:
// res_count_o is then 0. Stats = 1 keeps them, and every result field equals
// rbcvr_vu's. Stats = 2 keeps visited and empty only, the counts a result
// record carries: the board's VU (docs/board.md).
`include "rbcvr_vu_defs.vh"

module rbcvr_vu_fit #(
  parameter integer Stats = 0
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  input  wire        wr_valid_i,
  input  wire [`RBCVR_REG_ADDR_W-1:0]  wr_addr_i,
  input  wire [`RBCVR_DATA_W-1:0]      wr_data_i,
  input  wire        req_ready_i,
  input  wire        rsp_valid_i,
  input  wire [`RBCVR_ELEM_W-1:0]      rsp_data_i,
  input  wire [`RBCVR_PROM_DATA_W-1:0] prom_data_i,
  input  wire        res_ready_i,
  output wire        shadow_free_o,
  output wire        idle_o,
  output wire        req_valid_o,
  output wire [`RBCVR_ADDR_W-1:0]      req_addr_o,
  output wire [`RBCVR_CELL_W-1:0]      req_x_o,
  output wire [`RBCVR_CELL_W-1:0]      req_y_o,
  output wire [`RBCVR_CELL_W-1:0]      req_z_o,
  output wire        rsp_ready_o,
  output wire [`RBCVR_PROM_ADDR_W-1:0] prom_addr_o,
  output wire        res_valid_o,
  output wire [`RBCVR_DATA_W-1:0]      res_id_o,
  output wire [`RBCVR_RES_ACC_W-1:0]   res_acc_o,    // {acc3, acc2, acc1, acc0}
  output wire [`RBCVR_GREY_W-1:0]      res_opaque_o,
  output wire        res_landed_o,
  output wire [`RBCVR_RES_COUNT_W-1:0] res_count_o,  // {full, below, discarded, empty, visited}
  output wire        err_mult_hazard_o,
  output wire        err_protocol_o
);
  `include "rbcvr_vu_pkg.vh"

  wire [AddrW-1:0]     base;
  wire [AxisBitsW-1:0] bx, by, bz;
  wire [GreyW-1:0]     threshold;
  wire [CntW-1:0]      landing;
  wire [Materials*PropW-1:0] prop;
  wire [DataW-1:0]     sh_id;
  wire [PosW-1:0]      sh_x, sh_y, sh_z;
  wire [CueW-1:0]      sh_f;
  wire [CntW-1:0]      sh_n;
  wire [OctantW-1:0]   sh_octant;
  wire                 pending, abank;
  wire                 inc_we;
  wire [IncAddrW-1:0]  inc_waddr;
  wire [IncFieldW-1:0] inc_wfield;
  wire [PosW-1:0]      inc_wdata;
  wire [SkipW-1:0]     inc_sel;
  wire                 inc_rd;
  wire [PosW-1:0]      inc_x, inc_y, inc_z;
  wire [CueW-1:0]      inc_f;
  wire [CntW-1:0]      inc_m;
  wire                 running, ending, start, res_free;
  wire [DataW-1:0]     id;
  wire                 accept, outstanding, seq_busy;
  wire                 x0;
  wire [OffsetW-1:0]   off_a, off_b, off_g;
  wire [GreyW-1:0]     cue;
  wire [CntW-1:0]      r;
  wire                 req_valid;
  wire                 busy;
  wire [CntW-1:0]      limit;
  wire [Materials*AccW-1:0]    acc;
  wire [GreyW-1:0]             opq;
  wire                         landed;
  wire [StatCounters*CntW-1:0] count;
  // The dual-port SRAM is read every clock; only stages B and C use what it reads.
  wire unused_inc_rd = inc_rd;
  // A ray ends only into an empty result register, not into one the host pops
  // in the same clock (res_free): the pop pin then reaches no clock enable
  // through ending and start (30.6 ns), for at most one clock more a ray.
  wire unused_res_free = res_free;

  rbcvr_vu_regs u_regs (
    .clk_i        (clk_i),
    .rst_ni       (rst_ni),
    .wr_valid_i   (wr_valid_i),
    .wr_addr_i    (wr_addr_i),
    .wr_data_i    (wr_data_i),
    .start_i      (start),
    .base_o       (base),
    .bx_o         (bx),
    .by_o         (by),
    .bz_o         (bz),
    .threshold_o  (threshold),
    .landing_o    (landing),
    .prop_o       (prop),
    .sh_id_o      (sh_id),
    .sh_x_o       (sh_x),
    .sh_y_o       (sh_y),
    .sh_z_o       (sh_z),
    .sh_f_o       (sh_f),
    .sh_n_o       (sh_n),
    .sh_octant_o  (sh_octant),
    .pending_o    (pending),
    .abank_o      (abank),
    .inc_we_o     (inc_we),
    .inc_waddr_o  (inc_waddr),
    .inc_wfield_o (inc_wfield),
    .inc_wdata_o  (inc_wdata)
  );

  rbcvr_inc_sram u_inc_sram (
    .clk_i    (clk_i),
    .we_i     (inc_we),
    .waddr_i  (inc_waddr),
    .wfield_i (inc_wfield),
    .wdata_i  (inc_wdata),
    .raddr_i  ({abank, inc_sel}),
    .inc_x_o  (inc_x),
    .inc_y_o  (inc_y),
    .inc_z_o  (inc_z),
    .inc_f_o  (inc_f),
    .inc_m_o  (inc_m)
  );

  rbcvr_ray_ctrl u_ray_ctrl (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .pending_i  (pending),
    .fetching_i (req_valid | outstanding | seq_busy),
    .busy_i     (busy),
    .res_free_i (~res_valid_o),
    .sh_id_i    (sh_id),
    .running_o  (running),
    .id_o       (id),
    .ending_o   (ending),
    .start_o    (start)
  );

  rbcvr_fit_addr_seq u_addr_seq (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .start_i        (start),
    .sh_x_i         (sh_x),
    .sh_y_i         (sh_y),
    .sh_z_i         (sh_z),
    .sh_f_i         (sh_f),
    .sh_n_i         (sh_n),
    .sh_octant_i    (sh_octant),
    .base_i         (base),
    .bx_i           (bx),
    .by_i           (by),
    .bz_i           (bz),
    .limit_i        (limit),
    .req_ready_i    (req_ready_i),
    .rsp_valid_i    (rsp_valid_i),
    .rsp_data_i     (rsp_data_i),
    .inc_sel_o      (inc_sel),
    .inc_rd_o       (inc_rd),
    .inc_x_i        (inc_x),
    .inc_y_i        (inc_y),
    .inc_z_i        (inc_z),
    .inc_f_i        (inc_f),
    .inc_m_i        (inc_m),
    .accept_o       (accept),
    .x0_o           (x0),
    .a_o            (off_a),
    .b_o            (off_b),
    .g_o            (off_g),
    .cue_o          (cue),
    .r_o            (r),
    .req_valid_o    (req_valid),
    .req_addr_o     (req_addr_o),
    .req_x_o        (req_x_o),
    .req_y_o        (req_y_o),
    .req_z_o        (req_z_o),
    .outstanding_o  (outstanding),
    .busy_o         (seq_busy),
    .err_protocol_o (err_protocol_o)
  );

  rbcvr_prom_if u_prom_if (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .load_i      (accept),
    .elem_d_i    (rsp_data_i[ElemD8Lo +: ElemDW]),
    .x0_i        (x0),
    .a_i         (off_a),
    .b_i         (off_b),
    .g_i         (off_g),
    .prom_addr_o (prom_addr_o)
  );

  rbcvr_fit_grey_proc #(.Stats(Stats)) u_grey_proc (
    .clk_i             (clk_i),
    .rst_ni            (rst_ni),
    .clear_i           (ending),
    .load_i            (accept),
    .elem_cu_i         (rsp_data_i[ElemCuLsb +: GreyW]),
    .elem_dc_i         (rsp_data_i[ElemDcLsb +: GreyW]),
    .elem_tag_i        (rsp_data_i[ElemTagLsb +: TagW]),
    .cue_i             (cue),
    .r_i               (r),
    .prop_i            (prop),
    .threshold_i       (threshold),
    .landing_i         (landing),
    .prom_data_i       (prom_data_i),
    .busy_o            (busy),
    .limit_o           (limit),
    .acc_o             (acc),
    .opaque_o          (opq),
    .landed_o          (landed),
    .count_o           (count),
    .err_mult_hazard_o (err_mult_hazard_o)
  );

  rbcvr_vu_result u_result (
    .clk_i        (clk_i),
    .rst_ni       (rst_ni),
    .load_i       (ending),
    .id_i         (id),
    .acc_i        (acc),
    .opaque_i     (opq),
    .landed_i     (landed),
    .count_i      (count),
    .res_ready_i  (res_ready_i),
    .res_free_o   (res_free),
    .res_valid_o  (res_valid_o),
    .res_id_o     (res_id_o),
    .res_acc_o    (res_acc_o),
    .res_opaque_o (res_opaque_o),
    .res_landed_o (res_landed_o),
    .res_count_o  (res_count_o)
  );

  assign shadow_free_o = ~pending;
  assign idle_o        = ~running;
  assign req_valid_o   = req_valid;
  assign rsp_ready_o   = 1'b1;
endmodule
/* verilator lint_on MULTITOP */
