// The board's cache device (rtl/board/rbcvr_cache_device.v) alone, pin for
// pin, under Verilator with its observation outputs (RBCVR_OBSERVE), in C++
// models of what the board puts around it:
// - the cache SRAM on the data bus CD (asynchronous: the word at sram_addr is
//   on CD in the clock sram_oe is high; a write takes CD in the clock
//   sram_we is high), and CD itself as the board's wired OR, where two
//   drivers in one clock are a fault;
// - the PCI device's fill responder: fill_valid/fill_idx in clock t, the
//   word on CD in t+1, fill_done with the fourth, random delays and gaps,
//   aborts (fill_err after 0..3 words) and parity errors (fill_perr a clock
//   after the word was on CD);
// - the PCI device's register writes on LD (RegBase and RegBits to VU 0,
//   which the device snoops; CONTROL and MDRP to the cache);
// - two VUs issuing constrained-random requests (ray-like walks, one
//   outstanding each), which take the element off CD when rsp_valid is high.
// Checked: every answer is host memory's element (0 for an aborted fill);
// the lookups (hit or miss, block) equal the golden Manhattan cache model
// (host_sw/perf/cache_model) fed the blocks in the order the device took
// them (a line cleared by a failed fill counted as the model's miss); every
// fill address is hls::element_address >> 4 for the snooped base and bits;
// neither VU starves; sram_oe is never high in a clock the PCI device drives
// CD; the valid sweep after reset and after an invalidate; the clocks of a
// hit and of a miss.
#include <gtest/gtest.h>

#include <verilated.h>

#include <cstdio>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <set>
#include <type_traits>
#include <vector>

#include "Vrbcvr_cache_device.h"
#include "Vrbcvr_cache_device_fillq.h"
#include "Vrbcvr_cache_device_serial.h"
#include "Vrbcvr_cache_device_short.h"
#include "hls/vu.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "sim/rtl/coverage_dump.hpp"

using namespace rbcvr;

namespace {

constexpr int kLines = 384;
// Clocks from the take (valid and ready in clock t) to rsp_valid on a hit.
constexpr uint64_t kHitClocks = 4;

// Host memory: the code element at a byte address.
uint32_t host_word(uint32_t byte_addr) {
  uint32_t h = byte_addr * 2654435761u ^ 0x5A5A1234u;
  h ^= h >> 15;
  return h * 0x9E3779B9u | 1u;  // never 0, so an aborted fill's 0 is told apart
}

struct Bits {
  uint32_t bx = 8, by = 8, bz = 8;
};
struct Cell {
  uint32_t x = 0, y = 0, z = 0;
};

uint32_t element_address(uint32_t base, const Bits& b, const Cell& c) {
  return hls::element_address(hls::addr_t(base), hls::uintw<4>(b.bx), hls::uintw<4>(b.by), hls::uintw<4>(b.bz),
                              hls::uintw<8>(c.x), hls::uintw<8>(c.y), hls::uintw<8>(c.z))
      .to_uint();
}
BlockCoord block_of(const Cell& c) { return block_of_cell(c.x, c.y, c.z); }

// The golden model with the device's one extra rule: a line whose fill
// failed (abort or parity error) holds nothing, so its next access misses
// and fills it again.
class Golden {
 public:
  Golden() : m_(make_cache(CacheKind::kManhattan)) {}
  void begin_frame(const uint8_t mdrp[3]) {
    FrameParams f;
    for (int i = 0; i < 3; ++i) f.mdrp[i] = mdrp_[i] = mdrp[i];
    m_->begin_frame(f);
  }
  void invalidate() {
    m_->invalidate();
    killed_.clear();
  }
  bool access(const BlockCoord& b) {
    const bool hit = m_->access(b);
    return killed_.erase(manhattan_distance(b, mdrp_)) ? false : hit;
  }
  void kill(const BlockCoord& b) { killed_.insert(manhattan_distance(b, mdrp_)); }

 private:
  std::unique_ptr<BlockCache> m_;
  std::set<uint32_t> killed_;
  uint8_t mdrp_[3] = {0, 0, 0};
};

template <class V>
class DeviceBench {
  // FillQueue = 1: fill_addr_o may change once the PCI master has taken it.
  static constexpr bool kFillQueue = std::is_same_v<V, Vrbcvr_cache_device_fillq>;

