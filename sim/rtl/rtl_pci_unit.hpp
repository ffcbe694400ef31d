// The Verilog PCI interface unit (rtl/pci, module rbcvr_pci_unit) under
// Verilator. pImpl: no Verilator header leaks out of this file. The bus side
// speaks the plain-C++ types of sim/pci (a pci::Drive out, the resolved
// pci::Signals in), so the unit sits on a pci::Bus next to the BFMs.
//
// Clocking: out() is the registered outputs of the current clock (every
// output of the unit comes from a register, vu_res_sel included); tick(in)
// applies this clock's inputs and makes the rising edge. vu_res_word is the
// one input that answers an output of the same clock: build it from
// out().vu_res_sel before calling tick() (the wrapper passes the word of the
// VU that out().vu_res_rd names, as rbcvr_top's multiplexer does).
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "sim/pci/pci_signals.hpp"

namespace rbcvr::sim {

struct PciUnitIn {
  pci::Signals bus;           // the resolved shared lines of this clock
  bool idsel = false;
  bool gnt_n = true;
  bool fill_req = false;
  uint32_t fill_addr = 0;
  uint8_t vu_shadow_free = 3;  // bit per VU
  uint8_t vu_idle = 3;
  uint8_t vu_res_valid = 0;
  uint64_t vu_res_word = 0;    // {VU1 word, VU0 word} at out().vu_res_sel
  uint8_t top_status = 0;
  bool top_error = false;      // a card error outside the unit (INTMASK bit 4)
};

struct PciUnitOut {
  pci::Drive bus;
  bool req_n = true;
  bool fill_valid = false, fill_done = false, fill_err = false, fill_perr = false;
  uint8_t fill_idx = 0;
  uint32_t fill_data = 0;
  uint8_t vu_wr_valid = 0;  // bit per VU
  bool cwr_valid = false;   // a control word (CONTROL, MDRP) for the cache at vu_wr_addr
  bool ld_oe = false;       // the unit drives vu_wr_data (LD on the board)
  uint8_t vu_res_rd = 0;    // bit per VU: its word at vu_res_sel is taken
  uint8_t vu_wr_addr = 0;
  uint32_t vu_wr_data = 0;
  uint8_t vu_res_sel = 0;
  uint8_t vu_res_pop = 0;
  uint32_t mdrp = 0;
  bool cache_invalidate = false;
  bool err_clear = false;  // CONTROL bit 1: the card's sticky error bits clear
  bool inta = false;       // INTA# driven low
};

class RtlPciUnit {
 public:
  struct Options {
    // Non-zero: every register starts from Verilator's randReset(2) with this
    // seed (reset bugs show); 0: they start at 0.
    uint32_t seed = 0;
    std::string trace_path;  // FST trace of every signal ("" = none)
    bool reset = true;       // reset in the constructor
  };

  RtlPciUnit();
  explicit RtlPciUnit(const Options& opt);
  ~RtlPciUnit();
  RtlPciUnit(RtlPciUnit&&) noexcept;
  RtlPciUnit& operator=(RtlPciUnit&&) noexcept;

  // RST# asserted across two edges with the bus idle, then released.
  void reset();
  PciUnitOut out() const;
  void tick(const PciUnitIn& in);
  uint64_t edges() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The board's PCI device (rtl/board/rbcvr_pci_device.v: the unit with
// RegInputs = 1, ports = the XC3195A's pins, docs/board.md) under Verilator.
// Its neighbours are the caller's: `ld` is the resolved local data bus of this
// clock (what a VU device drives there; the device's own drive is out().ld
// with out().ld_oe), and the cache device's side of the fill interface.
struct PciDeviceIn {
  pci::Signals bus;
  bool idsel = false;
  bool gnt_n = true;
  uint32_t ld = 0;              // LD as the VU devices drive it in this clock
  uint8_t res_valid = 0;        // bit per VU
  uint8_t shadow_free = 3;
  uint8_t idle = 3;
  bool vu_err = false;
  bool fill_req = false;
  uint32_t fill_addr = 0;       // byte address of the line (bits 31:4 reach the pins)
  uint8_t cache_status = 0;     // {parity error, fill error, valid sweep}
};

struct PciDeviceOut {
  pci::Drive bus;
  bool req_n = true;
  bool inta = false;
  uint32_t ld = 0;
  bool ld_oe = false;
  uint8_t wr_valid = 0;         // bit per VU
  bool cwr_valid = false;
  uint8_t wr_addr = 0;
  uint8_t res_rd = 0, res_sel = 0, res_pop = 0;
  uint32_t cd = 0;
  bool cd_oe = false;
  bool fill_valid = false, fill_done = false, fill_err = false, fill_perr = false;
  uint8_t fill_idx = 0;
};

class RtlPciDevice {
 public:
  using Options = RtlPciUnit::Options;

  RtlPciDevice();
  explicit RtlPciDevice(const Options& opt);
  ~RtlPciDevice();
  RtlPciDevice(RtlPciDevice&&) noexcept;
  RtlPciDevice& operator=(RtlPciDevice&&) noexcept;

  void reset();
  PciDeviceOut out() const;
  void tick(const PciDeviceIn& in);
  uint64_t edges() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbcvr::sim
