// The cache controller (rtl/cache, rbcvr_cache_ctrl) against the project's
// Manhattan cache model (host_sw/perf/cache_model.cpp): the same request
// stream gives the same hit/miss sequence, request for request. Alone, under
// Verilator with a C++ fill port and cache SRAM around it, in both kinds
// (simple: one request at a time; hit-under-miss): hits answer two clocks
// after acceptance with the word the fill wrote, misses one clock after the
// fill's last word, the valid sweep takes 384 clocks after reset and after
// an invalidate, a fill error answers an empty element and leaves the line
// invalid and a sticky flag set; with hit-under-miss, two requesters at once:
// a hit while a fill is on the bus is answered at once, a hit on the block
// being filled with that fill, a second miss after the first fill. And in
// the whole card: the lookups of real frames (one and two VUs, several
// MDRPs, no invalidate between frames) equal the model fed the same blocks.
#include <gtest/gtest.h>

#include <verilated.h>

#include <memory>
#include <random>
#include <type_traits>

#include "Vrbcvr_cache_ctrl.h"
#include "Vrbcvr_cache_ctrl_hum.h"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/perf/cache_model.hpp"
#include "sim/rtl/coverage_dump.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "tables/weight_table.hpp"
#include "tests/rtl/card_configs.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

constexpr int kLines = 384;
constexpr uint32_t kBase = 0x00400000u;

// The element a fill brings for word `idx` of the block at byte address `line`.
uint32_t memory_word(uint32_t line, uint32_t idx) { return (line * 2654435761u) ^ (idx * 0x9E3779B9u) ^ 0x5A5A0000u; }

uint32_t pack_blk(const BlockCoord& b) { return b.x | b.y << 7 | b.z << 14; }
uint32_t pack_mdrp(const uint8_t m[3]) { return uint32_t(m[0]) | uint32_t(m[1]) << 7 | uint32_t(m[2]) << 14; }

// The controller alone (V: Vrbcvr_cache_ctrl or Vrbcvr_cache_ctrl_hum),
// with a fill port that answers after a random delay (words in address
// order, random gaps, fill_done with the fourth) and the asynchronous cache
// SRAM.
template <class V>
class CacheBench {
 public:
  struct Options {
    uint32_t seed = 1;
    int min_delay = 2, max_delay = 9;  // clocks from fill_req to the first word
    int gap_percent = 30;              // chance of a clock without a word between words
  };
  explicit CacheBench(const Options& o)
      : opt_(o), rng_(o.seed), ctx_(std::make_unique<VerilatedContext>()), sram_(1u << 16) {
    Verilated::threadContextp(ctx_.get());
    ctx_->randReset(2);  // the tag RAM powers up random: the reset sweep must clear it
    ctx_->randSeed(int(o.seed));
    m_ = std::make_unique<V>(ctx_.get(), "cache");
    for (uint32_t& w : sram_) w = uint32_t(rng_());
    idle_inputs();
    m_->clk_i = 0;
    m_->rst_ni = 0;
    m_->eval();
    edge();
    m_->rst_ni = 1;
    m_->eval();
  }
  ~CacheBench() {
    m_->final();
#if defined(RBCVR_COVERAGE_DUMP)
    rbcvr::sim::coverage_dump(*ctx_, "cache");  // the coverage build only
#endif
    m_.reset();
    if (Verilated::threadContextp() == ctx_.get()) Verilated::threadContextp(nullptr);
  }

  V& m() { return *m_; }
  uint64_t clock() const { return clock_; }
  uint8_t mdrp[3] = {0, 0, 0};
  bool fail_next_fill = false;  // the next fill ends in fill_err
  bool perr_next_fill = false;  // the next fill's word 1 has bad parity (fill_perr a clock later)
  int next_delay = -1;          // >= 0: the next fill's delay, instead of a random one
  bool clear_errors_next = false;  // the next clock carries the host's err_clear pulse
  uint64_t fills = 0;
  bool fill_active() const { return active_; }
  uint32_t fill_line() const { return line_; }

