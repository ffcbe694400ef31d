// What a configuration of the sweep costs in hardware (`rbcvr plan`): the
// board's devices (CLBs and pins, from the area flow's figures), the weight
// PROM's bits, the cache's SRAM bits and the number of VUs. The area figures
// are the committed baseline (docs/area_baseline.json, what `rbcvr area`
// writes under "devices") or another run's JSON of the same shape.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "host_sw/study/sweep.hpp"

namespace rbcvr {

struct DeviceArea {
  std::string part;
  int clb = 0, io = 0;
};

// Devices by name ("pci", "cache", "vu0", "vu1", ...): {"devices": {NAME:
// {"clb", "io", "part"}}}. Throws naming the file and the field.
std::map<std::string, DeviceArea> read_area(const std::string& path);

// The capacity of a part the board uses (XC4013: 576 CLBs, 192 user I/O;
// XC3195A: 484 CLBs, 176 user I/O); 0 for a part not listed.
DeviceArea part_capacity(const std::string& part);

struct Hardware {
  struct Device {
    std::string name, part;
    int clb = 0, io = 0;
    int clb_capacity = 0, io_capacity = 0;  // of the part (0 = unknown)
  };
  std::vector<Device> devices;
  int clbs = 0;                 // over every device
  uint64_t prom_bits = 0;       // the weight PROM: 2^(3 b + 8) entries of w bits
  uint64_t sram_bits = 0;       // the cache's lines of 4 elements x 32 bits
  int vus = 1;
  bool fits = true;             // every device within its part
  std::vector<std::string> notes;  // what is estimated rather than synthesised, and why a device does not fit
};

// The hardware a point's configuration needs. The cache device's CLBs are
// the area flow's for its 384-line Manhattan cache, scaled by the tag RAM
// (22 bits a line in RAM32X1S: 22/32 CLB a line) for another line count; the
// other organisations were not synthesised and are charged the same (a note
// says so). Study-only PROM precisions give the PROM they model.
Hardware hardware_of(const SweepConfig& c, const std::map<std::string, DeviceArea>& area);

}  // namespace rbcvr