 public:
  struct Options {
    uint32_t seed = 1;
    int min_delay = 1, max_delay = 10;  // clocks from fill_req to the first word
    int gap_percent = 25;               // a clock without a word between words
    int abort_percent = 0;              // fills that end in fill_err
    int perr_percent = 0;               // fills with a parity error in one word
    int vu_pause_max = 3;               // clocks a VU waits after an answer (0..max)
  };
  explicit DeviceBench(const Options& o)
      : opt_(o), rng_(o.seed), ctx_(std::make_unique<VerilatedContext>()), sram_(1u << 16) {
    Verilated::threadContextp(ctx_.get());
    ctx_->randReset(2);  // registers and the tag RAM power up random
    ctx_->randSeed(int(o.seed));
    m_ = std::make_unique<V>(ctx_.get(), "cache_device");
    for (uint32_t& w : sram_) w = uint32_t(rng_());
    apply_inputs();
    m_->clk_i = 0;
    m_->rst_ni = 0;
    m_->eval();
    m_->clk_i = 1;
    m_->eval();
    m_->clk_i = 0;
    m_->rst_ni = 1;
    m_->eval();
  }
  ~DeviceBench() {
    m_->final();
#if defined(RBCVR_COVERAGE_DUMP)
    rbcvr::sim::coverage_dump(*ctx_, "cache_device");  // the coverage build only
#endif
    m_.reset();
    if (Verilated::threadContextp() == ctx_.get()) Verilated::threadContextp(nullptr);
  }
  V& m() { return *m_; }
  uint64_t clock() const { return clock_; }

  // ---- The host's register writes (one a clock, in order) -------------------
  void write_vu0(uint32_t addr, uint32_t data) { writes_.push_back({false, addr, data}); }
  void write_cache(uint32_t addr, uint32_t data) { writes_.push_back({true, addr, data}); }
  void set_base(uint32_t base) {
    base_ = base;
    write_vu0(0, base);
  }
  void set_bits(const Bits& b) {
    bits_ = b;
    write_vu0(1, b.bx | b.by << 4 | b.bz << 8);
  }
  void set_mdrp(const uint8_t m[3]) {
    write_cache(3, uint32_t(m[0]) | uint32_t(m[1]) << 7 | uint32_t(m[2]) << 14);
    golden.begin_frame(m);
    // The 16-bit tag is exact only per MDRP: that device sweeps on every MDRP write.
    if (std::is_same_v<V, Vrbcvr_cache_device_short>) golden.invalidate();
  }
  void invalidate() {
    write_cache(2, 1);
    golden.invalidate();
  }
  void clear_errors() { write_cache(2, 2); }

  // ---- The VUs ----------------------------------------------------------------
  // Where a VU asks next; none: the VU stops asking.
  std::function<bool(int vu, Cell*)> next_cell;
  bool vus_quiet() const {
    return dry_[0] && dry_[1] && !vu_[0].valid && !vu_[0].out && !vu_[1].valid && !vu_[1].out && writes_.empty() &&
           !w_on_;
  }

  void step() {
    V& t = *m_;
    apply_inputs();
    t.clk_i = 0;
    t.eval();
    observe();
    advance();
    t.clk_i = 1;
    t.eval();
    ++clock_;
  }
  void run(int clocks) {
    for (int i = 0; i < clocks; ++i) step();
  }
  // Until both VUs are done and nothing is pending; false on a timeout.
  bool drain(uint64_t limit = 2000000) {
    const uint64_t end = clock_ + limit;
    dry_[0] = dry_[1] = false;
    while (clock_ < end) {
      step();
      if (vus_quiet() && !t_busy()) return true;
    }
    return false;
  }

  // ---- What was seen ---------------------------------------------------------
  Golden golden;
  uint64_t bus_faults = 0, oe_in_fill_clock = 0, sram_faults = 0, protocol_faults = 0;
  uint64_t data_errors = 0, model_errors = 0, addr_errors = 0;
  uint64_t lookups = 0, hits = 0, fills = 0, aborts = 0, perrs = 0;
  uint64_t answers[2] = {0, 0};
  uint64_t max_wait_takes = 0;  // the other VU's takes while a VU's request waited
  uint64_t takes_during_fill = 0;  // requests taken while fill_req is high
  // Misses decided while another fill was out or waiting (the fill queue),
  // and fills started in the clock the PCI master is idle again after the
  // previous one's fill_done or fill_err (back to back on the bus).
  uint64_t queued_misses = 0, back_to_back = 0;
  // Take to rsp_valid: hits with no fill out while they waited, hits under a
  // fill (which wait for CD, or for the fill of their own line), misses taken
  // with no fill out, misses taken under another fill (which wait for it).
  std::vector<uint64_t> hit_clocks, hit_clocks_under_fill, miss_clocks, miss_clocks_under_fill;
  std::string first_failure;

 private:
  struct Write {
    bool cache;
    uint32_t addr, data;
  };
  struct Vu {
    bool valid = false;  // the request register on the VU's pins
    bool out = false;    // taken, not yet answered
    Cell cell;
    int pause = 0;
    uint64_t taken_at = 0;
    uint64_t other_takes = 0;  // while this request waited
    uint32_t expect = 0;
    bool hit = false;
    bool under_fill = false;  // a fill was out while this request waited
    bool fill_at_take = false;  // ... already when it was taken
  };
  // A taken request, until its lookup is decided; a miss, until its fill starts.
  struct Taken {
    BlockCoord block;
    int vu;
    uint32_t line;
  };

  void fail(uint64_t* counter, const std::string& what) {
    ++*counter;
    if (first_failure.empty()) first_failure = "clock " + std::to_string(clock_) + ": " + what;
  }
  bool t_busy() const { return f_active_ || f_valid_ || pci_drive_; }