  // One clock: inputs from this clock's outputs, then the edge.
  // Returns whether the request (if any) was accepted.
  bool step(bool req_valid, uint32_t addr, const BlockCoord& b, uint32_t sub, bool vu, bool invalidate = false) {
    V& t = *m_;
    t.req_valid_i = req_valid;
    t.req_addr_i = addr;
    t.req_blk_i = pack_blk(b);
    t.req_sub_i = sub;
    t.req_vu_i = vu;
    t.mdrp_i = pack_mdrp(mdrp);
    t.invalidate_i = invalidate;
    t.err_clear_i = clear_errors_next;
    clear_errors_next = false;
    t.sram_rdata_i = sram_[t.sram_addr_o];
    t.fill_valid_i = valid_;
    t.fill_idx_i = idx_;
    t.fill_data_i = data_;
    t.fill_done_i = done_;
    t.fill_err_i = err_;
    t.fill_perr_i = clock_ == perr_clock_;
    t.clk_i = 0;
    t.eval();  // outputs that follow this clock's inputs (req_ready_o, fill_req_o)
    const bool accepted = req_valid && t.req_ready_o;
    next_fill();
    const bool we = t.sram_we_o;
    const uint32_t wa = t.sram_addr_o, wd = t.sram_wdata_o;
    t.clk_i = 1;
    t.eval();
    ++clock_;
    if (we) sram_[wa] = wd;
    return accepted;
  }
  void idle(int clocks) {
    for (int i = 0; i < clocks; ++i) step(false, 0, {}, 0, false);
  }

 private:
  void idle_inputs() {
    V& t = *m_;
    t.req_valid_i = 0;
    t.invalidate_i = 0;
    t.err_clear_i = 0;
    t.fill_valid_i = t.fill_done_i = t.fill_err_i = t.fill_perr_i = 0;
    t.sram_rdata_i = 0;
    t.mdrp_i = 0;
  }
  void edge() {
    m_->clk_i = 0;
    m_->eval();
    m_->clk_i = 1;
    m_->eval();
    ++clock_;
  }
  // The master side: fill_valid/done/err are registered outputs there, so
  // they are decided for the next clock from this clock's fill_req.
  void next_fill() {
    V& t = *m_;
    const bool ended = done_ || err_;
    valid_ = done_ = err_ = false;
    if (!t.fill_req_o || ended) {
      active_ = false;
      return;
    }
    if (!active_) {
      active_ = true;
      ++fills;
      line_ = t.fill_addr_o;
      got_ = 0;
      wait_ = opt_.min_delay + int(rng_() % uint32_t(opt_.max_delay - opt_.min_delay + 1));
      if (next_delay >= 0) wait_ = next_delay;
      next_delay = -1;
      failing_ = fail_next_fill;
      fail_next_fill = false;
      bad_parity_ = perr_next_fill;
      perr_next_fill = false;
      EXPECT_EQ(line_ % 16, 0u) << "a fill address is a 16-byte block";
    }
    if (wait_ > 0) {
      --wait_;
      return;
    }
    if (failing_) {
      err_ = true;
      return;
    }
    if (got_ > 0 && int(rng_() % 100u) < opt_.gap_percent) return;
    valid_ = true;
    idx_ = uint8_t(got_);
    if (bad_parity_ && got_ == 1) perr_clock_ = clock_ + 2;  // word 1 is on the port next clock
    data_ = memory_word(line_, uint32_t(got_));
    done_ = ++got_ == 4;
  }

  Options opt_;
  std::mt19937 rng_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<V> m_;
  std::vector<uint32_t> sram_;
  uint64_t clock_ = 0;
  bool active_ = false, failing_ = false, bad_parity_ = false;
  uint64_t perr_clock_ = ~uint64_t(0);
  bool valid_ = false, done_ = false, err_ = false;
  uint8_t idx_ = 0;
  uint32_t data_ = 0, line_ = 0;
  int got_ = 0, wait_ = 0;
};

