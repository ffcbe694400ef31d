#include "sim/pci/pci_monitor.hpp"

#include <cstdio>
#include <cstring>
#include <sstream>

namespace rbcvr::pci {

namespace {

constexpr int kDevselLast = 4;  // DEVSEL# no later than 4 clocks after the address phase
constexpr uint32_t kBlockBytes = 16;

bool asserted(const Signals& s, Line l) {
  switch (l) {
    case kFrame: return !s.frame_n;
    case kIrdy: return !s.irdy_n;
    case kTrdy: return !s.trdy_n;
    case kDevsel: return !s.devsel_n;
    case kStop: return !s.stop_n;
    case kPerr: return !s.perr_n;
    default: return false;
  }
}

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

}  // namespace

const char* Monitor::rule_name(Rule r) {
  switch (r) {
    case Rule::kContention: return "contention";
    case Rule::kTurnaround: return "turnaround";
    case Rule::kReleasedAsserted: return "sts-released-asserted";
    case Rule::kGrantMultiple: return "gnt-multiple";
    case Rule::kNoGrant: return "frame-without-gnt";
    case Rule::kFastBackToBack: return "fast-back-to-back";
    case Rule::kAddressUndriven: return "address-undriven";
    case Rule::kFrameWithoutIrdy: return "frame-deasserted-without-irdy";
    case Rule::kIrdyRemoved: return "irdy-removed";
    case Rule::kFrameChanged: return "frame-changed-in-phase";
    case Rule::kCbeUnstable: return "cbe-unstable";
    case Rule::kFrameAfterStop: return "frame-after-stop";
    case Rule::kMasterLatency: return "master-latency";
    case Rule::kMasterAbortEarly: return "master-abort-early";
    case Rule::kMasterAbortLate: return "master-abort-late";
    case Rule::kTrdyWithoutDevsel: return "trdy-without-devsel";
    case Rule::kStopWithoutDevsel: return "stop-without-devsel";
    case Rule::kTargetChanged: return "target-changed-in-phase";
    case Rule::kAdUnstable: return "ad-unstable";
    case Rule::kStopReleased: return "stop-released-early";
    case Rule::kDevselLate: return "devsel-late";
    case Rule::kInitialLatency: return "initial-latency";
    case Rule::kSubsequentLatency: return "subsequent-latency";
    case Rule::kParity: return "parity";
    case Rule::kBurstLength: return "fill-burst-length";
    case Rule::kFillData: return "fill-data";
    case Rule::kFillRepeated: return "fill-repeated";
    case Rule::kFillLost: return "fill-lost";
    default: return "?";
  }
}

void Monitor::flag(Rule r, std::string what) { violations_.push_back({clock_, r, std::move(what)}); }

size_t Monitor::count(Rule r) const {
  size_t n = 0;
  for (const Violation& v : violations_) n += v.rule == r;
  return n;
}

std::string Monitor::report(size_t max_lines) const {
  std::ostringstream o;
  o << violations_.size() << " violation(s)";
  for (size_t i = 0; i < violations_.size() && i < max_lines; ++i)
    o << "\n  clock " << violations_[i].clock << " " << rule_name(violations_[i].rule) << ": "
      << violations_[i].what;
  return o.str();
}

Monitor::AgentStats& Monitor::agent(int a) {
  const size_t i = a < 0 ? 0 : size_t(a);
  if (stats_.agent.size() <= i) stats_.agent.resize(i + 1);
  return stats_.agent[i];
}

void Monitor::clock(const Signals& s, const std::vector<bool>& gnt_n) {
  // ---- Lines --------------------------------------------------------------
  // Every line rule needs a line whose driver changed since the previous
  // clock (contention: to kSeveral; turnaround: agent to agent; released:
  // agent to nobody), or no previous clock: with the same drivers as before
  // (most clocks) there is nothing to check.
  const bool drivers_changed =
      !have_prev_ || std::memcmp(s.driver, p_.driver, sizeof s.driver) != 0;
  for (int l = 0; drivers_changed && l < kLineCount; ++l) {
    const Line line = Line(l);
    if (s.driver[l] == kSeveral && !(have_prev_ && p_.driver[l] == kSeveral))
      flag(Rule::kContention, std::string(line_name(line)) + " driven by two agents");
    if (have_prev_ && p_.driver[l] >= 0 && s.driver[l] >= 0 && p_.driver[l] != s.driver[l])
      flag(Rule::kTurnaround, std::string(line_name(line)) + " from agent " + std::to_string(p_.driver[l]) +
                                  " to agent " + std::to_string(s.driver[l]) + " without a turnaround clock");
    if (have_prev_ && l >= kFrame && p_.driver[l] >= 0 && asserted(p_, line) && s.driver[l] == kNobody)
      flag(Rule::kReleasedAsserted, std::string(line_name(line)) + " released while asserted");
  }
  int grants = 0;
  for (bool g : gnt_n) grants += !g;
  if (grants > 1) flag(Rule::kGrantMultiple, std::to_string(grants) + " GNT# asserted");
  if (!s.frame_n || !s.irdy_n) ++stats_.busy_clocks;

  // ---- Parity owed for the previous clock ----------------------------------
  if (par_check_) {
    if (!s.driven(kPar)) flag(Rule::kParity, std::string("PAR not driven after ") + par_what_);
    else if (s.par != par_exp_) flag(Rule::kParity, std::string("wrong PAR after ") + par_what_);
    par_check_ = false;
  }

  // ---- Transactions -----------------------------------------------------------
  const bool frame_starts = !s.frame_n && (!have_prev_ || p_.frame_n);
  const bool idle_before = !have_prev_ || p_.irdy_n;
  if (frame_starts && !(in_txn_ && !idle_before)) {
    if (!idle_before) flag(Rule::kFastBackToBack, "address phase right after a data phase");
    if (in_txn_) end(clock_ - 1, false, false);
    begin(s);
  } else if (in_txn_) {
    data_clock(s);
  }

  p_ = s;
  prev_gnt_n_ = gnt_n;
  have_prev_ = true;
  ++clock_;
  stats_.clocks = clock_;
}

void Monitor::begin(const Signals& s) {
  in_txn_ = true;
  a_ = clock_;
  master_ = s.driver[kFrame];
  cmd_ = s.cbe;
  addr_ = s.ad & ~3u;
  write_ = is_write_command(cmd_);
  devsel_seen_ = false;
  abort_late_flagged_ = false;
  phase_ref_ = clock_;
  target_resp_ = master_ready_ = latency_flagged_ = false;
  first_phase_ = true;
  xfers_ = 0;
  stop_seen_ = false;
  ++agent(master_).transactions;
  if (!s.driven(kAd) || !s.driven(kCbe)) flag(Rule::kAddressUndriven, "AD or C/BE# not driven in the address phase");
  if (master_ >= 0 && size_t(master_) < prev_gnt_n_.size() && prev_gnt_n_[size_t(master_)])
    flag(Rule::kNoGrant, "agent " + std::to_string(master_) + " started without GNT#");
  par_check_ = true;
  par_exp_ = parity(s.ad, s.cbe);
  par_what_ = "the address phase";

  if (fill_txn()) {
    const uint32_t block = addr_ & ~(kBlockBytes - 1);
    const unsigned word = (addr_ >> 2) & 3u;
    if (fill_active_ && block != fill_block_ && fill_mask_ != 0xF)
      flag(Rule::kFillLost, "block " + hex(fill_block_) + " left with words missing");
    if (!fill_active_ || block != fill_block_ || fill_mask_ == 0xF) {
      fill_active_ = true;
      fill_block_ = block;
      fill_mask_ = 0;
    }
    unsigned first_missing = 0;
    while (first_missing < 4 && (fill_mask_ >> first_missing & 1u)) ++first_missing;
    if (word > first_missing) flag(Rule::kFillLost, "fill of " + hex(block) + " resumed past a missing word");
  }
}

void Monitor::data_clock(const Signals& s) {
  const uint64_t k = clock_;
  const uint64_t rel = k - a_;
  const Signals& p = p_;
  const bool p_data = k - 1 > a_;  // the previous clock was a data-phase clock
  const bool p_done = p_data && !p.irdy_n && (!p.trdy_n || !p.stop_n);
  const bool mabort_window = !devsel_seen_ && rel > kDevselLast;

  // ---- Target signalling -------------------------------------------------------
  if (!s.devsel_n && !devsel_seen_) {
    if (rel > uint64_t(kDevselLast)) flag(Rule::kDevselLate, "DEVSEL# " + std::to_string(rel) + " clocks after the address");
  }
  if (!s.trdy_n && s.devsel_n) flag(Rule::kTrdyWithoutDevsel, "TRDY# asserted without DEVSEL#");
  if (!s.stop_n && s.devsel_n && !devsel_seen_) flag(Rule::kStopWithoutDevsel, "STOP# before any DEVSEL#");
  if (!s.stop_n) stop_seen_ = true;

  // ---- A waiting data phase must hold still --------------------------------------
  if (p_data && !p_done) {
    if (!p.irdy_n) {
      if (s.irdy_n) {
        if (devsel_seen_) flag(Rule::kIrdyRemoved, "IRDY# removed before the data phase completed");
        else if (!mabort_window) flag(Rule::kMasterAbortEarly, "master abort " + std::to_string(rel) + " clocks after the address");
      }
      if (s.frame_n != p.frame_n && !mabort_window)
        flag(Rule::kFrameChanged, "FRAME# changed while the data phase waited");
      if (s.cbe != p.cbe && !s.irdy_n) flag(Rule::kCbeUnstable, "C/BE# changed while the data phase waited");
      if (write_ && s.ad != p.ad && !s.irdy_n) flag(Rule::kAdUnstable, "write data changed while the data phase waited");
    }
    if (!p.trdy_n || !p.stop_n) {
      if (s.trdy_n != p.trdy_n || s.stop_n != p.stop_n || s.devsel_n != p.devsel_n)
        flag(Rule::kTargetChanged, "TRDY#/STOP#/DEVSEL# changed while the data phase waited");
      if (!write_ && !p.trdy_n && s.ad != p.ad) flag(Rule::kAdUnstable, "read data changed while the data phase waited");
    }
  }
  if (!p.frame_n && s.frame_n && s.irdy_n) flag(Rule::kFrameWithoutIrdy, "FRAME# deasserted without IRDY#");
  if (p_done && !p.stop_n && !p.frame_n && !s.frame_n)
    flag(Rule::kFrameAfterStop, "FRAME# still asserted after a data phase ended with STOP#");
  if (p_data && !p.stop_n && s.stop_n) flag(Rule::kStopReleased, "STOP# released before the transaction ended");
  if (!devsel_seen_ && !abort_late_flagged_ &&
      ((rel == kDevselLast + 2 && !s.frame_n) || (rel == kDevselLast + 3 && !s.irdy_n))) {
    flag(Rule::kMasterAbortLate, "no master abort " + std::to_string(rel) + " clocks without DEVSEL#");
    abort_late_flagged_ = true;
  }
  if (!s.devsel_n) devsel_seen_ = true;

  // ---- Latencies ---------------------------------------------------------------
  const uint64_t lat = k - phase_ref_;
  if (!s.irdy_n && !master_ready_) {
    master_ready_ = true;
    if (lat > uint64_t(cfg_.max_master)) flag(Rule::kMasterLatency, "IRDY# after " + std::to_string(lat) + " clocks");
  }
  // Checked before this clock's response counts: TRDY# one clock too late is late.
  const int target_limit = first_phase_ ? cfg_.max_initial : cfg_.max_subsequent;
  if (!target_resp_ && !latency_flagged_ && devsel_seen_ && lat > uint64_t(target_limit)) {
    latency_flagged_ = true;
    flag(first_phase_ ? Rule::kInitialLatency : Rule::kSubsequentLatency,
         "no TRDY# or STOP# within " + std::to_string(target_limit) + " clocks");
  }
  if (!s.trdy_n || !s.stop_n) target_resp_ = true;

  // ---- Data ------------------------------------------------------------------
  const bool xfer = !s.irdy_n && !s.trdy_n && !s.devsel_n;
  const bool done = !s.irdy_n && (!s.trdy_n || !s.stop_n);
  if ((write_ && !s.irdy_n) || (!write_ && !s.trdy_n)) {
    par_check_ = true;
    par_exp_ = parity(s.ad, s.cbe);
    par_what_ = "a data phase";
  }
  if (xfer) {
    ++xfers_;
    ++agent(master_).data_phases;
    if (fill_txn()) {
      const uint32_t block = addr_ & ~(kBlockBytes - 1);
      const unsigned word = (addr_ >> 2) & 3u;
      if (xfers_ > cfg_.card_max_phases)
        flag(Rule::kBurstLength, "fill transaction longer than " + std::to_string(cfg_.card_max_phases) + " data phases");
      if (block != fill_block_) {
        flag(Rule::kBurstLength, "fill burst crossed its 16-byte block");
      } else {
        if (fill_mask_ >> word & 1u) flag(Rule::kFillRepeated, "word " + hex(addr_) + " of a fill read again");
        fill_mask_ = uint8_t(fill_mask_ | 1u << word);
        if (fill_mask_ == 0xF) ++stats_.fills_completed;
      }
      if (cfg_.image) {
        const uint64_t off = uint64_t(addr_) - cfg_.image_base;
        uint32_t want = 0xFFFFFFFFu;
        if (addr_ >= cfg_.image_base && off + 4 <= cfg_.image->size()) {
          const std::vector<uint8_t>& m = *cfg_.image;
          want = uint32_t(m[off]) | uint32_t(m[off + 1]) << 8 | uint32_t(m[off + 2]) << 16 | uint32_t(m[off + 3]) << 24;
        }
        if (s.ad != want) flag(Rule::kFillData, "word " + hex(addr_) + " read " + hex(s.ad) + ", image holds " + hex(want));
      }
    }
    addr_ += 4;
  }
  if (done) {
    first_phase_ = false;
    phase_ref_ = k;
    target_resp_ = master_ready_ = latency_flagged_ = false;
    if (s.frame_n) end(k, false, !s.stop_n && s.devsel_n);
  } else if (p_data && !p.irdy_n && s.irdy_n && s.frame_n && !devsel_seen_) {
    end(k - 1, true, false);  // master abort: IRDY# went without a completion
  }
}

void Monitor::end(uint64_t last_clock, bool master_abort, bool target_abort) {
  AgentStats& a = agent(master_);
  // The turnaround clock after the final phase belongs to the transaction too.
  a.owned_clocks += last_clock + 2 - a_;
  if (master_abort) ++a.master_aborts;
  if (target_abort) ++a.target_aborts;
  if (!master_abort && !target_abort && xfers_ == 0 && stop_seen_) ++a.retries;
  if (fill_txn() && (master_abort || target_abort)) fill_active_ = false;  // the fill was abandoned
  in_txn_ = false;
}

}  // namespace rbcvr::pci