  void apply_inputs() {
    V& t = *m_;
    t.ld_i = w_now_.data;
    t.wr_valid_i = w_on_ && !w_now_.cache;
    t.cwr_valid_i = w_on_ && w_now_.cache;
    t.wr_addr_i = w_now_.addr & 0x7Fu;
    t.req0_valid_i = vu_[0].valid;
    t.req0_x_i = vu_[0].cell.x;
    t.req0_y_i = vu_[0].cell.y;
    t.req0_z_i = vu_[0].cell.z;
    t.req1_valid_i = vu_[1].valid;
    t.req1_x_i = vu_[1].cell.x;
    t.req1_y_i = vu_[1].cell.y;
    t.req1_z_i = vu_[1].cell.z;
    t.fill_valid_i = f_valid_;
    t.fill_idx_i = f_idx_;
    t.fill_done_i = f_done_;
    t.fill_err_i = f_err_;
    t.fill_perr_i = f_perr_;
  }

  // This clock: CD, the SRAM, the VUs' handshakes and answers, the lookups.
  void observe() {
    V& t = *m_;
    const bool sram_drives = t.sram_oe_o;
    if (sram_drives && pci_drive_) fail(&oe_in_fill_clock, "sram_oe high while the PCI device drives CD");
    const uint32_t cd = (sram_drives ? sram_[t.sram_addr_o] : 0u) | (pci_drive_ ? pci_word_ : 0u);
    if (t.sram_we_o) {
      if (!pci_drive_ || sram_drives) fail(&sram_faults, "sram_we without a fill word on CD");
      if ((t.sram_addr_o & 3u) != pci_idx_) fail(&sram_faults, "fill word written at the wrong word of its line");
      sram_[t.sram_addr_o] = cd;
    }
    if (pci_drive_ && !t.sram_we_o) fail(&sram_faults, "a fill word on CD not written");
    if (t.req0_ready_o && t.req1_ready_o) fail(&protocol_faults, "ready to both VUs in one clock");
    const bool ready[2] = {bool(t.req0_ready_o), bool(t.req1_ready_o)};
    const bool rsp[2] = {bool(t.rsp0_valid_o), bool(t.rsp1_valid_o)};
    // The lookup decided in the previous clock: before this clock's answers
    // (a hit's answer comes in this clock) and takes (a take in this clock is
    // behind it).
    if (t.dbg_lookup_o) {
      ++lookups;
      hits += t.dbg_hit_o;
      if (taken_.empty()) {
        fail(&model_errors, "a lookup without a request");
      } else {
        const Taken e = taken_.front();
        const BlockCoord b = e.block;
        taken_.erase(taken_.begin());
        if (t.dbg_blk_o != (b.x | b.y << 7 | b.z << 14)) fail(&model_errors, "the lookup's block is not the request's");
        const bool want = golden.access(b);
        if (bool(t.dbg_hit_o) != want)
          fail(&model_errors, std::string("lookup ") + std::to_string(lookups) + ": device " +
                                  (t.dbg_hit_o ? "hit" : "miss") + ", model " + (want ? "hit" : "miss"));
        // The answer's latency class: a hit or a fill.
        vu_[e.vu].hit = t.dbg_hit_o;
        // A miss is the next fill to start, after those decided before it
        // (without the fill queue a miss under a fill is not decided until
        // that fill is over, so there is at most one).
        if (!t.dbg_hit_o) {
          if (f_active_ || !misses_.empty()) ++queued_misses;
          misses_.push_back(e);
        }
      }
    }
    // A fill is out, or ended so recently that its line is still held (its
    // answer, the parity-error window, a failed line's clear).
    if (t.fill_req_o || f_active_ || pci_drive_) since_fill_ = 0;
    const bool fill_out = since_fill_ < kFillHeld;
    ++since_fill_;
    for (Vu& v : vu_)
      if (v.out && fill_out) v.under_fill = true;
    for (int u = 0; u < 2; ++u) {
      Vu& v = vu_[u];
      if (rsp[u]) {
        if (!v.out) {
          fail(&protocol_faults, "rsp_valid for VU " + std::to_string(u) + " with nothing outstanding");
        } else {
          if (cd != v.expect) fail(&data_errors, "VU " + std::to_string(u) + " got a wrong element");
          if (v.hit)
            (v.under_fill ? hit_clocks_under_fill : hit_clocks).push_back(clock_ - v.taken_at);
          else
            (v.fill_at_take ? miss_clocks_under_fill : miss_clocks).push_back(clock_ - v.taken_at);
          ++answers[u];
          v.out = false;
          v.pause = opt_.vu_pause_max ? int(rng_() % uint32_t(opt_.vu_pause_max + 1)) : 0;
        }
      }
    }
    for (int u = 0; u < 2; ++u) {
      Vu& v = vu_[u];
      if (v.valid && ready[u]) {
        v.valid = false;
        v.out = true;
        v.taken_at = clock_;
        v.under_fill = v.fill_at_take = fill_out;
        takes_during_fill += t.fill_req_o;
        max_wait_takes = std::max(max_wait_takes, v.other_takes);
        const uint32_t a = element_address(base_, bits_, v.cell);
        v.expect = host_word(a);
        taken_.push_back(Taken{block_of(v.cell), u, a >> 4});
        vu_[1 - u].other_takes += vu_[1 - u].valid;
      }
    }
    // The fill port, as the PCI device sees it this clock.
    if (!kFillQueue && t.fill_req_o && f_active_ && t.fill_addr_o != f_line_)
      fail(&protocol_faults, "fill_addr changed during the fill");
  }