using Simple = Vrbcvr_cache_ctrl;
using Hum = Vrbcvr_cache_ctrl_hum;

uint32_t line_of(const BlockCoord& blk) { return kBase + ((blk.z << 14 | blk.y << 7 | blk.x) << 4); }

template <class V>
uint32_t answer_data(V& m, int vu) { return uint32_t(uint64_t(m.rsp_data_o) >> (32 * vu)); }

// One request through the controller: presented until accepted, then waited
// for. Returns the answer's clocks after acceptance; checks the data.
struct Answer {
  bool hit = false;
  uint32_t data = 0;
  uint64_t latency = 0;
  int offers = 0;  // clocks the request was presented until accepted
};
template <class V>
Answer request(CacheBench<V>& b, const BlockCoord& blk, uint32_t sub, bool vu) {
  const uint32_t addr = line_of(blk) + 4 * sub;
  Answer a;
  while (++a.offers, !b.step(true, addr, blk, sub, vu)) {
    if (a.offers > 2000) {
      ADD_FAILURE() << "the request was never accepted";
      return a;
    }
  }
  const uint64_t accepted = b.clock();  // the edge that ended the accepting clock
  const uint64_t fills_before = b.fills;
  while (!(b.m().rsp_valid_o >> int(vu) & 1u)) {
    if constexpr (std::is_same_v<V, Simple>) {
      EXPECT_FALSE(b.m().req_ready_o && b.clock() > accepted + 1) << "a second request accepted while one is in service";
    }
    b.idle(1);
    if (b.clock() - accepted > 200) {
      ADD_FAILURE() << "no answer";
      return a;
    }
  }
  EXPECT_EQ(b.m().rsp_valid_o, vu ? 2u : 1u) << "the answer goes to the requester alone";
  a.latency = b.clock() - accepted + 1;  // in clocks: accept in clock t, answer in clock t + latency
  a.data = answer_data(b.m(), vu);
  a.hit = b.fills == fills_before;
  return a;
}

TEST(RtlCache, ResetSweepsTheValidFlagsIn384Clocks) {
  CacheBench<Simple> b({.seed = 3});
  int clocks = 0;
  while (!b.m().req_ready_o && clocks < 1000) {
    EXPECT_TRUE(b.m().clearing_o);
    b.idle(1);
    ++clocks;
  }
  EXPECT_EQ(clocks, kLines) << "one line a clock";
  EXPECT_FALSE(b.m().clearing_o);
  // Whatever the tag RAM powered up with, nothing hits now.
  for (uint32_t d = 0; d < 40; ++d) {
    const Answer a = request(b, {d % 5, d / 5 % 3, d / 15}, d % 4, false);
    EXPECT_FALSE(a.hit) << "request " << d;
  }
}

