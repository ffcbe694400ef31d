// The card's side of the bus as the host sees it: configuration header
// values and the BAR0 memory map of rtl/pci (rbcvr_pci_config.v,
// rbcvr_pci_regs.v, rbcvr_pci_ray_map.v; docs/rtl_pci.md). Plain constants,
// shared by the driver, the tests and the VU stand-in.
#pragma once
#include <cstdint>

namespace rbcvr::pci::card {

// ---- Configuration header (dword register numbers) ---------------------------
inline constexpr int kCfgId = 0, kCfgCommand = 1, kCfgClass = 2, kCfgMisc = 3, kCfgBar0 = 4;
inline constexpr int kCfgSubsystem = 11, kCfgInterrupt = 15;
inline constexpr uint16_t kVendorId = 0x5242, kDeviceId = 0x5643;
inline constexpr uint32_t kClassRevision = 0x0B400001;  // co-processor, revision 1
inline constexpr uint32_t kCmdMemory = 1u << 1, kCmdBusMaster = 1u << 2, kCmdParityResponse = 1u << 6;
inline constexpr uint32_t kCmdInterruptDisable = 1u << 10, kStInterrupt = 1u << (16 + 3);
inline constexpr uint32_t kInterruptPinInta = 1;  // register 15 byte 1
inline constexpr uint32_t kStDevselMedium = 1u << (16 + 9);
inline constexpr uint32_t kStMasterDataParity = 1u << (16 + 8), kStReceivedTargetAbort = 1u << (16 + 12);
inline constexpr uint32_t kStReceivedMasterAbort = 1u << (16 + 13), kStDetectedParity = 1u << (16 + 15);
inline constexpr uint32_t kBarBytes = 4096;

// ---- BAR0: eight regions of 128 words -------------------------------------------
inline constexpr uint32_t kRegionWords = 128;
enum Region : uint32_t { kControl = 0, kRaw0 = 1, kRaw1 = 2, kBroadcast = 3, kRay0 = 4, kRay1 = 5, kResult0 = 6, kResult1 = 7 };
inline constexpr uint32_t offset(Region r, uint32_t word = 0) { return (uint32_t(r) * kRegionWords + word) * 4; }
inline constexpr Region raw(int vu) { return vu ? kRaw1 : kRaw0; }
inline constexpr Region ray(int vu) { return vu ? kRay1 : kRay0; }
inline constexpr Region result(int vu) { return vu ? kResult1 : kResult0; }

// Control region words.
inline constexpr uint32_t kWordId = 0, kWordStatus = 1, kWordControl = 2, kWordMdrp = 3, kWordIntMask = 4;
inline constexpr uint32_t kIdWord = 0x52424301;  // "RBC", interface version 1
inline constexpr uint32_t kCtlInvalidate = 1u << 0, kCtlClearErrors = 1u << 1;
// INTMASK bits: the conditions that assert INTA# (level).
inline constexpr uint32_t int_result(int vu) { return 1u << vu; }
inline constexpr uint32_t int_shadow_free(int vu) { return 1u << (2 + vu); }
inline constexpr uint32_t kIntError = 1u << 4;
// STATUS bits.
inline constexpr uint32_t st_idle(int vu) { return 1u << vu; }
inline constexpr uint32_t st_shadow_free(int vu) { return 1u << (2 + vu); }
inline constexpr uint32_t st_result_valid(int vu) { return 1u << (4 + vu); }
inline constexpr uint32_t kStFillBusy = 1u << 6, kStPortOverrun = 1u << 7;
inline constexpr uint32_t kStTargetAbort = 1u << 8, kStMasterAbort = 1u << 9;
inline constexpr uint32_t kStMasterParity = 1u << 10, kStParity = 1u << 11;
inline constexpr int kStTopShift = 24;

// ---- The compact ray window ------------------------------------------------------
inline constexpr int kSkipEntries = 8;
inline constexpr uint32_t kRayWords = 44;                 // offsets 0..43, 43 is the packed last word
inline constexpr uint32_t ray_first_word(int rmax) { return 5u * uint32_t(kSkipEntries - 1 - rmax); }
inline constexpr uint32_t ray_words(int rmax) { return kRayWords - ray_first_word(rmax); }  // 5*rmax + 9

// ---- Results: eight words a VU; reading word 7 pops --------------------------------
inline constexpr uint32_t kResultWords = 8;

}  // namespace rbcvr::pci::card
