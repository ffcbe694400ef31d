// The PCI target: claims configuration cycles (IDSEL, type 0, function 0)
// and memory cycles at BAR0, with medium DEVSEL# (asserted in the second
// clock after the address phase), zero-wait-state bursts in linear order,
// Retry, disconnect with data at window ends, and reads without wait states
// (the data of the next phase is fetched one clock ahead at ptr_o).
//
// RegInputs = 1 (the board's XC3195A, docs/rtl_pci.md "The PCI device"):
// the address decode (dec_*_i) comes from the input flip-flops, a clock
// after the address phase, so DEVSEL# comes a clock later (slow, A+3); the
// first phase's Retry and window end are asked in the claim clock and kept;
// read data (rd_data_i) arrives one clock after its address is on ptr_o, so
// a read phase is presented only once the data for ptr_o has had a clock to
// come (rdv_q), which costs a wait state after each read phase that completes
// without one. Result words come from a VU over LD, asked for with res_rd_o.
//
// StreamResults = 1 (with RegInputs = 1): a result read streams at one data
// phase a clock. The select sel_o runs ahead of ptr_o by rdv_q (sel_o = ptr_o
// + 1 while the word on LD is the one at ptr_o), so the word after the one
// presented is on LD when its phase comes: two words ahead of the one on AD.
// A master wait state leaves that word unused; the select then steps back to
// ptr_o (the VU drives it again a clock later) instead of keeping it in a
// buffer, so a word is never lost or taken twice, and the phase after a
// master wait state may wait a clock for its word. Configuration and
// register reads keep their wait state after each phase.
//
// Clock by clock (A = address phase):
//   A     FRAME# asserted, address and command on the bus
//   A+1   address latched at the edge ending A; nothing driven (turnaround)
//   A+2   DEVSEL# asserted with TRDY# (data) or STOP# (Retry); read data on AD
//   ...   one data phase a clock while IRDY# is asserted
//   L     the final data phase (FRAME# deasserted, IRDY# and TRDY#/STOP#)
//   L+1   DEVSEL#, TRDY#, STOP# driven high (sustained tri-state)
//   L+2   released
// keep_hierarchy: the area flow maps this module as a netlist of its own, so
// that IRDY# and FRAME# meet only its depth (three LUT levels)
// before its registers, however the rest of the device maps (docs/rtl_pci.md).
(* keep_hierarchy *)
module rbcvr_pci_target #(
  parameter integer RegInputs = 0,
  parameter integer StreamResults = 0
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  input  wire [31:0] ad_i,
  input  wire [3:0]  cbe_i,
  input  wire        frame_n_i,
  input  wire        irdy_n_i,
  // The address decode (rbcvr_pci_unit: from the pins, or from the input
  // flip-flops a clock later): an address phase, a type-0 configuration
  // cycle of function 0, a memory command at BAR0, its direction and AD[11:0].
  input  wire        dec_addr_phase_i,
  input  wire        dec_cfg_i,
  input  wire        dec_mem_i,
  input  wire        dec_write_i,
  input  wire [11:0] dec_ad_i,
  input  wire        ld_busy_i,     // the register port still writes in the next clock
  output wire [31:0] ad_o,
  output wire        ad_oe_o,
  output wire        trdy_n_o,
  output wire        stop_n_o,
  output wire        devsel_n_o,
  output wire        ctl_oe_o,      // TRDY#, STOP#, DEVSEL# are driven together
  input  wire        mem_en_i,
  input  wire        master_own_i,  // the unit's own master is on the bus
  // The next data phase and the answers of the register file for it.
  output wire        cfg_o,         // this transaction is a configuration cycle
  output wire        write_o,
  output wire [9:0]  ptr_o,
  input  wire [31:0] rd_data_i,
  input  wire        last_i,        // the word at ptr_o ends its window
  input  wire        last_next_i,   // ... the word after it does
  input  wire        chk_last_i,    // ... the word at dec_ad_i does
  input  wire        retry_i,       // the first phase is retried (RegInputs: asked at the claim)
  input  wire        wait_i,
  input  wire        res_i,         // ptr_o is in a result window
  output wire [1:0]  res_rd_o,      // VU u drives the result word at sel_o in the next clock
  output wire [2:0]  sel_o,         // the result word asked for: ptr_o[2:0], or (StreamResults) ahead
  // Completed data phases (combinational: the edge ending this clock takes them).
  output wire        wr_o,
  output wire [9:0]  wr_addr_o,
  output wire [31:0] wr_data_o,
  output wire [3:0]  wr_be_o,
  output wire        rd_o,
  output wire [9:0]  rd_addr_o
);
  // One-hot state; each control register has its own equation, so that
  // IRDY# and FRAME# meet few LUT levels before a register (docs/rtl_pci.md).
  reg        s_idle_q, s_dec_q, s_data_q, s_turn_q;
  reg        cfg_q, write_q, linear_q;
  reg [9:0]  addr_q;                     // word address of the current data phase
  reg [9:0]  ptr_q;                      // word address of the next TRDY# presented
  reg        devsel_q, trdy_q, stop_q, drv_q;  // asserted = 1
  reg        first_q;                    // TRDY# waits for the phase's data (or the port)
  reg        ad_oe_q;
  reg [31:0] ad_q;
  reg [1:0]  res_rd_q;
  reg        rdv_q;                      // rd_data_i is the data at ptr_o
  reg        retry_q, last_q;            // RegInputs: retry_i at the claim, last_i kept
  // StreamResults: the result word asked for (ptr_q + rdv_q in a result
  // read), and whether this transaction is a result read.
  reg  [2:0] sel_q;
  reg        strm_q;

  localparam [1:0] ResRegions = 2'b11;  // word address bits 9:8: regions 6, 7 (results)
  localparam integer Stream = (StreamResults != 0 && RegInputs != 0) ? 1 : 0;

  wire hit_mem = mem_en_i && dec_mem_i && !master_own_i;
  wire claim = s_idle_q && dec_addr_phase_i && (dec_cfg_i || hit_mem);
  // A result read: the VU drives its word on LD a clock after res_rd, so
  // res_rd waits while the register port would still drive LD then.
  wire ld_ok = RegInputs == 0 || !ld_busy_i;
  wire [1:0] res_claim = {dec_ad_i[9], !dec_ad_i[9]} &
                         {2{hit_mem && !dec_write_i && dec_ad_i[11:10] == ResRegions}};
  wire [1:0] res_cont = {addr_q[7], !addr_q[7]} &
                        {2{!cfg_q && !write_q && addr_q[9:8] == ResRegions}};
  wire [1:0] res_rd_d = ((claim ? res_claim : 2'b00) | ((s_dec_q || s_data_q) ? res_cont : 2'b00)) &
                        {2{ld_ok}};
  // Data for the next phase: with RegInputs = 0 it is always there.
  wire rd_valid = RegInputs == 0 || rdv_q;
  wire can_present = write_q ? !wait_i : rd_valid;
  wire retry = RegInputs != 0 ? retry_q : retry_i;
  wire last = RegInputs != 0 ? last_q : last_i;

  wire irdy = !irdy_n_i;
  wire xfer = s_data_q && irdy && trdy_q;
  // Disconnect with the data of a phase that ends a window, or after the first
  // phase of a burst in an order the target does not support; only while the
  // master still asks for more (FRAME# asserted).
  wire disconnect = (last || !linear_q) && !frame_n_i;
  // The phase completed and the master wants another one (TRDY# is only
  // asserted in a data phase that does not wait).
  wire next_phase = trdy_q && !stop_q && irdy && !frame_n_i;
  // A data phase is presented (TRDY#, the read data, ptr moves on): the first
  // one, one after a wait state, or the next right after a completed one.
  wire pres_first = (s_dec_q && !retry) || (s_data_q && first_q);
  wire present = (pres_first || next_phase) && can_present;
  // The final data phase completed (or the master left without completing
  // it, which is not legal PCI): drive high for a clock, then release.
  wire to_turn = s_data_q && !first_q && frame_n_i && (irdy_n_i || trdy_q || stop_q);
  // ptr_mv = s_idle_q || present and rdv_q's next value, split at IRDY# and
  // FRAME# (next_phase is trdy_q && !stop_q with both pins asserted), so that
  // the pins meet few LUTs before the pointer's, last_q's and rdv_q's
  // flip-flops (rbcvr_pci_target_early, rbcvr_pci_target_late).
  // The data at ptr_o arrives a clock after ptr_o (and a result word only if
  // res_rd asked for it).
  wire rdv_keep = !res_i || cfg_q || res_rd_q != 2'b00;
  // rdv_q's next value is rdv_mv if the pointer moves (or the target is
  // idle), else rdv_st. Without streaming the word at ptr_o is there a clock
  // after ptr_o settles. Streaming a result read (strm_q), the word on LD is
  // the one at sel_q, and sel_q = ptr_q + rdv_q: the pointer moves only with
  // rdv_q (the word is presented), and sel_q's word, the next one, is then
  // there; if it stays, the word at ptr_q comes next clock unless it was
  // there already (a master wait state: sel_q steps back to ptr_q). Either
  // way res_rd must have asked for it.
  wire res_any = res_rd_q != 2'b00;
  wire strm_on = Stream != 0 && strm_q && !s_idle_q;
  wire rdv_mv = strm_on && res_any;
  wire rdv_st = Stream != 0 ? (!strm_q || res_any) && !(strm_on && rdv_q) : rdv_keep;
  // The select's next value, the next ptr_q plus the next rdv_q, counted
  // from sel_q = ptr_q + rdv_q: sel_mv if the pointer moves (the decode while
  // idle), else sel_st (back by one after a word that was there and was not
  // taken). Outside result reads it is not used.
  wire [2:0] sel_mv = s_idle_q ? dec_ad_i[4:2] : sel_q + {2'b00, res_any};
  wire [2:0] sel_st = rdv_q ? sel_q - 3'd1 : sel_q + {2'b00, res_any};
  wire cp_idle, pf_wait, pf_next, ptr_mv, rdv_d;
  rbcvr_pci_target_early u_early (
    .s_idle_i  (s_idle_q),
    .s_dec_i   (s_dec_q),
    .s_data_i  (s_data_q),
    .retry_i   (retry),
    .first_i   (first_q),
    .write_i   (write_q),
    .wait_i    (wait_i),
    .rd_valid_i(rd_valid),
    .trdy_i    (trdy_q),
    .stop_i    (stop_q),
    .cp_idle_o (cp_idle),
    .pf_wait_o (pf_wait),
    .pf_next_o (pf_next)
  );
  rbcvr_pci_target_late u_late (
    .irdy_n_i  (irdy_n_i),
    .frame_n_i (frame_n_i),
    .cp_idle_i (cp_idle),
    .pf_wait_i (pf_wait),
    .pf_next_i (pf_next),
    .rdv_mv_i  (rdv_mv),
    .rdv_st_i  (rdv_st),
    .ptr_mv_o  (ptr_mv),
    .rdv_d_o   (rdv_d)
  );
  // The select's last stage: one LUT after the late stage's ptr_mv.
  wire [2:0] sel_d;
  generate
    if (Stream != 0) begin : g_sel
      rbcvr_pci_target_sel u_sel (
        .ptr_mv_i(ptr_mv),
        .sel_mv_i(sel_mv),
        .sel_st_i(sel_st),
        .sel_d_o (sel_d)
      );
    end else begin : g_no_sel
      assign sel_d = ptr_mv ? sel_mv : sel_st;  // unused: sel_o is ptr_o[2:0]
    end
  endgenerate

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s_idle_q <= 1'b1;
      s_dec_q <= 1'b0;
      s_data_q <= 1'b0;
      s_turn_q <= 1'b0;
      cfg_q <= 1'b0;
      write_q <= 1'b0;
      linear_q <= 1'b1;
      addr_q <= 10'd0;
      ptr_q <= 10'd0;
      devsel_q <= 1'b0;
      trdy_q <= 1'b0;
      stop_q <= 1'b0;
      drv_q <= 1'b0;
      first_q <= 1'b0;
      ad_oe_q <= 1'b0;
      ad_q <= 32'd0;
      res_rd_q <= 2'b00;
      rdv_q <= 1'b0;
      retry_q <= 1'b0;
      last_q <= 1'b0;
      sel_q <= 3'd0;
      strm_q <= 1'b0;
    end else begin
      s_idle_q <= (s_idle_q && !claim) || s_turn_q;
      s_dec_q <= claim;
      s_data_q <= s_dec_q || (s_data_q && !to_turn);
      s_turn_q <= to_turn;
      // The address and kind follow the decode every clock while idle
      // (nothing reads them then), so only the state waits for a claim.
      if (s_idle_q) begin
        cfg_q <= dec_cfg_i;
        write_q <= dec_write_i;
        linear_q <= dec_cfg_i || dec_ad_i[1:0] == 2'b00;
      end
      if (s_idle_q) addr_q <= dec_cfg_i ? {4'h0, dec_ad_i[7:2]} : dec_ad_i[11:2];
      else if (next_phase) addr_q <= addr_q + 10'd1;
      // ptr_mv is s_idle_q || present: the enable comes from the late stage.
      if (ptr_mv) ptr_q <= s_idle_q ? (dec_cfg_i ? {4'h0, dec_ad_i[7:2]} : dec_ad_i[11:2]) : ptr_q + 10'd1;
      if (present) ad_q <= rd_data_i;
      devsel_q <= s_dec_q || (devsel_q && !to_turn);
      drv_q <= s_dec_q || (drv_q && !s_turn_q);
      ad_oe_q <= (s_dec_q && !write_q) || (ad_oe_q && !to_turn);
      trdy_q <= present || (s_data_q && !first_q && trdy_q && irdy_n_i && !frame_n_i);
      // Retry, a disconnect with data, or held until the master ends.
      stop_q <= (s_dec_q && retry) || (present && disconnect) || (s_data_q && stop_q && !frame_n_i);
      // A wait state: no data for the phase yet (or the port is busy).
      first_q <= !can_present && (pres_first || next_phase);
      // Held through the final phase; the VU may drive LD in the turnaround.
      res_rd_q <= res_rd_d;
      if (s_idle_q) strm_q <= !dec_cfg_i && !dec_write_i && dec_ad_i[11:10] == ResRegions;
      sel_q <= sel_d;
      rdv_q <= rdv_d;  // ptr_mv ? rdv_mv : rdv_st
      retry_q <= retry_i;
      if (ptr_mv) last_q <= s_idle_q ? chk_last_i : last_next_i;
    end
  end

  assign ad_o = ad_q;
  assign ad_oe_o = ad_oe_q;
  assign trdy_n_o = !trdy_q;
  assign stop_n_o = !stop_q;
  assign devsel_n_o = !devsel_q;
  assign ctl_oe_o = drv_q;
  assign cfg_o = cfg_q;
  assign write_o = write_q;
  assign ptr_o = ptr_q;
  assign wr_o = xfer && write_q;
  assign wr_addr_o = addr_q;
  assign wr_data_o = ad_i;
  assign wr_be_o = ~cbe_i;
  assign rd_o = xfer && !write_q;
  assign rd_addr_o = addr_q;
  assign res_rd_o = res_rd_q;
  assign sel_o = Stream != 0 ? sel_q : ptr_q[2:0];
endmodule