template <class V>
void sequence_equals_the_model() {
  for (uint32_t seed : {1u, 2u, 3u, 4u}) {
    CacheBench<V> b({.seed = seed, .min_delay = seed == 4 ? 0 : 2, .max_delay = seed == 4 ? 1 : 9});
    b.idle(kLines + 2);
    auto model = make_cache(CacheKind::kManhattan);
    std::mt19937 gen(seed * 101);
    auto rng = [&] { return uint32_t(gen()); };
    size_t hits = 0, n = 0;
    for (int frame = 0; frame < 6; ++frame) {
      // A new MDRP per frame, contents kept (valid flags only once per volume).
      FrameParams f;
      for (int i = 0; i < 3; ++i) f.mdrp[i] = uint8_t(rng() % 128);
      for (int i = 0; i < 3; ++i) b.mdrp[i] = f.mdrp[i];
      model->begin_frame(f);
      // Ray-like walks (a block met several raypoints in a row, neighbouring
      // rays on neighbouring blocks, several blocks on one distance) in a
      // small region, and now and then a block anywhere in the 128^3 space.
      const double ox = rng() % 100, oy = rng() % 100, oz = rng() % 100;
      double px = 0, py = 0, pz = 0, dx = 0, dy = 0, dz = 0;
      BlockCoord last;
      for (int k = 0; k < 700; ++k) {
        if (k % 35 == 0) {
          px = ox + rng() % 8, py = oy + rng() % 8, pz = oz + rng() % 8;
          dx = (int(rng() % 9) - 4) / 16.0, dy = (int(rng() % 9) - 4) / 16.0, dz = (int(rng() % 9) - 4) / 16.0;
        }
        px += dx, py += dy, pz += dz;
        auto cell = [](double v) { return uint32_t(v < 0 ? 0 : v) % 128; };
        BlockCoord blk{cell(px), cell(py), cell(pz)};
        if (rng() % 20 == 0) blk = {rng() % 128, rng() % 128, rng() % 128};
        // A block mirrored in one axis around the MDRP: the same distance, so
        // the same line, with a tag that differs in that axis alone.
        if (k > 0 && rng() % 8 == 0) {
          uint32_t c[3] = {last.x, last.y, last.z};
          const int axis = int(rng() % 3);
          const int mirrored = 2 * int(f.mdrp[axis]) - int(c[axis]);
          if (mirrored >= 0 && mirrored < 128) c[axis] = uint32_t(mirrored);
          blk = {c[0], c[1], c[2]};
        }
        last = blk;
        const uint32_t sub = rng() % 4;
        const bool want = model->access(blk);
        const Answer a = request(b, blk, sub, k % 2 == 1);
        ASSERT_EQ(a.hit, want) << "seed " << seed << " frame " << frame << " request " << k;
        ASSERT_EQ(a.data, memory_word(line_of(blk), sub)) << "the element of the block, hit or miss";
        if (a.hit) {
          EXPECT_EQ(a.latency, 2u) << "a hit: tag RAM clock + SRAM clock";
        }
        hits += a.hit;
        ++n;
        // Sometimes the requester pauses.
        if (rng() % 8 == 0) b.idle(int(rng() % 4));
      }
    }
    EXPECT_GT(hits, n / 4) << "the stream must hit";
    EXPECT_LT(hits, n - n / 10) << "and miss";
  }
}

TEST(RtlCache, HitAndMissSequenceEqualsTheManhattanModel) { sequence_equals_the_model<Simple>(); }
TEST(RtlCache, HitAndMissSequenceEqualsTheManhattanModelWithHitUnderMiss) { sequence_equals_the_model<Hum>(); }

TEST(RtlCache, MissAnswersTheClockAfterTheLastWord) {
  // Fill port answering at once, no gaps: fill_req in the lookup clock t+1,
  // the first word delivered in t+2 (min_delay 0), done with the fourth in
  // t+5, the answer in t+6: five clocks of fill plus lookup and answer.
  CacheBench<Simple> b({.seed = 9, .min_delay = 0, .max_delay = 0, .gap_percent = 0});
  b.idle(kLines + 2);
  const Answer miss = request(b, {10, 20, 30}, 2, false);
  EXPECT_FALSE(miss.hit);
  EXPECT_EQ(miss.latency, 6u);
  const Answer hit = request(b, {10, 20, 30}, 1, true);
  EXPECT_TRUE(hit.hit);
  EXPECT_EQ(hit.latency, 2u);
  EXPECT_EQ(hit.offers, 1) << "accepted in the clock the miss was answered";
  const Answer next = request(b, {11, 20, 30}, 1, false);
  EXPECT_EQ(next.offers, 1) << "accepted in the clock the hit was answered";
}

