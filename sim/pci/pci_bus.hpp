// pci_bus: resolves the shared PCI lines of one clock from every agent's
// outputs and output enables. Undriven control lines read high (the pull-ups
// of the central resource); undriven AD, C/BE# and PAR keep their last
// driven value (what a floating line would most likely still show, and a
// value nobody may rely on: the monitor flags sampling them). Two agents
// enabling one line in the same clock is contention: the line's driver
// becomes kSeveral and the conflict is recorded.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/pci/pci_signals.hpp"

namespace rbcvr::pci {

class Bus {
 public:
  struct Conflict {
    uint64_t clock = 0;
    Line line = kAd;
    int first = 0, second = 0;  // agent ids
  };

  // Agents are numbered in the order they are added; resolve() takes their
  // drives in that order.
  int add_agent(const std::string& name);
  int agents() const { return int(names_.size()); }
  const std::string& name(int agent) const { return names_.at(size_t(agent)); }

  // The bus of the next clock (clock() counts them from 0).
  Signals resolve(const std::vector<Drive>& drives);
  Signals resolve(const Drive* drives, size_t n);  // the same, from an array (no vector per clock)
  uint64_t clock() const { return clock_; }
  const std::vector<Conflict>& conflicts() const { return conflicts_; }

 private:
  std::vector<std::string> names_;
  std::vector<Conflict> conflicts_;
  uint64_t clock_ = 0;
  uint32_t ad_keep_ = 0;
  uint8_t cbe_keep_ = 0xF;
  bool par_keep_ = false;
};

}  // namespace rbcvr::pci