  // The models' registers for the next clock.
  void advance() {
    V& t = *m_;
    // Register writes: one a clock, a clock between them.
    w_on_ = false;
    if (!writes_.empty() && !w_gap_) {
      w_now_ = writes_.front();
      writes_.erase(writes_.begin());
      w_on_ = true;
    }
    w_gap_ = w_on_;
    // VUs: a new request after the pause; the request holds until taken.
    for (int u = 0; u < 2; ++u) {
      Vu& v = vu_[u];
      if (v.valid || v.out) continue;
      if (v.pause > 0) {
        --v.pause;
        continue;
      }
      if (writes_.empty() && !w_on_ && !dry_[u]) {
        if (next_cell && next_cell(u, &v.cell)) {
          v.valid = true;
          v.other_takes = 0;
        } else {
          dry_[u] = true;
        }
      }
    }
    // The PCI device: CD in the next clock carries the word announced now.
    pci_drive_ = f_valid_;
    pci_idx_ = f_idx_;
    pci_word_ = host_word(f_line_ << 4 | uint32_t(f_idx_) << 2);
    next_fill(t);
  }

  void next_fill(V& t) {
    // As the PCI master: fill_done/fill_err in clock c (the master's s_end),
    // idle in c+1, where a fill_req high (still or again) starts the next
    // fill with the fill_addr of that clock.
    const bool ended = f_done_ || f_err_;
    f_valid_ = f_done_ = f_err_ = false;
    f_perr_ = clock_ + 1 == perr_at_;
    if (ended) ended_at_ = clock_;
    if (!t.fill_req_o || ended) {
      f_active_ = false;
      return;
    }
    if (!f_active_) {
      f_active_ = true;
      ++fills;
      if (clock_ == ended_at_ + 1) ++back_to_back;
      f_line_ = t.fill_addr_o;
      if (misses_.empty()) {
        fail(&protocol_faults, "fill_req without a miss");
      } else {
        serving_ = misses_.front().vu;
        serving_line_ = misses_.front().line;
        serving_block_ = misses_.front().block;
        misses_.pop_front();
      }
      if (f_line_ != serving_line_) fail(&addr_errors, "fill address is not element_address >> 4");
      f_got_ = 0;
      f_wait_ = opt_.min_delay + int(rng_() % uint32_t(opt_.max_delay - opt_.min_delay + 1));
      f_abort_at_ = int(rng_() % 100u) < opt_.abort_percent ? int(rng_() % 4u) : -1;
      f_perr_word_ = f_abort_at_ < 0 && int(rng_() % 100u) < opt_.perr_percent ? int(rng_() % 4u) : -1;
      return;
    }
    if (f_wait_ > 0) {
      --f_wait_;
      return;
    }
    if (f_got_ == f_abort_at_) {
      f_err_ = true;
      ++aborts;
      vu_[serving_].expect = 0;  // nobody drives CD: the board's pull-downs
      golden.kill(serving_block_);
      return;
    }
    if (f_got_ > 0 && int(rng_() % 100u) < opt_.gap_percent) return;
    f_valid_ = true;
    f_idx_ = uint8_t(f_got_);
    if (f_got_ == f_perr_word_) {
      perr_at_ = clock_ + 3;  // the word is on CD in clock + 2; its parity error a clock later
      ++perrs;
      golden.kill(serving_block_);
    }
    f_done_ = ++f_got_ == 4;
  }

