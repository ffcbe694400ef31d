#include "sim/pci/pci_bus.hpp"

#include <bit>
#include <stdexcept>

namespace rbcvr::pci {

const char* line_name(Line line) {
  switch (line) {
    case kAd: return "AD";
    case kCbe: return "C/BE#";
    case kPar: return "PAR";
    case kFrame: return "FRAME#";
    case kIrdy: return "IRDY#";
    case kTrdy: return "TRDY#";
    case kDevsel: return "DEVSEL#";
    case kStop: return "STOP#";
    case kPerr: return "PERR#";
    default: return "?";
  }
}

int Bus::add_agent(const std::string& name) {
  names_.push_back(name);
  return int(names_.size()) - 1;
}

Signals Bus::resolve(const std::vector<Drive>& drives) { return resolve(drives.data(), drives.size()); }

Signals Bus::resolve(const Drive* drives, size_t n) {
  if (n != names_.size()) throw std::invalid_argument("pci::Bus: one drive per agent");
  Signals s;
  s.ad = ad_keep_;
  s.cbe = cbe_keep_;
  s.par = par_keep_;
  for (int a = 0; a < int(n); ++a) {
    const Drive& d = drives[size_t(a)];
    // Only the lines this agent enables, lowest first (the order the
    // conflicts are recorded in): most agents drive nothing most clocks.
    for (unsigned oe = d.oe & ((1u << kLineCount) - 1); oe != 0; oe &= oe - 1) {
      const int l = std::countr_zero(oe);
      const Line line = Line(l);
      int8_t& who = s.driver[l];
      if (who == kNobody) {
        who = int8_t(a);
      } else {
        if (who >= 0) conflicts_.push_back({clock_, line, who, a});
        who = kSeveral;
      }
      // With contention the value is whatever the last driver said; the
      // monitor reports the contention itself.
      switch (line) {
        case kAd: s.ad = d.ad; break;
        case kCbe: s.cbe = d.cbe; break;
        case kPar: s.par = d.par; break;
        case kFrame: s.frame_n = d.frame_n; break;
        case kIrdy: s.irdy_n = d.irdy_n; break;
        case kTrdy: s.trdy_n = d.trdy_n; break;
        case kDevsel: s.devsel_n = d.devsel_n; break;
        case kStop: s.stop_n = d.stop_n; break;
        case kPerr: s.perr_n = d.perr_n; break;
        default: break;
      }
    }
  }
  ad_keep_ = s.ad;
  cbe_keep_ = s.cbe;
  par_keep_ = s.par;
  ++clock_;
  return s;
}

}  // namespace rbcvr::pci