TEST(RtlCache, InvalidateSweepsAndEverythingMissesAgain) {
  CacheBench<Simple> b({.seed = 5});
  b.idle(kLines + 2);
  for (uint32_t k = 0; k < 20; ++k) request(b, {k, 1, 2}, 0, false);
  for (uint32_t k = 0; k < 20; ++k) EXPECT_TRUE(request(b, {k, 1, 2}, 3, false).hit);
  b.step(false, 0, {}, 0, false, true);  // the invalidate pulse
  int clocks = 1;
  while (!b.m().req_ready_o && clocks < 1000) {
    b.idle(1);
    ++clocks;
  }
  // Pulse, pending, then one line a clock.
  EXPECT_EQ(clocks, kLines + 2);
  for (uint32_t k = 0; k < 20; ++k) EXPECT_FALSE(request(b, {k, 1, 2}, 0, false).hit) << k;
}

TEST(RtlCache, AFillErrorAnswersAnEmptyElementAndDoesNotHang) {
  CacheBench<Simple> b({.seed = 6});
  b.idle(kLines + 2);
  EXPECT_FALSE(b.m().fill_err_o);
  b.fail_next_fill = true;
  const Answer a = request(b, {3, 4, 5}, 1, true);
  EXPECT_EQ(a.data, 0u) << "element 0: empty, skip code 0";
  EXPECT_TRUE(b.m().fill_err_o) << "sticky, for the host's STATUS";
  // The line holds nothing: the same block misses and is filled properly.
  const Answer again = request(b, {3, 4, 5}, 1, false);
  EXPECT_FALSE(again.hit);
  EXPECT_EQ(again.data, memory_word(line_of({3, 4, 5}), 1));
  EXPECT_TRUE(request(b, {3, 4, 5}, 2, false).hit);
  EXPECT_TRUE(b.m().fill_err_o) << "until the host clears it or loads a new volume";
  b.clear_errors_next = true;
  b.idle(1);
  EXPECT_FALSE(b.m().fill_err_o) << "CONTROL bit 1 (err_clear) clears it";
  b.fail_next_fill = true;
  EXPECT_EQ(request(b, {9, 4, 5}, 0, false).data, 0u);
  EXPECT_TRUE(b.m().fill_err_o);
  b.step(false, 0, {}, 0, false, true);
  b.idle(kLines + 4);
  EXPECT_FALSE(b.m().fill_err_o) << "an invalidate (a new volume) clears it";
}

TEST(RtlCache, AParityErrorInAFillInvalidatesTheLine) {
  CacheBench<Simple> b({.seed = 7});
  b.idle(kLines + 2);
  EXPECT_FALSE(b.m().perr_o);
  b.perr_next_fill = true;
  EXPECT_FALSE(request(b, {6, 7, 8}, 0, false).hit);
  b.idle(2);
  EXPECT_TRUE(b.m().perr_o) << "sticky, for the host's STATUS";
  EXPECT_FALSE(request(b, {6, 7, 8}, 0, false).hit) << "the line was cleared: filled again";
  EXPECT_TRUE(request(b, {6, 7, 8}, 1, false).hit);
  b.clear_errors_next = true;
  b.idle(1);
  EXPECT_FALSE(b.m().perr_o) << "CONTROL bit 1 (err_clear) clears it";
}

// Two requesters on the hit-under-miss controller, as the card's two VUs:
// each has at most one request outstanding, the bench presents one request a
// clock (the requesters' turns alternate, as rbcvr_elem_arbiter's), and every
// answer is checked against the memory when it comes.
struct Pending {
  bool waiting = false;       // accepted, not answered
  BlockCoord blk;
  uint32_t sub = 0;
  uint64_t accepted = 0;      // the accepting clock + 1
};
struct TwoVus {
  CacheBench<Hum>& b;
  Pending p[2];
  int prio = 0;
  std::vector<std::pair<BlockCoord, bool>> lookups;  // from lookup_o / hit_o, in order
  std::vector<uint64_t> latency[2];
  std::vector<int> answered_by;  // which requester each answer went to, in order
  uint64_t hits_under_fill = 0;  // answered two clocks after acceptance while a fill was on the bus