  Options opt_;
  std::mt19937 rng_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<V> m_;
  std::vector<uint32_t> sram_;
  uint64_t clock_ = 0;
  // Host registers as written.
  uint32_t base_ = 0;
  Bits bits_{0, 0, 0};
  std::vector<Write> writes_;
  Write w_now_{false, 0, 0};
  bool w_on_ = false, w_gap_ = false;
  Vu vu_[2];
  bool dry_[2] = {true, true};  // next_cell had no more for this VU
  std::vector<Taken> taken_;
  std::deque<Taken> misses_;  // decided misses whose fill has not started
  uint64_t ended_at_ = ~uint64_t(0) - 1;  // the clock of the last fill_done or fill_err
  int serving_ = 0;  // the VU whose miss the fill out is
  static constexpr uint64_t kFillHeld = 6;
  uint64_t since_fill_ = kFillHeld;
  uint32_t serving_line_ = 0;
  BlockCoord serving_block_;
  // The fill responder's registers.
  bool f_active_ = false, f_valid_ = false, f_done_ = false, f_err_ = false, f_perr_ = false;
  uint8_t f_idx_ = 0;
  uint32_t f_line_ = 0;
  int f_got_ = 0, f_wait_ = 0, f_abort_at_ = -1, f_perr_word_ = -1;
  uint64_t perr_at_ = ~uint64_t(0);
  bool pci_drive_ = false;
  uint8_t pci_idx_ = 0;
  uint32_t pci_word_ = 0;
};

// Ray-like walks inside a volume of 2^bx x 2^by x 2^bz cells: a few
// raypoints in a cell, neighbouring cells, a new ray now and then, and now
// and then a cell anywhere (also outside the volume: the address wraps as
// hls::element_address's does).
class Walker {
 public:
  Walker(uint32_t seed, const Bits& b) : rng_(seed), dim_{1u << b.bx, 1u << b.by, 1u << b.bz} {
    for (int u = 0; u < 2; ++u) new_ray(u);
  }
  Cell next(int u) {
    if (++steps_[u] % 40 == 0) new_ray(u);
    for (int i = 0; i < 3; ++i) p_[u][i] += d_[u][i];
    auto cell = [&](int i) {
      const double v = p_[u][i];
      return std::min(uint32_t(v < 0 ? 0 : v), std::min(dim_[i], 256u) - 1);
    };
    if (rng_() % 25 == 0) return {uint32_t(rng_() % 256), uint32_t(rng_() % 256), uint32_t(rng_() % 256)};
    return {cell(0), cell(1), cell(2)};
  }

