// The shared PCI signals of one clock, as every bus-functional model here
// sees them (plain C++, no Verilator). Active-low lines keep their bus
// polarity: frame_n == false means FRAME# is asserted.
#pragma once
#include <bit>
#include <cstdint>

namespace rbcvr::pci {

// The shared (bused) lines. REQ#, GNT# and IDSEL are point to point and are
// not part of a Drive.
enum Line : int { kAd, kCbe, kPar, kFrame, kIrdy, kTrdy, kDevsel, kStop, kPerr, kLineCount };
const char* line_name(Line line);

inline constexpr uint16_t line_bit(Line line) { return uint16_t(1u << line); }

// One agent's outputs for one clock: a value and an output enable per line.
struct Drive {
  uint32_t ad = 0;
  uint8_t cbe = 0xF;
  bool par = false;
  bool frame_n = true, irdy_n = true, trdy_n = true, devsel_n = true, stop_n = true, perr_n = true;
  uint16_t oe = 0;  // line_bit(l): this agent drives line l
  bool drives(Line line) const { return (oe & line_bit(line)) != 0; }
};

inline constexpr int8_t kNobody = -1;   // no driver: pull-up (control lines) or keeper (AD, C/BE#, PAR)
inline constexpr int8_t kSeveral = -2;  // two or more drivers: contention

// The resolved bus of one clock, with who drove each line.
struct Signals {
  uint32_t ad = 0;
  uint8_t cbe = 0xF;
  bool par = false;
  bool frame_n = true, irdy_n = true, trdy_n = true, devsel_n = true, stop_n = true, perr_n = true;
  int8_t driver[kLineCount] = {kNobody, kNobody, kNobody, kNobody, kNobody,
                               kNobody, kNobody, kNobody, kNobody};
  bool driven(Line line) const { return driver[line] != kNobody; }
  bool bus_idle() const { return frame_n && irdy_n; }
};

// Bus commands (C/BE# of the address phase).
namespace cmd {
inline constexpr uint8_t kIoRead = 0x2, kIoWrite = 0x3;
inline constexpr uint8_t kMemRead = 0x6, kMemWrite = 0x7;
inline constexpr uint8_t kConfigRead = 0xA, kConfigWrite = 0xB;
inline constexpr uint8_t kMemReadMultiple = 0xC, kMemReadLine = 0xE, kMemWriteInvalidate = 0xF;
}  // namespace cmd
inline bool is_mem_read(uint8_t c) {
  return c == cmd::kMemRead || c == cmd::kMemReadMultiple || c == cmd::kMemReadLine;
}
inline bool is_write_command(uint8_t c) { return (c & 1u) != 0; }  // every write command is odd

// PAR: even parity over AD[31:0] and C/BE#[3:0] (the number of ones on the 37
// lines including PAR is even).
// Folded with XOR rather than std::popcount: without -mpopcnt that is a
// libgcc call, and every bus model takes a parity every clock (the same
// bit: the parity of the sum of two counts is the parity of the XOR).
inline bool parity(uint32_t ad, uint8_t cbe) {
  uint32_t x = ad ^ (cbe & 0xFu);
  x ^= x >> 16;
  x ^= x >> 8;
  x ^= x >> 4;
  x ^= x >> 2;
  x ^= x >> 1;
  return (x & 1u) != 0;
}

// The type-0 configuration address of `reg_word` (dword register number) on
// the device whose IDSEL is wired to AD[16 + device].
inline uint32_t config_address(int device, int function, int reg_word) {
  return (1u << (16 + device)) | (uint32_t(function & 7) << 8) | (uint32_t(reg_word & 63) << 2);
}

}  // namespace rbcvr::pci