  // One clock with the requests rq[u] (valid when has[u]) offered; returns
  // the requester whose request was accepted, or -1.
  int step(const bool has[2], const BlockCoord rq[2], const uint32_t sub[2]) {
    int u = -1;
    for (int k = 0; k < 2; ++k) {
      const int c = (prio + k) % 2;
      if (has[c] && !p[c].waiting) {
        u = c;
        break;
      }
    }
    const bool ok = u >= 0 && b.step(true, line_of(rq[u]) + 4 * sub[u], rq[u], sub[u], u == 1);
    if (u < 0) b.idle(1);
    if (ok) {
      p[u] = {true, rq[u], sub[u], b.clock()};
      prio = 1 - u;
    }
    collect();
    return ok ? u : -1;
  }
  void collect() {
    auto& m = b.m();
    if (m.lookup_o) {
      const uint32_t k = m.lookup_blk_o, mask = 127;
      lookups.push_back({BlockCoord{k & mask, k >> 7 & mask, k >> 14 & mask}, bool(m.hit_o)});
    }
    for (int u = 0; u < 2; ++u) {
      if (!(m.rsp_valid_o >> u & 1u)) continue;
      if (!p[u].waiting) {
        ADD_FAILURE() << "an answer to requester " << u << ", which asked nothing";
        continue;
      }
      EXPECT_EQ(answer_data(m, u), memory_word(line_of(p[u].blk), p[u].sub)) << "requester " << u;
      latency[u].push_back(b.clock() - p[u].accepted + 1);
      if (latency[u].back() == 2 && b.fill_active()) ++hits_under_fill;
      answered_by.push_back(u);
      p[u].waiting = false;
    }
  }
  void drain() {
    const bool none[2] = {false, false};
    const BlockCoord z[2];
    const uint32_t s[2] = {0, 0};
    for (int i = 0; i < 400 && (p[0].waiting || p[1].waiting); ++i) step(none, z, s);
    EXPECT_FALSE(p[0].waiting || p[1].waiting) << "an answer never came";
  }
};

TEST(RtlCacheHitUnderMiss, AHitIsServedWhileTheOtherVusFillIsOnTheBus) {
  CacheBench<Hum> b({.seed = 21});
  b.idle(kLines + 2);
  EXPECT_FALSE(request(b, {1, 2, 3}, 0, true).hit);  // block A is cached now
  TwoVus t{b};
  const BlockCoord rq[2] = {{40, 41, 42}, {1, 2, 3}};  // VU 0: a miss (B); VU 1: a hit (A)
  const uint32_t sub[2] = {2, 1};
  b.next_delay = 30;  // a slow fill
  const bool first[2] = {true, false}, second[2] = {false, true}, none[2] = {false, false};
  t.step(first, rq, sub);
  for (int i = 0; i < 4; ++i) t.step(none, rq, sub);
  ASSERT_TRUE(b.fill_active());
  t.step(second, rq, sub);
  for (int i = 0; i < 3; ++i) t.step(none, rq, sub);
  ASSERT_EQ(t.latency[1].size(), 1u) << "the hit is answered during the fill";
  EXPECT_EQ(t.latency[1][0], 2u);
  EXPECT_TRUE(b.fill_active());
  t.drain();
  ASSERT_EQ(t.latency[0].size(), 1u);
  EXPECT_GT(t.latency[0][0], 30u);
  EXPECT_EQ(t.answered_by, (std::vector<int>{1, 0}));
}

