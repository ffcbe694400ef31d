// The card's side of the bus as the host sees it: configuration header
// values and the BAR0 memory map of rtl/pci (rbcvr_pci_config.v,
// rbcvr_pci_regs.v, rbcvr_pci_ray_map.v; docs/rtl_pci.md). Plain constants,
// shared by the driver, the tests and the VU stand-in.
//
// The values the hardware also has (IDs, regions, control words and bits,
// STATUS and INTMASK fields, window sizes) come from the one register map
// (rtl/regmap/rbcvr_regmap.json, generated into pci_card_regmap.hpp and the
// Verilog's rbcvr_card_pkg.vh); this file adds the host's helpers.
#pragma once
#include <cstdint>

#include "sim/pci/pci_card_regmap.hpp"

namespace rbcvr::pci::card {

// ---- Configuration header (dword register numbers) ---------------------------
inline constexpr int kCfgId = 0, kCfgCommand = 1, kCfgClass = 2, kCfgMisc = 3, kCfgBar0 = 4;
inline constexpr int kCfgSubsystem = 11, kCfgInterrupt = 15;
inline constexpr uint32_t kClassRevision = (kClassCode << 8) | kRevisionId;  // co-processor, revision 1
inline constexpr uint32_t kCmdMemory = 1u << 1, kCmdBusMaster = 1u << 2, kCmdParityResponse = 1u << 6;
inline constexpr uint32_t kCmdInterruptDisable = 1u << 10, kStInterrupt = 1u << (16 + 3);
inline constexpr uint32_t kInterruptPinInta = 1;  // register 15 byte 1
inline constexpr uint32_t kStDevselMedium = 1u << (16 + 9);
inline constexpr uint32_t kStMasterDataParity = 1u << (16 + 8), kStReceivedTargetAbort = 1u << (16 + 12);
inline constexpr uint32_t kStReceivedMasterAbort = 1u << (16 + 13), kStDetectedParity = 1u << (16 + 15);
inline constexpr uint32_t kBarBytes = 4096;

// ---- BAR0 ------------------------------------------------------------------------
inline constexpr uint32_t offset(Region r, uint32_t word = 0) { return (uint32_t(r) * kRegionWords + word) * 4; }
inline constexpr Region raw(int vu) { return vu ? kRaw1 : kRaw0; }
inline constexpr Region ray(int vu) { return vu ? kRay1 : kRay0; }
inline constexpr Region result(int vu) { return vu ? kResult1 : kResult0; }

// INTMASK bits: the conditions that assert INTA# (level).
inline constexpr uint32_t int_result(int vu) { return 1u << (kIntResultLsb + vu); }
inline constexpr uint32_t int_shadow_free(int vu) { return 1u << (kIntShadowFreeLsb + vu); }
inline constexpr uint32_t kIntError = 1u << kIntErrorLsb;
// STATUS bits.
inline constexpr uint32_t st_idle(int vu) { return 1u << (kStIdleLsb + vu); }
inline constexpr uint32_t st_shadow_free(int vu) { return 1u << (kStShadowFreeLsb + vu); }
inline constexpr uint32_t st_result_valid(int vu) { return 1u << (kStResultValidLsb + vu); }
inline constexpr uint32_t kStFillBusy = 1u << kStFillBusyLsb, kStPortOverrun = 1u << kStPortOverrunLsb;
inline constexpr uint32_t kStTargetAbort = 1u << kStTargetAbortLsb, kStMasterAbort = 1u << kStMasterAbortLsb;
inline constexpr uint32_t kStMasterParity = 1u << kStMasterParityLsb, kStParity = 1u << kStParityLsb;
inline constexpr int kStTopShift = kStTopLsb;

// ---- The compact ray window ------------------------------------------------------
inline constexpr int kSkipEntries = 8;
inline constexpr uint32_t ray_first_word(int rmax) { return 5u * uint32_t(kSkipEntries - 1 - rmax); }
inline constexpr uint32_t ray_words(int rmax) { return kRayWords - ray_first_word(rmax); }  // 5*rmax + 9

}  // namespace rbcvr::pci::card