 private:
  void new_ray(int u) {
    for (int i = 0; i < 3; ++i) {
      p_[u][i] = double(rng_() % std::min(dim_[i], 256u));
      d_[u][i] = (int(rng_() % 17) - 8) / 16.0;
    }
  }
  std::mt19937 rng_;
  uint32_t dim_[3];
  double p_[2][3] = {}, d_[2][3] = {};
  int steps_[2] = {0, 0};
};

template <class V>
void expect_clean(const DeviceBench<V>& b) {
  EXPECT_EQ(b.bus_faults + b.oe_in_fill_clock + b.sram_faults + b.protocol_faults, 0u) << b.first_failure;
  EXPECT_EQ(b.data_errors, 0u) << b.first_failure;
  EXPECT_EQ(b.model_errors, 0u) << b.first_failure;
  EXPECT_EQ(b.addr_errors, 0u) << b.first_failure;
}

// Clocks until ready is offered to a VU that asks (the sweep holds it low).
template <class V>
int clocks_until_ready(DeviceBench<V>& b, int limit) {
  int n = 0;
  while (!b.m().req0_ready_o && !b.m().req1_ready_o && n < limit) {
    EXPECT_TRUE(b.m().cache_status_o & 1u) << "the sweep's status bit while ready is held low";
    b.step();
    ++n;
  }
  return n;
}

uint8_t rnd7(std::mt19937& g) { return uint8_t(g() % 128); }

using Full = Vrbcvr_cache_device;        // 22-bit tags: the contract
using Short = Vrbcvr_cache_device_short;  // ShortTag = 1: 16-bit tags, a sweep per MDRP
using Serial = Vrbcvr_cache_device_serial;  // HitUnderMiss = 0: the paper's one request at a time
using FillQ = Vrbcvr_cache_device_fillq;    // FillQueue = 1: a second miss's fill queued behind the first

TEST(RtlCacheDevice, ResetSweepsTheValidFlags) {
  DeviceBench<Full> b({.seed = 5});
  int n = 0;
  int requests = 0;
  b.next_cell = [&](int, Cell* c) {
    if (requests >= 60) return false;
    *c = {uint32_t(requests * 7 % 256), uint32_t(requests * 13 % 256), uint32_t(requests * 29 % 256)};
    ++requests;
    return true;
  };
  // Nothing is taken during the sweep: the VUs ask from the first clock.
  n = clocks_until_ready(b, 2000);
  EXPECT_EQ(n, kLines) << "lines 0..383 in clocks 0..383, ready in clock 384";
  EXPECT_FALSE(b.m().cache_status_o & 1u);
  ASSERT_TRUE(b.drain());
  // Whatever the tag RAM powered up with: 60 different blocks, all misses.
  EXPECT_EQ(b.lookups, 60u);
  EXPECT_EQ(b.hits, 0u);
  expect_clean(b);
}

template <class V>
void two_random_vus_equal_the_model() {
  for (uint32_t seed : {1u, 2u, 3u}) {
    DeviceBench<V> b({.seed = seed, .min_delay = seed == 3 ? 0 : 1, .max_delay = seed == 3 ? 1 : 10});
    std::mt19937 g(seed * 977);
    uint64_t requests = 0;
    for (int volume = 0; volume < 2; ++volume) {
      const Bits bits{2 + uint32_t(g() % 7), 2 + uint32_t(g() % 7), 2 + uint32_t(g() % 7)};
      b.set_base((g() & 0x0FFFFFFFu) << 4);
      b.set_bits(bits);
      if (volume > 0) b.invalidate();
      uint8_t mdrp[3] = {0, 0, 0};
      for (int frame = 0; frame < 3; ++frame) {
        // Frame 1 repeats frame 0 (its MDRP, its rays): with 22-bit tags the
        // lines filled by frame 0 hit again, with 16-bit ones the MDRP write
        // has swept them.
        const int walk = frame == 1 ? 0 : frame;
        if (frame != 1)
          for (uint8_t& m : mdrp) m = rnd7(g);
        Walker w(seed * 31 + uint32_t(volume) * 7 + uint32_t(walk), bits);
        b.set_mdrp(mdrp);
        int left = 1500;
        b.next_cell = [&](int u, Cell* c) {
          if (left <= 0) return false;
          --left;
          *c = w.next(u);
          ++requests;
          return true;
        };
        ASSERT_TRUE(b.drain()) << "seed " << seed;
      }
    }
    expect_clean(b);
    std::printf("seed %u: %llu lookups, %llu hits, %llu fills, %llu clocks, answers %llu / %llu\n", seed,
                (unsigned long long)b.lookups, (unsigned long long)b.hits, (unsigned long long)b.fills,
                (unsigned long long)b.clock(), (unsigned long long)b.answers[0], (unsigned long long)b.answers[1]);
    EXPECT_EQ(b.lookups, requests);
    EXPECT_EQ(b.answers[0] + b.answers[1], requests);
    EXPECT_GT(b.hits, b.lookups / 3) << "ray-like walks hit the cache";
    EXPECT_LT(b.hits, b.lookups) << "and miss it";
    for (uint64_t c : b.hit_clocks) ASSERT_EQ(c, kHitClocks) << "a hit's clocks from the take";
    // Hits under a fill: answered from the SRAM while the other VU's fill is
    // out, never sooner than a hit, and there are many (hit-under-miss).
    for (uint64_t c : b.hit_clocks_under_fill) ASSERT_GE(c, kHitClocks) << "a hit's clocks from the take";
    std::printf("seed %u: %zu hits with no fill out, %zu under a fill, %llu takes during a fill\n", seed,
                b.hit_clocks.size(), b.hit_clocks_under_fill.size(), (unsigned long long)b.takes_during_fill);
    std::printf("seed %u: %llu misses queued behind a fill, %llu fills back to back\n", seed,
                (unsigned long long)b.queued_misses, (unsigned long long)b.back_to_back);
    if constexpr (std::is_same_v<V, Vrbcvr_cache_device_serial>) {
      // The paper's controller: nothing is taken while a fill is out.
      EXPECT_EQ(b.takes_during_fill, 0u) << "one request at a time, from take to answer";
    } else {
      EXPECT_GT(b.takes_during_fill, 0u) << "requests are taken while a fill is out";
      EXPECT_GT(b.hit_clocks_under_fill.size(), b.hit_clocks.size() / 10) << "hits are answered under a fill";
    }
    if constexpr (std::is_same_v<V, Vrbcvr_cache_device_fillq>) {
      // The fill queue: second misses decided under a fill, their fills
      // started in the clock the master is idle again.
      EXPECT_GT(b.queued_misses, b.fills / 10) << "misses are queued behind a fill";
      EXPECT_GT(b.back_to_back, b.fills / 10) << "queued fills start as the previous one ends";
    } else {
      EXPECT_EQ(b.queued_misses, 0u) << "a miss under a fill waits for it";
      EXPECT_EQ(b.back_to_back, 0u) << "no fill starts right after another";
    }
    EXPECT_LE(b.max_wait_takes, 1u) << "a waiting VU is served after at most one request of the other";
  }
}

TEST(RtlCacheDevice, TwoRandomVusEqualTheModel) { two_random_vus_equal_the_model<Full>(); }

// The 16-bit tag {Zb > Mz, Yb, Xb} with a valid sweep after every MDRP write
// (the variant measured beside the contract's 22 bits, docs/rtl_cache.md):
// the same answers, and the lookups of the model swept at every new MDRP.
TEST(RtlCacheDevice, ShortTagEqualsTheModelSweptPerMdrp) { two_random_vus_equal_the_model<Short>(); }

// The board's controller without hit-under-miss (the paper's, docs/rtl_cache.md):
// the same answers and lookups, and no request taken while a fill is out.
TEST(RtlCacheDevice, SerialControllerEqualsTheModel) { two_random_vus_equal_the_model<Serial>(); }

// The fill queue (FillQueue = 1, docs/rtl_cache.md): the same answers and
// lookups in the same order, misses decided under a fill and their fills
// back to back.
TEST(RtlCacheDevice, FillQueueEqualsTheModel) { two_random_vus_equal_the_model<FillQ>(); }

template <class V>
void neither_vu_starves() {
  // Both VUs ask again in the clock after their answer, always.
  DeviceBench<V> b({.seed = 9, .min_delay = 0, .max_delay = 3, .vu_pause_max = 0});
  b.set_base(0x00100000u);
  b.set_bits({7, 7, 7});
  const uint8_t mdrp[3] = {64, 64, 64};
  b.set_mdrp(mdrp);
  Walker w(9, {7, 7, 7});
  int left = 4000;
  b.next_cell = [&](int u, Cell* c) {
    if (left <= 0) return false;
    --left;
    *c = w.next(u);
    return true;
  };
  ASSERT_TRUE(b.drain());
  expect_clean(b);
  EXPECT_EQ(b.answers[0] + b.answers[1], 4000u);
  const double share = double(b.answers[0]) / 4000.0;
  EXPECT_NEAR(share, 0.5, 0.02) << "round robin: VU 0 " << b.answers[0] << ", VU 1 " << b.answers[1];
  EXPECT_LE(b.max_wait_takes, 1u);
}
TEST(RtlCacheDevice, NeitherVuStarves) { neither_vu_starves<Full>(); }
TEST(RtlCacheDevice, FillQueueNeitherVuStarves) { neither_vu_starves<FillQ>(); }

template <class V>
void aborts_and_parity_errors() {
  for (uint32_t seed : {11u, 12u}) {
    DeviceBench<V> b({.seed = seed, .abort_percent = 8, .perr_percent = 8});
    std::mt19937 g(seed);
    const Bits bits{6, 7, 5};
    b.set_base(0x02000000u);
    b.set_bits(bits);
    const uint8_t mdrp[3] = {rnd7(g), rnd7(g), rnd7(g)};
    b.set_mdrp(mdrp);
    Walker w(seed, bits);
    int left = 3000;
    b.next_cell = [&](int u, Cell* c) {
      if (left <= 0) return false;
      --left;
      *c = w.next(u);
      return true;
    };
    ASSERT_TRUE(b.drain());
    expect_clean(b);  // an aborted fill answered 0; a killed line misses next time
    EXPECT_GT(b.aborts, 5u);
    EXPECT_GT(b.perrs, 5u);
    if constexpr (std::is_same_v<V, FillQ>) {
      EXPECT_GT(b.back_to_back, 10u) << "fills queued behind failed ones too";
    }
    EXPECT_EQ(b.m().cache_status_o, 6u) << "both sticky bits, no sweep";
    // CONTROL bit 1 clears them.
    b.clear_errors();
    b.run(6);
    EXPECT_EQ(b.m().cache_status_o, 0u);
  }
}
TEST(RtlCacheDevice, AbortsAndParityErrors) { aborts_and_parity_errors<Full>(); }
TEST(RtlCacheDevice, FillQueueAbortsAndParityErrors) { aborts_and_parity_errors<FillQ>(); }

template <class V>
void invalidate_sweeps_and_clears_the_sticky_bits() {
  DeviceBench<V> b({.seed = 21, .abort_percent = 50});
  b.set_base(0x1000u);
  b.set_bits({4, 4, 4});
  const uint8_t mdrp[3] = {3, 4, 5};
  b.set_mdrp(mdrp);
  std::vector<Cell> cells;
  for (uint32_t i = 0; i < 30; ++i) cells.push_back({i % 16, i / 4 % 16, i / 2 % 16});
  size_t next = 0;
  b.next_cell = [&](int, Cell* c) {
    if (next >= cells.size()) return false;
    *c = cells[next++];
    return true;
  };
  ASSERT_TRUE(b.drain());
  EXPECT_TRUE(b.m().cache_status_o & 2u) << "an aborted fill's sticky bit";
  // The same cells again, without errors: what was filled hits.
  const uint64_t hits0 = b.hits;
  next = 0;
  ASSERT_TRUE(b.drain());
  EXPECT_GT(b.hits, hits0);
  // Invalidate: the sweep, then every block misses again.
  b.invalidate();
  b.run(4);  // the write reaches the device
  const int n = clocks_until_ready(b, 2000);
  EXPECT_GE(n, kLines) << "the sweep holds ready low";
  EXPECT_LE(n, kLines + 3);
  EXPECT_EQ(b.m().cache_status_o & 2u, 0u) << "a new volume clears the sticky bits";
  const uint64_t hits1 = b.hits, lookups1 = b.lookups;
  next = 0;
  ASSERT_TRUE(b.drain());
  EXPECT_EQ(b.lookups - lookups1, cells.size());
  expect_clean(b);
  (void)hits1;
}
TEST(RtlCacheDevice, InvalidateSweepsAndClearsTheStickyBits) { invalidate_sweeps_and_clears_the_sticky_bits<Full>(); }
TEST(RtlCacheDevice, FillQueueInvalidateSweepsAndClearsTheStickyBits) { invalidate_sweeps_and_clears_the_sticky_bits<FillQ>(); }

// Both VUs ask at once, always, for cells anywhere in a 256^3 volume, so
// nearly every lookup misses: with the fill queue the other VU's miss is
// decided under the first fill and its fill_req, with its line on fill_addr,
// is up in the clock the PCI master is idle again after fill_done (the bench's
// responder starts it there and checks the address); without it no fill
// starts in that clock.
template <class V>
void second_fill_starts_as_the_first_ends(uint64_t* fills, uint64_t* back_to_back, uint64_t* clocks) {
  DeviceBench<V> b({.seed = 51, .min_delay = 3, .max_delay = 3, .gap_percent = 0, .vu_pause_max = 0});
  b.set_base(0x00400000u);
  b.set_bits({8, 8, 8});
  const uint8_t mdrp[3] = {64, 64, 64};
  b.set_mdrp(mdrp);
  std::mt19937 g(51);
  int left = 600;
  b.next_cell = [&](int, Cell* c) {
    if (left <= 0) return false;
    --left;
    *c = {uint32_t(g() % 256), uint32_t(g() % 256), uint32_t(g() % 256)};
    return true;
  };
  ASSERT_TRUE(b.drain());
  expect_clean(b);
  EXPECT_EQ(b.answers[0] + b.answers[1], 600u);
  *fills = b.fills;
  *back_to_back = b.back_to_back;
  *clocks = b.clock();
}

TEST(RtlCacheDevice, FillQueueStartsTheSecondFillAsTheFirstEnds) {
  uint64_t fills_q = 0, b2b_q = 0, clocks_q = 0, fills = 0, b2b = 0, clocks = 0;
  second_fill_starts_as_the_first_ends<FillQ>(&fills_q, &b2b_q, &clocks_q);
  second_fill_starts_as_the_first_ends<Full>(&fills, &b2b, &clocks);
  std::printf("fill queue: %llu fills, %llu back to back, %llu clocks; without: %llu fills, %llu, %llu clocks\n",
              (unsigned long long)fills_q, (unsigned long long)b2b_q, (unsigned long long)clocks_q,
              (unsigned long long)fills, (unsigned long long)b2b, (unsigned long long)clocks);
  EXPECT_GT(fills_q, 500u) << "nearly every lookup misses";
  EXPECT_GT(b2b_q, fills_q * 3 / 4) << "the other VU's fill follows each fill at once";
  EXPECT_EQ(b2b, 0u) << "without the queue a second miss waits for the first fill's answer";
  EXPECT_LT(clocks_q * 10, clocks * 9) << "and the queue takes fewer clocks for the same requests";
}

TEST(RtlCacheDevice, AddressFormationForEveryBitsSetting) {
  // Every fill address is checked against hls::element_address >> 4 (and
  // every answer is the element at element_address): bx, by, bz over 2..8
  // (and 0, 1 and 9, which wrap as uintw<3> does), random bases and cells.
  DeviceBench<Full> b({.seed = 31, .min_delay = 0, .max_delay = 2, .gap_percent = 0});
  std::mt19937 g(31);
  const uint8_t mdrp[3] = {10, 20, 30};
  b.set_mdrp(mdrp);
  uint64_t fills = 0;
  for (uint32_t bx = 0; bx <= 9; ++bx) {
    for (uint32_t by = 2; by <= 8; by += 3) {
      for (uint32_t bz : {2u, 5u, 8u, 9u}) {
        b.set_base((g() & 0x0FFFFFFFu) << 4);
        b.set_bits({bx, by, bz});
        b.invalidate();  // a new image: nothing cached belongs to it
        int left = 12;
        b.next_cell = [&](int, Cell* c) {
          if (left-- <= 0) return false;
          *c = {uint32_t(g() % 256), uint32_t(g() % 256), uint32_t(g() % 256)};
          return true;
        };
        ASSERT_TRUE(b.drain());
      }
    }
  }
  fills = b.fills;
  expect_clean(b);
  EXPECT_GT(fills, 1000u);
}

template <class V>
void miss_clocks() {
  // With the PCI device's first word 0..1 clocks after fill_req and no gaps:
  // take t, lookup t+3, fill_req t+4, words on CD from t+5 or t+6 (four
  // clocks), answered two clocks after fill_done, when no other fill is out.
  DeviceBench<V> b({.seed = 41, .min_delay = 0, .max_delay = 0, .gap_percent = 0});
  b.set_base(0x40u << 4);
  b.set_bits({8, 8, 8});
  const uint8_t mdrp[3] = {0, 0, 0};
  b.set_mdrp(mdrp);
  int left = 20;
  b.next_cell = [&](int, Cell* c) {
    if (left <= 0) return false;
    *c = {uint32_t(left) * 9u, 3u, uint32_t(left) * 4u};
    --left;
    return true;
  };
  ASSERT_TRUE(b.drain());
  expect_clean(b);
  ASSERT_FALSE(b.miss_clocks.empty());
  for (uint64_t c : b.miss_clocks) EXPECT_EQ(c, kHitClocks + 1 + 1 + 4 + 1) << "a miss's clocks from the take";
  // A miss taken under the other VU's fill is looked up again when that fill
  // is over: never sooner.
  // With the fill queue one taken as that fill ends (in its answer or its
  // parity-error clock) is decided at once, as with no fill out.
  for (uint64_t c : b.miss_clocks_under_fill) {
    if constexpr (std::is_same_v<V, FillQ>)
      EXPECT_GE(c, kHitClocks + 1 + 1 + 4 + 1);
    else
      EXPECT_GT(c, kHitClocks + 1 + 1 + 4 + 1);
  }
}
TEST(RtlCacheDevice, MissClocks) { miss_clocks<Full>(); }
TEST(RtlCacheDevice, FillQueueMissClocks) { miss_clocks<FillQ>(); }

}  // namespace
