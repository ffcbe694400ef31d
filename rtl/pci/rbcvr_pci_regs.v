// The card's memory space (BAR0, 4 KiB = 1024 words): register windows onto
// the two VUs' register ports, their result registers, status and control.
// Word address bits 9:7 select a 128-word region (docs/rtl_pci.md has the map):
//
//   0 control   word 0 ID, 1 STATUS, 2 CONTROL (write: bit 0 invalidates the
//               cache, bit 1 clears the sticky error bits), 3 MDRP {Mz,My,Mx},
//               4 INTMASK (RW): which conditions assert INTA# (below)
//   1 VU0 raw   word offset = VU register address (hls/vu.hpp map)
//   2 VU1 raw
//   3 both raw  broadcast: one write reaches both VUs (the per-frame registers)
//   4 VU0 ray   the compact ray window (rbcvr_pci_ray_map), START implied
//   5 VU1 ray
//   6 VU0 result  eight words, burst-readable; reading word 7 pops the result
//   7 VU1 result
//
// For the target it answers, for the word at ptr_i (the next data phase):
// the read data, whether the word (or the one after it) ends its window
// (disconnect with data), and whether a write must wait (the register port
// is busy with a tail); for the first data phase at chk_addr_i, whether it
// must be retried (a per-ray write while the VU's shadow registers are busy,
// a result read while no result is valid).
//
// INTA# (level, as PCI's interrupts are): asserted while a condition that
// INTMASK enables holds: [1:0] VU u's result is valid, [3:2] VU u's shadow set
// is free, [4] a card error (the configuration sticky bits or top_error_i).
// The host's driver keeps [3:2] set only while it has rays to send, so every
// interrupt asks for work it can do.
//
// The register port is the board's local data bus LD: a VU write is
// vu_wr_valid_o with vu_wr_addr_o and the word on vu_wr_data_o, and the
// control region's CONTROL and MDRP writes go out the same way with
// cwr_valid_o (the cache device keeps its own copy); ld_oe_o comes with
// either. The result words are not read here (rbcvr_pci_target asks for
// them with res_rd and the select).
//
// RegInputs = 1 (the board device): the status inputs pass an input
// flip-flop first, and the writes reach this module a clock after their data
// phase, so the guards after a START or a pop are a clock longer and a write
// waits for the ray tail one clock earlier.
`include "rbcvr_card_defs.vh"

module rbcvr_pci_regs #(
  parameter [31:0] IdWord = `RBCVR_CARD_ID_WORD,  // "RBC", interface version 1
  parameter integer RegInputs = 0
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  // The target's next data phase and the answers for it.
  input  wire [9:0]  ptr_i,
  input  wire        write_i,
  output reg  [31:0] rd_data_o,
  output wire        last_o,
  output wire        last_next_o,   // the word after ptr_i ends its window
  // Retry and window end for the first data phase at chk_addr_i (the target
  // asks at ptr_i, or with RegInputs a clock earlier at the claimed address).
  input  wire [9:0]  chk_addr_i,
  input  wire        chk_write_i,
  output wire        retry_o,
  output wire        chk_last_o,
  output wire        wait_o,
  output wire        res_o,         // ptr_i is in a result window
  output wire        ld_busy_o,     // the port still writes in the next clock (a ray tail)
  // Completed data phases.
  input  wire        wr_i,
  input  wire [9:0]  wr_addr_i,
  input  wire [9:0]  wr_pre_addr_i, // RegInputs: the address a clock before it reaches wr_addr_i
  input  wire [31:0] wr_data_i,
  input  wire [3:0]  wr_be_i,
  input  wire [6:0]  ray_addr_i,    // rbcvr_pci_ray_map of wr_addr_i
  input  wire        ray_tail_i,
  input  wire        ray_valid_i,
  input  wire        rd_i,
  input  wire [9:0]  rd_addr_i,
  // Status sources.
  input  wire [3:0]  sticky_i,
  input  wire        fill_busy_i,
  input  wire [7:0]  top_status_i,
  input  wire        top_error_i,   // the card's own error (a failed fill, a VU's flag)
  output wire        clear_o,
  output wire        int_pending_o, // registered: an enabled interrupt condition holds
  // The two VUs.
  output wire [1:0]  vu_wr_valid_o,
  output wire        cwr_valid_o,   // a control word (2 CONTROL, 3 MDRP) for the cache
  output wire [6:0]  vu_wr_addr_o,
  output wire [31:0] vu_wr_data_o,
  output wire        ld_oe_o,
  input  wire [1:0]  vu_shadow_free_i,
  input  wire [1:0]  vu_idle_i,
  input  wire [1:0]  vu_res_valid_i,
  output wire [1:0]  vu_res_pop_o,
  // Cache controller.
  output wire [20:0] mdrp_o,
  output wire        cache_invalidate_o
);
  `include "rbcvr_card_pkg.vh"
  localparam [1:0] TailCount = 2'd3, TailM0 = 2'd2, TailStart = 2'd1;

  // ---- Port state ----------------------------------------------------------
  reg  [1:0]  wv_q, wv_d;
  reg         cwr_q, cwr_d, ld_oe_q;
  reg  [6:0]  wa_q, wa_d;
  reg  [31:0] wd_q, wd_d;
  reg  [1:0]  tail_q, tail_d;      // tail writes still to come after this clock's
  reg         tail_vu_q, tail_vu_d;
  reg  [14:0] tail_cnt_word_q, tail_cnt_word_d;  // N | octant << 12 for register 13
  reg  [1:0]  start_g2_q, start_g3_q;  // START was on the port 1, 2 clocks ago
  reg  [1:0]  pop_q, pop_d, pop_g2_q, pop_g3_q;
  // The status inputs, through an input flip-flop on the board device.
  reg  [1:0]  free_r_q, idle_r_q, valid_r_q;
  reg  [7:0]  top_status_r_q;
  reg         top_error_r_q;
  wire [1:0]  free_in   = RegInputs != 0 ? free_r_q : vu_shadow_free_i;
  wire [1:0]  idle_in   = RegInputs != 0 ? idle_r_q : vu_idle_i;
  wire [1:0]  valid_in  = RegInputs != 0 ? valid_r_q : vu_res_valid_i;
  wire [7:0]  top_status_in = RegInputs != 0 ? top_status_r_q : top_status_i;
  wire        top_error_in  = RegInputs != 0 ? top_error_r_q : top_error_i;
  wire [1:0]  start_g3 = RegInputs != 0 ? start_g3_q : 2'b00;
  wire [1:0]  pop_g3 = RegInputs != 0 ? pop_g3_q : 2'b00;
  reg  [20:0] mdrp_q, mdrp_d;
  reg         inval_q, inval_d, clear_q, clear_d, overrun_q, overrun_d;
  reg  [IntMaskW-1:0] intmask_q, intmask_d;
  reg         int_q;

  // A VU's shadow registers count as busy from the START write until its
  // registered shadow_free output has had a clock to fall; a result counts as
  // gone from the pop until res_valid has had a clock to follow.
  wire [1:0] start_g1 = wv_q & {2{wa_q == VuRegStart}};
  wire [1:0] tail_for = {2{tail_q != 2'd0}} & {tail_vu_q, ~tail_vu_q};
  wire [1:0] busy_now = ~free_in | tail_for | start_g1 | start_g2_q | start_g3;
  wire [1:0] res_ok_now = valid_in & ~pop_q & ~pop_g2_q & ~pop_g3;
  // With RegInputs both are registered once more (a clock late): a START or
  // a pop ends a transaction at least three clocks before the next claim
  // asks, so the clock they miss is never asked about.
  reg  [1:0] busy_r_q, res_ok_r_q;
  wire [1:0] busy = RegInputs != 0 ? busy_r_q : busy_now;
  wire [1:0] res_ok = RegInputs != 0 ? res_ok_r_q : res_ok_now;

  // Whether the word `delta` after `addr` ends its window.
  function automatic win_last(input [9:0] addr, input [6:0] delta);
    reg [2:0] g;
    reg [6:0] o;
    begin
      g = addr[9:7];
      o = addr[6:0];
      win_last = o == WordLast - delta ||
                 ((g == RegionRaw0 || g == RegionRaw1 || g == RegionBroadcast) && o == VuRegFrameLast - delta) ||
                 ((g == RegionRay0 || g == RegionRay1) && o == RayLast - delta) ||
                 ((g == RegionResult0 || g == RegionResult1) && o == ResultLast - delta) ||
                 (g == RegionControl && o == WordIntMask - delta);
    end
  endfunction

  // ---- The next data phase: ptr_i ------------------------------------------
  wire [2:0] rg  = ptr_i[9:7];
  wire [6:0] off = ptr_i[6:0];
  wire is_res = rg == RegionResult0 || rg == RegionResult1;

  // ptr_i never runs past a window's last word (the target disconnects
  // there), so the word after it is in the same region.
  assign last_o = win_last(ptr_i, 7'd0);
  assign last_next_o = win_last(ptr_i, 7'd1);
  assign chk_last_o = win_last(chk_addr_i, 7'd0);

  wire [2:0] crg  = chk_addr_i[9:7];
  wire [6:0] coff = chk_addr_i[6:0];
  wire per_ray = coff > VuRegFrameLast;
  assign retry_o = chk_write_i ?
      ((crg == RegionRaw0 && per_ray && busy[0]) || (crg == RegionRaw1 && per_ray && busy[1]) ||
       (crg == RegionBroadcast && per_ray && busy != 2'b00) ||
       (crg == RegionRay0 && busy[0]) || (crg == RegionRay1 && busy[1])) :
      ((crg == RegionResult0 && coff <= ResultLast && !res_ok[0]) ||
       (crg == RegionResult1 && coff <= ResultLast && !res_ok[1]));
  // A write accepted now reaches the port in the next clock at the earliest
  // (in the one after with RegInputs); the tail is in the way only if it
  // still has a write for that clock.
  localparam [1:0] TailWait = RegInputs != 0 ? 2'd2 : 2'd1;
  assign wait_o = write_i && tail_q > TailWait;
  assign res_o = is_res;
  assign ld_busy_o = tail_q > 2'd1;

  wire [31:0] status = {top_status_in, 12'h000, sticky_i, overrun_q, fill_busy_i, res_ok, ~busy,
                        idle_in};
  always @* begin
    rd_data_o = 32'h0000_0000;
    case (rg)
      RegionControl: begin
        if (off == WordId) rd_data_o = IdWord;
        if (off == WordStatus) rd_data_o = status;
        if (off == WordMdrp) rd_data_o = {11'h000, mdrp_q};
        if (off == WordIntMask) rd_data_o = {{(32 - IntMaskW){1'b0}}, intmask_q};
      end
      default: rd_data_o = 32'h0000_0000;  // the result words come over LD
    endcase
  end

  // ---- Completed writes -> the register port --------------------------------
  // What a write at an address does, as flags: {ray VU[1:0] (offsets below
  // 64 of a ray window), raw VU[1:0], INTMASK, MDRP, CONTROL}. With
  // RegInputs they are decoded from wr_pre_addr_i a clock ahead.
  localparam integer KW = 7;
  localparam integer KControl = 0, KMdrp = 1, KIntmask = 2, KRaw = 3, KRay = 5;
  function automatic [KW-1:0] wr_kind(input [9:0] a);
    reg [2:0] g;
    reg [6:0] o;
    begin
      g = a[9:7];
      o = a[6:0];
      wr_kind = {g == RegionRay1 && !o[6], g == RegionRay0 && !o[6],
                 g == RegionRaw1 || g == RegionBroadcast, g == RegionRaw0 || g == RegionBroadcast,
                 g == RegionControl && o == WordIntMask, g == RegionControl && o == WordMdrp,
                 g == RegionControl && o == WordControl};
    end
  endfunction
  reg  [KW-1:0] kind_r_q;
  wire [KW-1:0] kind = RegInputs != 0 ? kind_r_q : wr_kind(wr_addr_i);
  wire [1:0] k_raw = kind[KRaw +: 2];
  wire [1:0] k_ray = kind[KRay +: 2] & {2{ray_valid_i}};
  wire [6:0] woff = wr_addr_i[6:0];
  wire [6:0] ray_addr = ray_addr_i;
  wire       ray_tail = ray_tail_i;
  wire wr_any = wr_i && wr_be_i != 4'h0;  // a data phase with no byte enabled is a no-op

  always @* begin
    wv_d = 2'b00;
    cwr_d = 1'b0;
    wa_d = wa_q;
    wd_d = wd_q;
    tail_d = tail_q;
    tail_vu_d = tail_vu_q;
    tail_cnt_word_d = tail_cnt_word_q;
    mdrp_d = mdrp_q;
    intmask_d = intmask_q;
    inval_d = 1'b0;
    clear_d = 1'b0;
    overrun_d = overrun_q & ~clear_q;
    if (tail_q != 2'd0) begin
      // The tail of a ray: N | octant, m[0] = 1, then START.
      wv_d = tail_vu_q ? 2'b10 : 2'b01;
      tail_d = tail_q - 2'd1;
      case (tail_q)
        TailCount: begin wa_d = VuRegCount; wd_d = {17'h00000, tail_cnt_word_q}; end
        TailM0:    begin wa_d = VuRegInc0M; wd_d = 32'd1; end
        TailStart: begin wa_d = VuRegStart; wd_d = 32'd1; end
        default:    begin wa_d = wa_q;      wd_d = wd_q; end
      endcase
      // The target waits while a tail runs, so a write here would be a bug.
      if (wr_any) overrun_d = 1'b1;
    end else if (wr_any) begin
      // The result windows are read-only.
      if (kind[KControl]) begin
        inval_d = wr_data_i[0];
        clear_d = wr_data_i[1];
      end
      if (kind[KMdrp]) mdrp_d = wr_data_i[20:0];
      if (kind[KControl] || kind[KMdrp]) begin
        cwr_d = 1'b1;
        wa_d = woff;
        wd_d = wr_data_i;
      end
      if (kind[KIntmask]) intmask_d = wr_data_i[IntMaskW-1:0];
      if (k_raw != 2'b00) begin
        wv_d = k_raw;
        wa_d = woff;
        wd_d = wr_data_i;
      end
      if (k_ray != 2'b00) begin
        wv_d = k_ray;
        wa_d = ray_addr;
        wd_d = ray_tail ? {16'h0000, wr_data_i[15:0]} : wr_data_i;
        if (ray_tail) begin
          tail_d = TailCount;
          tail_vu_d = k_ray[1];
          tail_cnt_word_d = {wr_data_i[30:28], wr_data_i[27:16]};
        end
      end
    end
  end

  // ---- Completed reads: reading a result's last word pops it ---------------
  wire [2:0] rrg = rd_addr_i[9:7];
  always @* begin
    pop_d = 2'b00;
    if (rd_i && rd_addr_i[6:0] == ResultLast) begin
      if (rrg == RegionResult0) pop_d[0] = 1'b1;
      if (rrg == RegionResult1) pop_d[1] = 1'b1;
    end
  end

  // ---- The interrupt condition ------------------------------------------------
  wire card_error = top_error_in | (|sticky_i);
  wire int_cond = |(intmask_q[1:0] & res_ok) | |(intmask_q[3:2] & ~busy) | (intmask_q[4] & card_error);

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wv_q <= 2'b00;
      cwr_q <= 1'b0;
      ld_oe_q <= 1'b0;
      start_g3_q <= 2'b00;
      pop_g3_q <= 2'b00;
      busy_r_q <= 2'b11;
      res_ok_r_q <= 2'b00;
      kind_r_q <= {KW{1'b0}};
      free_r_q <= 2'b00;
      idle_r_q <= 2'b00;
      valid_r_q <= 2'b00;
      top_status_r_q <= 8'h00;
      top_error_r_q <= 1'b0;
      wa_q <= 7'd0;
      wd_q <= 32'd0;
      tail_q <= 2'd0;
      tail_vu_q <= 1'b0;
      tail_cnt_word_q <= 15'd0;
      start_g2_q <= 2'b00;
      pop_q <= 2'b00;
      pop_g2_q <= 2'b00;
      mdrp_q <= 21'd0;
      intmask_q <= {IntMaskW{1'b0}};
      int_q <= 1'b0;
      inval_q <= 1'b0;
      clear_q <= 1'b0;
      overrun_q <= 1'b0;
    end else begin
      wv_q <= wv_d;
      cwr_q <= cwr_d;
      ld_oe_q <= wv_d != 2'b00 || cwr_d;
      start_g3_q <= start_g2_q;
      pop_g3_q <= pop_g2_q;
      busy_r_q <= busy_now;
      res_ok_r_q <= res_ok_now;
      kind_r_q <= wr_kind(wr_pre_addr_i);
      free_r_q <= vu_shadow_free_i;
      idle_r_q <= vu_idle_i;
      valid_r_q <= vu_res_valid_i;
      top_status_r_q <= top_status_i;
      top_error_r_q <= top_error_i;
      wa_q <= wa_d;
      wd_q <= wd_d;
      tail_q <= tail_d;
      tail_vu_q <= tail_vu_d;
      tail_cnt_word_q <= tail_cnt_word_d;
      start_g2_q <= start_g1;
      pop_q <= pop_d;
      pop_g2_q <= pop_q;
      mdrp_q <= mdrp_d;
      intmask_q <= intmask_d;
      int_q <= int_cond;
      inval_q <= inval_d;
      clear_q <= clear_d;
      overrun_q <= overrun_d;
    end
  end

  assign vu_wr_valid_o = wv_q;
  assign cwr_valid_o = cwr_q;
  assign ld_oe_o = ld_oe_q;
  assign vu_wr_addr_o = wa_q;
  assign vu_wr_data_o = wd_q;
  assign vu_res_pop_o = pop_q;
  assign mdrp_o = mdrp_q;
  assign cache_invalidate_o = inval_q;
  assign clear_o = clear_q;
  assign int_pending_o = int_q;
endmodule
