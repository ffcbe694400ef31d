// The functional cover modules (rtl/formal/rbcvr_*_cover.v) bound into the
// units they watch, in the coverage build only (RBCVR_COVER: sim/rtl's
// rbcvr_verilate() with RBCVR_COVERAGE). Each cover module's ports connect
// by name to the unit's signals, so no unit of rtl/ changes; a unit a model
// does not hold binds nothing. Synthesis and the lint gate see an empty
// module.
`default_nettype none
module rbcvr_cover_binds;
`ifdef RBCVR_COVER
  bind rbcvr_pci_target rbcvr_pci_target_cover u_cover (.*);
  bind rbcvr_pci_master rbcvr_pci_master_cover u_cover (.*);
  bind rbcvr_pci_parity rbcvr_pci_parity_cover u_cover (.*);
  bind rbcvr_board_cache_ctrl rbcvr_board_cache_ctrl_cover u_cover (.*);
  bind rbcvr_cache_ctrl rbcvr_cache_ctrl_cover u_cover (.*);
  bind rbcvr_fit_grey_proc rbcvr_fit_grey_proc_cover u_cover (.*);
  bind rbcvr_grey_proc rbcvr_grey_proc_cover u_cover (.*);
  bind rbcvr_fit_addr_seq rbcvr_fit_addr_seq_cover u_cover (.*);
  bind rbcvr_addr_seq rbcvr_addr_seq_cover u_cover (.*);
  bind rbcvr_vu_regs rbcvr_vu_regs_cover u_cover (.*);
`endif
endmodule
