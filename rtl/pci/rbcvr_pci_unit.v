// The PCI-Interface Unit (paper section 6.1): a combined master/target PCI
// interface. As target it holds the configuration header and the card's
// memory space (register windows onto the two VUs, their results, status,
// control, MDRP); as master it does the cache controller's line fills.
//
// Bus signals are split into _i (the resolved bus), _o and _oe_o (this unit's
// drive): the harness or the pad ring resolves the shared lines. Every _o and
// _oe_o comes straight from a register. docs/rtl_pci.md has the port list,
// the memory map and the bus cycles.
//
// Sub-modules: rbcvr_pci_target (target state machine, with its kept early and
// late stages), rbcvr_pci_config
// (configuration header), rbcvr_pci_regs (memory map, VU register port),
// rbcvr_pci_ray_map (compact ray window), rbcvr_pci_master (line fills),
// rbcvr_pci_parity (PAR, PERR#).
//
// RegInputs selects the timing:
//   0  the k+1 card (rbcvr_top): the target decodes the address from the
//      pins (medium DEVSEL#), a completed write reaches the registers in the
//      same clock, and res_word_i is the word at vu_res_sel_o in the same
//      clock (a multiplexer outside);
//   1  the board's XC3195A (rtl/board/rbcvr_pci_device.v): AD, C/BE#, IDSEL,
//      FRAME#, IRDY# and the status inputs pass the input flip-flops first,
//      so the decode and the register writes start a clock later (slow
//      DEVSEL#); res_word_i is the local data bus LD, on which the VU drives
//      the word a clock after vu_res_rd_o / vu_res_sel_o (wait states, never
//      a wrong word); fill_data_o comes a clock after fill_valid_o.
// StreamResults = 1 (with RegInputs = 1 only): a result read streams at one
// word a clock, vu_res_sel_o running ahead of the data phase
// (rbcvr_pci_target); configuration and register reads keep their wait
// states.
// Reactions to TRDY#, STOP#, DEVSEL#, GNT#, FRAME# and IRDY# within a data
// phase stay on the pins in both.
`include "rbcvr_card_defs.vh"

module rbcvr_pci_unit #(
  parameter [15:0] VendorId = `RBCVR_CARD_VENDOR_ID,
  parameter [15:0] DeviceId = `RBCVR_CARD_DEVICE_ID,
  parameter integer RegInputs = 0,
  parameter integer StreamResults = 0
) (
  input  wire        clk_i,               // PCI CLK
  input  wire        rst_ni,              // RST#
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
  // Line fills for the cache controller (master side).
  input  wire        fill_req_i,          // held high until fill_done_o or fill_err_o
  input  wire [31:0] fill_addr_i,         // byte address of the 16-byte cache block
  output wire        fill_valid_o,        // one word of the block
  output wire [1:0]  fill_idx_o,          // which of the four (address order)
  output wire [31:0] fill_data_o,
  output wire        fill_done_o,         // pulse with the fourth word
  output wire        fill_err_o,          // pulse: master or target abort, fill abandoned
  output wire        fill_perr_o,         // pulse: parity error in a word of the fill (may
                                          // come a clock after fill_done_o)
  // Register port to the two VUs and the cache (target side; LD on the board).
  output wire [1:0]  vu_wr_valid_o,       // one bit per VU (both for a broadcast write)
  output wire        cwr_valid_o,         // a control word for the cache: 2 CONTROL, 3 MDRP
  output wire [6:0]  vu_wr_addr_o,
  output wire [31:0] vu_wr_data_o,
  output wire        ld_oe_o,             // with vu_wr_valid_o or cwr_valid_o
  input  wire [1:0]  vu_shadow_free_i,
  input  wire [1:0]  vu_idle_i,
  // Results: each VU's result register, read as eight 32-bit words.
  input  wire [1:0]  vu_res_valid_i,
  output wire [1:0]  vu_res_rd_o,         // VU u's word at vu_res_sel_o is wanted on res_word_i
  output wire [2:0]  vu_res_sel_o,        // word index 0..7 (a register)
  input  wire [31:0] res_word_i,          // the same clock (RegInputs 0) or the next (1)
  output wire [1:0]  vu_res_pop_o,        // pulse: the host has read the result
  // Cache controller control and status.
  output wire [20:0] mdrp_o,              // {Mz[6:0], My[6:0], Mx[6:0]}
  output wire        cache_invalidate_o,  // pulse
  output wire        err_clear_o,         // pulse: CONTROL bit 1, clear the sticky error bits
  input  wire [7:0]  top_status_i,        // shown to the host in STATUS[31:24]
  input  wire        top_error_i,         // a card error outside the unit (interrupts, INTMASK bit 4)
  // INTA#: open drain, level; driven low while an enabled condition holds.
  output wire        inta_oe_o
);
  // ---- Configuration header -------------------------------------------------
  wire        mem_en, bm_en, per_en;
  wire [7:0]  lat_timer;
  wire [3:0]  sticky;
  wire [31:0] cfg_rd_data;
  wire        regs_clear;
  wire        int_pending, int_disable;
  wire        ev_master_abort, ev_target_abort, perr_det, perr_master;

  // ---- Input flip-flops (RegInputs = 1: the XC3195A's IOB registers) ------
  reg  [31:0] ad_r_q;
  reg  [3:0]  cbe_r_q;
  reg         frame_r_q, irdy_r_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ad_r_q    <= 32'd0;
      cbe_r_q   <= 4'hF;
      frame_r_q <= 1'b1;
      irdy_r_q  <= 1'b1;
    end else begin
      ad_r_q    <= ad_i;
      cbe_r_q   <= cbe_i;
      frame_r_q <= frame_n_i;
      irdy_r_q  <= irdy_n_i;
    end
  end
  localparam integer RegIn = RegInputs != 0 ? 1 : 0;

  // ---- The target's address decode --------------------------------------------
  // From the pins; with RegInputs registered at once (each term within two
  // LUT levels of its pins), so the target claims a clock later.
  localparam [3:0] CmdMemRead      = 4'b0110;
  localparam [3:0] CmdMemWrite     = 4'b0111;
  localparam [3:0] CmdCfgRead      = 4'b1010;
  localparam [3:0] CmdCfgWrite     = 4'b1011;
  localparam [3:0] CmdMemReadMult = 4'b1100;
  localparam [3:0] CmdMemReadLine = 4'b1110;
  localparam [3:0] CmdMemWriteInv = 4'b1111;
  wire [19:0] bar0;
  // An address phase: FRAME# asserted after a clock with the bus idle.
  wire ap_pin = !frame_n_i && frame_r_q && irdy_r_q;
  // Type 0 (AD[1:0] = 00), function 0 (AD[10:8]); the card has one function.
  wire cfg_pin = idsel_i && (cbe_i == CmdCfgRead || cbe_i == CmdCfgWrite) &&
                 ad_i[1:0] == 2'b00 && ad_i[10:8] == 3'b000;
  wire memcmd_pin = cbe_i == CmdMemRead || cbe_i == CmdMemWrite || cbe_i == CmdMemReadMult ||
                    cbe_i == CmdMemReadLine || cbe_i == CmdMemWriteInv;
  wire memhit_pin = memcmd_pin && ad_i[31:12] == bar0;
  // Registered in two halves of the BAR compare (two LUT levels each).
  wire [1:0] bar_pin = {memcmd_pin && ad_i[31:22] == bar0[19:10], ad_i[21:12] == bar0[9:0]};
  wire m_addr_phase;   // the unit's own master drives this address phase
  // Registered (RegInputs): the address phase unless it is the unit's own
  // fill, a configuration cycle for it, a memory command at BAR0.
  reg         ap_r_q, cfg_r_q;
  reg  [1:0]  bar_r_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ap_r_q     <= 1'b0;
      cfg_r_q    <= 1'b0;
      bar_r_q    <= 2'b00;
    end else begin
      ap_r_q     <= ap_pin && !m_addr_phase;
      cfg_r_q    <= cfg_pin;
      bar_r_q    <= bar_pin;
    end
  end
  wire        dec_ap    = RegIn != 0 ? ap_r_q : ap_pin;
  wire        dec_cfg   = RegIn != 0 ? cfg_r_q : cfg_pin;
  wire        dec_mem   = RegIn != 0 ? bar_r_q == 2'b11 : memhit_pin;
  // Every write command is odd, every read even.
  wire        dec_write = RegIn != 0 ? cbe_r_q[0] : cbe_i[0];
  wire [11:0] dec_ad    = RegIn != 0 ? ad_r_q[11:0] : ad_i[11:0];

  // ---- Target ---------------------------------------------------------------
  wire [31:0] t_ad;
  wire        t_ad_oe, t_ctl_oe, t_cfg, t_write;
  wire [9:0]  t_ptr;
  wire        t_wr, t_rd;
  wire [9:0]  t_wr_addr, t_rd_addr;
  wire [31:0] t_wr_data;
  wire [3:0]  t_wr_be;
  wire [31:0] regs_rd_data;
  wire        regs_last, regs_last_next, regs_chk_last, regs_retry, regs_wait, regs_res, regs_ld_busy;
  wire        m_own;
  // RegInputs: the read data of last clock's ptr, from the configuration
  // header and from the memory map (the result words come on res_word_i).
  reg  [31:0] rd_cfg_q, rd_regs_q;
  wire [31:0] local_rd = t_cfg ? cfg_rd_data : regs_rd_data;
  wire [31:0] t_rd_data = (!t_cfg && regs_res) ? res_word_i :
                          (RegIn != 0 ? (t_cfg ? rd_cfg_q : rd_regs_q) : local_rd);

  rbcvr_pci_target #(
    .RegInputs    (RegIn),
    .StreamResults(StreamResults != 0 ? 1 : 0)
  ) u_target (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .ad_i        (ad_i),
    .cbe_i       (cbe_i),
    .frame_n_i   (frame_n_i),
    .irdy_n_i    (irdy_n_i),
    .dec_addr_phase_i(dec_ap),
    .dec_cfg_i   (dec_cfg),
    .dec_mem_i   (dec_mem),
    .dec_write_i (dec_write),
    .dec_ad_i    (dec_ad),
    .ld_busy_i   (regs_ld_busy),
    .ad_o        (t_ad),
    .ad_oe_o     (t_ad_oe),
    .trdy_n_o    (trdy_n_o),
    .stop_n_o    (stop_n_o),
    .devsel_n_o  (devsel_n_o),
    .ctl_oe_o    (t_ctl_oe),
    .mem_en_i    (mem_en),
    // With RegInputs the own address phase is already out of dec_ap.
    .master_own_i(RegIn != 0 ? 1'b0 : m_own),
    .cfg_o       (t_cfg),
    .write_o     (t_write),
    .ptr_o       (t_ptr),
    .rd_data_i   (t_rd_data),
    // A configuration cycle is a single register: one data phase, never retried.
    .last_i      (t_cfg | regs_last),
    .last_next_i (t_cfg | regs_last_next),
    .chk_last_i  (dec_cfg | regs_chk_last),
    .retry_i     (!chk_cfg & regs_retry),
    .wait_i      (!t_cfg & regs_wait),
    .res_i       (regs_res),
    .res_rd_o    (vu_res_rd_o),
    .sel_o       (vu_res_sel_o),
    .wr_o        (t_wr),
    .wr_addr_o   (t_wr_addr),
    .wr_data_o   (t_wr_data),
    .wr_be_o     (t_wr_be),
    .rd_o        (t_rd),
    .rd_addr_o   (t_rd_addr)
  );
  assign trdy_oe_o = t_ctl_oe;
  assign stop_oe_o = t_ctl_oe;
  assign devsel_oe_o = t_ctl_oe;

  // Completed data phases as the registers see them: at once, or (RegInputs)
  // a clock later with the data from the input flip-flops.
  // The configuration registers a write can reach, one-hot {15 interrupt,
  // 4 BAR0, 3 latency timer / cache line size, 1 command / status}.
  localparam [5:0] CfgCmd = 6'd1, CfgMisc = 6'd3, CfgBar0 = 6'd4, CfgInt = 6'd15;
  function automatic [3:0] cfg_sel(input [5:0] num);
    cfg_sel = {num == CfgInt, num == CfgBar0, num == CfgMisc, num == CfgCmd};
  endfunction
  reg  [3:0] cfg_sel_r_q;
  reg        wr_r_q, rd_r_q, wr_cfg_r_q;
  reg [9:0]  wr_addr_r_q, rd_addr_r_q;
  // The compact ray window's register address of the completed write.
  wire [6:0] t_ray_addr;
  wire       t_ray_tail, t_ray_valid;
  reg  [6:0] ray_addr_r_q;
  reg        ray_tail_r_q, ray_valid_r_q;
  rbcvr_pci_ray_map u_ray_map (
    .off_i    (t_wr_addr[5:0]),
    .vu_addr_o(t_ray_addr),
    .tail_o   (t_ray_tail),
    .valid_o  (t_ray_valid)
  );
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_r_q      <= 1'b0;
      rd_r_q      <= 1'b0;
      wr_cfg_r_q  <= 1'b0;
      wr_addr_r_q <= 10'd0;
      rd_addr_r_q <= 10'd0;
      rd_cfg_q    <= 32'd0;
      rd_regs_q   <= 32'd0;
      cfg_sel_r_q   <= 4'h0;
      be_any_r_q    <= 1'b0;
      ray_addr_r_q  <= 7'd0;
      ray_tail_r_q  <= 1'b0;
      ray_valid_r_q <= 1'b0;
    end else begin
      wr_r_q      <= t_wr;
      rd_r_q      <= t_rd & !t_cfg;
      wr_cfg_r_q  <= t_cfg;
      wr_addr_r_q <= t_wr_addr;
      rd_addr_r_q <= t_rd_addr;
      rd_cfg_q    <= cfg_rd_data;
      rd_regs_q   <= regs_rd_data;
      cfg_sel_r_q   <= cfg_sel(t_wr_addr[5:0]);
      be_any_r_q    <= cbe_i != 4'hF;
      ray_addr_r_q  <= t_ray_addr;
      ray_tail_r_q  <= t_ray_tail;
      ray_valid_r_q <= t_ray_valid;
    end
  end
  wire        p_wr      = RegIn != 0 ? wr_r_q : t_wr;
  wire        p_cfg     = RegIn != 0 ? wr_cfg_r_q : t_cfg;
  wire [9:0]  p_wr_addr = RegIn != 0 ? wr_addr_r_q : t_wr_addr;
  wire [31:0] p_wr_data = RegIn != 0 ? ad_r_q : t_wr_data;
  wire [3:0]  p_wr_be   = RegIn != 0 ? ~cbe_r_q : t_wr_be;
  // A data phase with no byte enabled writes nothing (decoded at the pins).
  reg         be_any_r_q;
  wire        p_be_any  = RegIn != 0 ? be_any_r_q : t_wr_be != 4'h0;
  wire        p_rd      = RegIn != 0 ? rd_r_q : (t_rd & !t_cfg);
  wire [3:0]  p_cfg_sel = RegIn != 0 ? cfg_sel_r_q : cfg_sel(t_wr_addr[5:0]);
  wire [6:0]  p_ray_addr = RegIn != 0 ? ray_addr_r_q : t_ray_addr;
  wire        p_ray_tail = RegIn != 0 ? ray_tail_r_q : t_ray_tail;
  wire        p_ray_valid = RegIn != 0 ? ray_valid_r_q : t_ray_valid;
  // The first phase's Retry and window end: asked in the clock of the
  // claim with RegInputs (the target keeps the answers), else at ptr.
  // (For a configuration cycle the answers are not used, so the address
  // needs no configuration form here.)
  wire [9:0]  chk_addr  = RegIn != 0 ? dec_ad[11:2] : t_ptr;
  wire        chk_write = RegIn != 0 ? dec_write : t_write;
  wire        chk_cfg   = RegIn != 0 ? dec_cfg : t_cfg;
  wire [9:0]  p_rd_addr = RegIn != 0 ? rd_addr_r_q : t_rd_addr;

  rbcvr_pci_config #(
    .VendorId(VendorId),
    .DeviceId(DeviceId),
    .DevselTiming(RegIn != 0 ? 2'b10 : 2'b01)
  ) u_config (
    .clk_i            (clk_i),
    .rst_ni           (rst_ni),
    .wr_i             (p_wr & p_cfg),
    .wr_sel_i         (p_cfg_sel),
    .wr_data_i        (p_wr_data),
    .wr_be_i          (p_wr_be),
    .rd_num_i         (t_ptr[5:0]),
    .rd_data_o        (cfg_rd_data),
    .ev_master_abort_i(ev_master_abort),
    .ev_target_abort_i(ev_target_abort),
    .ev_master_perr_i (perr_master & per_en),
    .ev_perr_det_i    (perr_det),
    .clear_i          (regs_clear),
    .int_pending_i    (int_pending),
    .mem_en_o         (mem_en),
    .bm_en_o          (bm_en),
    .per_en_o         (per_en),
    .int_disable_o    (int_disable),
    .bar0_o           (bar0),
    .lat_timer_o      (lat_timer),
    .sticky_o         (sticky)
  );

  wire m_busy;
  rbcvr_pci_regs #(
    .RegInputs(RegIn)
  ) u_regs (
    .clk_i             (clk_i),
    .rst_ni            (rst_ni),
    .ptr_i             (t_ptr),
    .write_i           (t_write),
    .rd_data_o         (regs_rd_data),
    .last_o            (regs_last),
    .last_next_o       (regs_last_next),
    .chk_addr_i        (chk_addr),
    .chk_write_i       (chk_write),
    .retry_o           (regs_retry),
    .chk_last_o        (regs_chk_last),
    .wait_o            (regs_wait),
    .res_o             (regs_res),
    .ld_busy_o         (regs_ld_busy),
    .wr_i              (p_wr & !p_cfg & p_be_any),
    .wr_addr_i         (p_wr_addr),
    .wr_pre_addr_i     (t_wr_addr),
    .wr_data_i         (p_wr_data),
    .wr_be_i           (4'hF),  // the no-byte write is already out of wr_i
    .ray_addr_i        (p_ray_addr),
    .ray_tail_i        (p_ray_tail),
    .ray_valid_i       (p_ray_valid),
    .rd_i              (p_rd),
    .rd_addr_i         (p_rd_addr),
    .sticky_i          (sticky),
    .fill_busy_i       (m_busy),
    .top_status_i      (top_status_i),
    .top_error_i       (top_error_i),
    .clear_o           (regs_clear),
    .int_pending_o     (int_pending),
    .vu_wr_valid_o     (vu_wr_valid_o),
    .cwr_valid_o       (cwr_valid_o),
    .vu_wr_addr_o      (vu_wr_addr_o),
    .vu_wr_data_o      (vu_wr_data_o),
    .ld_oe_o           (ld_oe_o),
    .vu_shadow_free_i  (vu_shadow_free_i),
    .vu_idle_i         (vu_idle_i),
    .vu_res_valid_i    (vu_res_valid_i),
    .vu_res_pop_o      (vu_res_pop_o),
    .mdrp_o            (mdrp_o),
    .cache_invalidate_o(cache_invalidate_o)
  );
  // The same pulse clears the card's own sticky bits (cache fill errors).
  assign err_clear_o = regs_clear;
  // The condition is registered in the regs; the command register may mask it.
  assign inta_oe_o = int_pending & ~int_disable;

  // ---- Master ---------------------------------------------------------------
  wire [31:0] m_ad;
  wire        m_ad_oe, m_rx;
  rbcvr_pci_master #(
    .RegInputs(RegIn)
  ) u_master (
    .clk_i            (clk_i),
    .rst_ni           (rst_ni),
    .ad_i             (ad_i),
    .ad_r_i           (ad_r_q),
    .frame_n_i        (frame_n_i),
    .irdy_n_i         (irdy_n_i),
    .trdy_n_i         (trdy_n_i),
    .devsel_n_i       (devsel_n_i),
    .stop_n_i         (stop_n_i),
    .gnt_n_i          (gnt_n_i),
    .ad_o             (m_ad),
    .ad_oe_o          (m_ad_oe),
    .cbe_o            (cbe_o),
    .cbe_oe_o         (cbe_oe_o),
    .frame_n_o        (frame_n_o),
    .frame_oe_o       (frame_oe_o),
    .irdy_n_o         (irdy_n_o),
    .irdy_oe_o        (irdy_oe_o),
    .req_n_o          (req_n_o),
    .bm_en_i          (bm_en),
    .lat_timer_i      (lat_timer),
    .fill_req_i       (fill_req_i),
    .fill_addr_i      (fill_addr_i),
    .fill_valid_o     (fill_valid_o),
    .fill_idx_o       (fill_idx_o),
    .fill_data_o      (fill_data_o),
    .fill_done_o      (fill_done_o),
    .fill_err_o       (fill_err_o),
    .rx_xfer_o        (m_rx),
    .own_o            (m_own),
    .addr_phase_o     (m_addr_phase),
    .busy_o           (m_busy),
    .ev_master_abort_o(ev_master_abort),
    .ev_target_abort_o(ev_target_abort)
  );

  // Master and target never drive AD in the same clock (the target answers
  // only while the master is off the bus).
  assign ad_o = m_ad_oe ? m_ad : t_ad;
  assign ad_oe_o = m_ad_oe | t_ad_oe;

  // ---- Parity ---------------------------------------------------------------
  rbcvr_pci_parity u_parity (
    .clk_i        (clk_i),
    .rst_ni       (rst_ni),
    .ad_i         (ad_i),
    .cbe_i        (cbe_i),
    .par_i        (par_i),
    .ad_oe_i      (ad_oe_o),
    .rx_xfer_i    (m_rx | (t_wr & t_write)),
    .rx_master_i  (m_rx),
    .per_en_i     (per_en),
    .par_o        (par_o),
    .par_oe_o     (par_oe_o),
    .perr_n_o     (perr_n_o),
    .perr_oe_o    (perr_oe_o),
    .perr_det_o   (perr_det),
    .perr_master_o(perr_master)
  );
  assign fill_perr_o = perr_master;
endmodule