TEST(RtlCacheHitUnderMiss, AHitOnTheBlockBeingFilledIsAnsweredWithTheFill) {
  CacheBench<Hum> b({.seed = 22});
  b.idle(kLines + 2);
  TwoVus t{b};
  const BlockCoord rq[2] = {{7, 8, 9}, {7, 8, 9}};  // the same block, other words
  const uint32_t sub[2] = {0, 3};
  b.next_delay = 20;
  const bool first[2] = {true, false}, second[2] = {false, true}, none[2] = {false, false};
  t.step(first, rq, sub);
  t.step(none, rq, sub);
  t.step(second, rq, sub);  // its lookup finds the tag the miss wrote: a hit that must wait
  t.drain();
  ASSERT_EQ(t.latency[0].size(), 1u);
  ASSERT_EQ(t.latency[1].size(), 1u);
  EXPECT_EQ(t.latency[0][0], t.latency[1][0] + 2) << "both answered in the same clock";
  ASSERT_EQ(t.lookups.size(), 2u);
  EXPECT_FALSE(t.lookups[0].second);
  EXPECT_TRUE(t.lookups[1].second);
  EXPECT_EQ(b.fills, 1u);
}

TEST(RtlCacheHitUnderMiss, ASecondMissStartsItsFillWhenTheFirstEnds) {
  CacheBench<Hum> b({.seed = 23});
  b.idle(kLines + 2);
  TwoVus t{b};
  const BlockCoord rq[2] = {{10, 10, 10}, {90, 91, 92}};
  const uint32_t sub[2] = {1, 2};
  b.next_delay = 15;
  const bool first[2] = {true, false}, second[2] = {false, true}, none[2] = {false, false};
  t.step(first, rq, sub);
  t.step(none, rq, sub);
  t.step(second, rq, sub);
  const uint32_t first_line = b.fill_line();
  for (int i = 0; i < 8; ++i) t.step(none, rq, sub);
  EXPECT_EQ(b.fills, 1u) << "one fill at a time";
  EXPECT_EQ(b.fill_line(), first_line);
  t.drain();
  EXPECT_EQ(b.fills, 2u);
  EXPECT_EQ(b.fill_line(), line_of(rq[1]));
  EXPECT_EQ(t.answered_by, (std::vector<int>{0, 1}));
}

TEST(RtlCacheHitUnderMiss, AFailedFillAnswersTheWaitingHitToo) {
  CacheBench<Hum> b({.seed = 24});
  b.idle(kLines + 2);
  TwoVus t{b};
  const BlockCoord rq[2] = {{5, 5, 5}, {5, 5, 5}};
  const uint32_t sub[2] = {0, 1};
  b.next_delay = 10;
  b.fail_next_fill = true;
  const bool first[2] = {true, false}, none[2] = {false, false};
  t.step(first, rq, sub);
  t.step(none, rq, sub);
  // Not through TwoVus: the answers are element 0, not the memory's words.
  const bool ok = b.step(true, line_of(rq[1]) + 4, rq[1], 1, true);
  ASSERT_TRUE(ok);
  int answers = 0;
  for (int i = 0; i < 60; ++i) {
    if (b.m().rsp_valid_o) {
      EXPECT_EQ(uint64_t(b.m().rsp_data_o), 0u) << "element 0 to both";
      answers += __builtin_popcount(unsigned(b.m().rsp_valid_o));
    }
    b.idle(1);
  }
  EXPECT_EQ(answers, 2);
  EXPECT_TRUE(b.m().fill_err_o);
  EXPECT_FALSE(request(b, {5, 5, 5}, 2, false).hit) << "the line was cleared";
}

TEST(RtlCacheHitUnderMiss, TwoRandomStreamsEqualTheModelInAcceptanceOrder) {
  for (uint32_t seed : {31u, 32u, 33u}) {
    CacheBench<Hum> b({.seed = seed, .min_delay = 1, .max_delay = 12});
    b.idle(kLines + 2);
    TwoVus t{b};
    std::mt19937 gen(seed);
    auto rng = [&] { return uint32_t(gen()); };
    FrameParams f;
    for (int i = 0; i < 3; ++i) f.mdrp[i] = uint8_t(40 + rng() % 40);
    for (int i = 0; i < 3; ++i) b.mdrp[i] = f.mdrp[i];
    // Each requester walks its own ray-like path through a shared region.
    double pos[2][3], dir[2][3];
    BlockCoord rq[2];
    uint32_t sub[2] = {0, 0};
    bool has[2] = {false, false};
    int steps[2] = {0, 0};
    for (int clock = 0; clock < 20000; ++clock) {
      for (int u = 0; u < 2; ++u) {
        if (has[u] || t.p[u].waiting || rng() % 3 != 0) continue;
        if (steps[u]-- <= 0) {
          steps[u] = 20 + int(rng() % 20);
          for (int a = 0; a < 3; ++a) {
            pos[u][a] = f.mdrp[a] - 6.0 + rng() % 12;
            dir[u][a] = (int(rng() % 9) - 4) / 12.0;
          }
        }
        for (int a = 0; a < 3; ++a) pos[u][a] += dir[u][a];
        auto cell = [](double v) { return uint32_t(v < 0 ? 0 : v) % 128; };
        rq[u] = {cell(pos[u][0]), cell(pos[u][1]), cell(pos[u][2])};
        sub[u] = rng() % 4;
        has[u] = true;
      }
      const int taken = t.step(has, rq, sub);
      if (taken >= 0) has[taken] = false;
    }
    t.drain();
    // The hit/miss sequence, in the order the controller looked the requests up.
    auto model = make_cache(CacheKind::kManhattan);
    model->begin_frame(f);
    size_t hits = 0;
    for (size_t i = 0; i < t.lookups.size(); ++i) {
      ASSERT_EQ(t.lookups[i].second, model->access(t.lookups[i].first)) << "seed " << seed << " lookup " << i;
      hits += t.lookups[i].second;
    }
    EXPECT_GT(t.lookups.size(), 3000u);
    EXPECT_GT(hits, t.lookups.size() / 3);
    EXPECT_LT(hits, t.lookups.size() - t.lookups.size() / 20);
    EXPECT_EQ(t.latency[0].size() + t.latency[1].size(), t.lookups.size()) << "one answer per request";
    EXPECT_GT(t.hits_under_fill, 200u) << "the other requester's hits must go on during fills";
  }
}

// The whole card: every lookup the controller decided in real frames, fed
// to the model in the same order, gives the same hits.
TEST(RtlCache, CardLookupsEqualTheModelOverFrames) {
  for (int config : test::kCardConfigs) {
    sim::RtlSystemOptions opt = test::card_options(config);
    opt.record_lookups = true;
    sim::RtlSystem sys(opt);
    auto model = make_cache(CacheKind::kManhattan);
    size_t checked = 0;
    bool first = true;
    for (const char* name : {"surface", "mixed", "mip"}) {
      const std::string dir = test::vectors_dir(name);
      const TestVectors tv = read_vectors(dir);
      const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
      if (first) {
        sys.load_volume(img);  // one volume: the frames share the cache's contents
        model->invalidate();
        first = false;
      }
      // The fill queue's 16-bit tags are exact for one MDRP: each frame's
      // MDRP write sweeps the cache, so the model starts every frame cold.
      if (opt.fill_queue) model->invalidate();
      sys.clear_lookups();
      std::vector<RayResult> got;
      const sim::RtlSystemStats st = sys.run_frame(weight_table().data(), tv.frame, tv.rays, got);
      model->begin_frame(tv.frame);
      const auto& seen = sys.lookups();
      ASSERT_EQ(seen.size(), st.fetches);
      size_t hits = 0;
      for (size_t i = 0; i < seen.size(); ++i) {
        ASSERT_EQ(seen[i].hit, model->access(seen[i].block)) << "configuration " << config << ", " << name << " lookup " << i;
        hits += seen[i].hit;
      }
      EXPECT_EQ(hits, st.hits);
      checked += seen.size();
    }
    EXPECT_GT(checked, 20000u);
  }
}

}  // namespace
