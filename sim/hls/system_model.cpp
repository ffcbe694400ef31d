#include "sim/hls/system_model.hpp"

#include <algorithm>

#include "hls/vu.hpp"
#include "hls/vu_fit.hpp"
#include "host_sw/common/error.hpp"
#include "sim/clock_loop.hpp"

namespace rbcvr::sim {
namespace {

// The cache controller and the PCI master as the clock loop's memory side:
// per-unit pending answers (each unit has at most one request outstanding)
// and the bus's next free clock. A request accepted at the edge of clock t is
// answered in clock t + hit_clocks on a hit, and t + fill_clocks on a miss
// when the bus is free (later when a fill is still on the bus). The simple
// controller accepts a request only when no other is pending; with
// hit_under_miss it accepts one every clock; with hit_under_miss and
// host.hit_busy it is the board's controller: a lookup slot free hit_busy
// after each take, and one fill slot (see HostBus).
class CachedPciPorts {
 public:
  CachedPciPorts(const RbcImage& img, const FrameParams& frame, BlockCache& cache, const SystemConfig& cfg,
                 SystemStats& st)
      : img_(img), frame_(frame), cache_(cache), cfg_(cfg), st_(st),
        ray_words_(5 * std::min(int(img.rmax), kMaxRmax) + 9) {}

  void inputs(const hls::VuOut* o, int n, hls::VuIn* in) {
    bool can_accept = true;
    for (int u = 0; u < n; ++u) {
      rsp_valid_[u] = pend_[u].valid && pend_[u].answer_at == now_;
      if (pend_[u].valid && !rsp_valid_[u] && !cfg_.hit_under_miss && cfg_.host.hit_busy == 0) can_accept = false;
    }
    // The board's controller is free again before its answer reaches the unit.
    if (cfg_.host.hit_busy > 0 && now_ < ctrl_free_at_) can_accept = false;
    grant_ = -1;
    if (can_accept) {
      for (int k = 0; k < n; ++k) {
        const int u = (rr_grant_ + k) % n;
        if (o[u].req_valid && !pend_[u].valid) {
          grant_ = u;
          break;
        }
      }
    }
    for (int u = 0; u < n; ++u) {
      in[u].req_ready = grant_ == u;
      in[u].rsp_valid = rsp_valid_[u];
      in[u].rsp_data = pend_[u].element;
    }
  }

  // The host's transactions (HostBus), which hold the bus at the clock they
  // are issued and which the next fill waits behind.
  void host_ray() { hold_bus(cfg_.host.ray_overhead + ray_words_); }
  void host_result() { hold_bus(cfg_.host.result_clocks); }

  void tick(const hls::VuOut* o, int n) {
    for (int u = 0; u < n; ++u)
      if (rsp_valid_[u]) pend_[u].valid = false;
    if (grant_ >= 0) accept(o[grant_], n);
    ++now_;
  }

 private:
  struct Pending {
    bool valid = false;
    uint64_t answer_at = 0;
    uint32_t element = 0;
    uint32_t block = 0;  // pack_block()
    bool fill = false;   // this request's answer is a line fill
  };

  bool board_hum() const { return cfg_.hit_under_miss && cfg_.host.hit_busy > 0; }

  // The board's hit-under-miss controller: the lookup is decided at
  // now + decide_clocks; while the fill slot is busy then, a miss or a hit
  // on the block being filled is taken again when it frees.
  void accept_board(Pending& p, bool hit) {
    uint64_t take = now_;
    const uint64_t decide = now_ + uint64_t(cfg_.host.decide_clocks);
    if (fill_busy_until_ >= decide && (!hit || p.block == fill_block_)) take = fill_busy_until_ + 1;
    ctrl_free_at_ = take + uint64_t(cfg_.host.hit_busy);
    if (hit) {
      p.fill = false;
      p.answer_at = take + uint64_t(cfg_.hit_clocks);
      return;
    }
    start_fill(p, take);
    fill_block_ = p.block;
    fill_busy_until_ = p.answer_at - uint64_t(cfg_.host.fill_release) - 1;
  }

  void accept(const hls::VuOut& o, int n) {
    const uint32_t index = (o.req_addr.to_uint() - frame_.base) >> 2;
    if (index >= img_.slots.size()) throw Error("system model: element address outside the image");
    const BlockCoord b = block_of_cell(o.req_x.to_uint(), o.req_y.to_uint(), o.req_z.to_uint());
    Pending& p = pend_[grant_];
    p.valid = true;
    p.element = img_.slots[index];
    p.block = pack_block(b);
    ++st_.fetches;
    rr_grant_ = (grant_ + 1) % n;
    if (board_hum()) {
      const bool hit = cache_.access(b);
      ++(hit ? st_.hits : st_.misses);
      accept_board(p, hit);
      return;
    }
    if (cache_.access(b)) {
      ++st_.hits;
      p.fill = false;
      p.answer_at = now_ + uint64_t(cfg_.hit_clocks);
      ctrl_free_at_ = now_ + uint64_t(cfg_.host.hit_busy);
      // A hit on a block still on its way over the bus waits for that fill.
      for (int u = 0; u < n; ++u)
        if (u != grant_ && pend_[u].valid && pend_[u].fill && pend_[u].block == p.block &&
            pend_[u].answer_at > p.answer_at)
          p.answer_at = pend_[u].answer_at;
    } else {
      ++st_.misses;
      start_fill(p, now_);
      ctrl_free_at_ = p.answer_at - uint64_t(cfg_.hit_clocks - cfg_.host.hit_busy);
    }
  }

  // A miss taken in clock `take`: its fill starts when the bus is free,
  // holds it fill_hold clocks (all of the fill without one) and answers the
  // unit fill_clocks after its start.
  void start_fill(Pending& p, uint64_t take) {
    p.fill = true;
    const uint64_t start = bus_free_at_ > take ? bus_free_at_ : take;
    const int hold = cfg_.host.fill_hold > 0 ? cfg_.host.fill_hold : cfg_.pci.fill_clocks();
    p.answer_at = start + uint64_t(cfg_.pci.fill_clocks());
    bus_free_at_ = start + uint64_t(hold);
    st_.bus_clocks += uint64_t(hold);
  }

  void hold_bus(int clocks) {
    if (clocks <= 0) return;
    bus_free_at_ = (bus_free_at_ > now_ ? bus_free_at_ : now_) + uint64_t(clocks);
    st_.host_bus_clocks += uint64_t(clocks);
  }

  const RbcImage& img_;
  const FrameParams& frame_;
  BlockCache& cache_;
  const SystemConfig& cfg_;
  SystemStats& st_;
  Pending pend_[kMaxUnits];
  bool rsp_valid_[kMaxUnits] = {false, false};
  int grant_ = -1, rr_grant_ = 0;
  int ray_words_;  // data words of a ray burst: the skip table's entries 0..rmax and the ray
  uint64_t now_ = 0, bus_free_at_ = 0, ctrl_free_at_ = 0;
  uint64_t fill_busy_until_ = 0;  // the board's fill slot: the last clock it is busy
  uint32_t fill_block_ = 0;       // ... the block it fills
};


template <class Unit>
SystemStats run_units(const RbcImage& img, const uint8_t* weights, const FrameParams& frame,
                      const std::vector<RayParams>& rays, BlockCache& cache, const SystemConfig& cfg,
                      std::vector<RayResult>* results) {
  SystemStats st;
  CachedPciPorts ports(img, frame, cache, cfg, st);
  Unit vu[kMaxUnits];
  std::vector<RayResult> local;
  std::vector<RayResult>& out = results ? *results : local;
  out.assign(rays.size(), RayResult{});
  const LoopStats ls = run_clocked(vu, cfg.vus, ports, weights, frame, rays.data(), rays.size(), out.data(),
                                   clock_limit(rays.size(), 2 * uint64_t(cfg.pci.fill_clocks() + cfg.hit_clocks + 8)));
  if (!ls.finished) throw Error("system model: the frame did not finish");
  st.clocks = ls.clocks;
  st.raypoints = ls.raypoints;
  st.errors = ls.errors;
  for (int u = 0; u < kMaxUnits; ++u) st.vu_busy_clocks[u] = ls.busy_clocks[u];
  return st;
}

}  // namespace

SystemConfig SystemConfig::board(int vus) {
  SystemConfig c;
  c.unit = SystemUnit::kBoard;
  c.vus = vus;
  c.hit_clocks = kBoardHitClocks;
  c.pci.cache_write += kBoardFillExtra;
  c.host.ray_overhead = kBoardRayOverhead;
  c.host.result_clocks = kBoardResultClocks;
  c.host.fill_hold = kBoardFillHold;
  c.host.hit_busy = kBoardHitBusy;
  c.hit_under_miss = true;
  c.host.decide_clocks = kBoardDecideClocks;
  c.host.fill_release = kBoardFillRelease;
  return c;
}

SystemStats run_system(const RbcImage& img, const uint8_t* weights, const FrameParams& frame,
                       const std::vector<RayParams>& rays, BlockCache& cache, const SystemConfig& cfg,
                       std::vector<RayResult>* results) {
  if (cfg.vus < 1 || cfg.vus > kMaxUnits) throw Error("system model: 1 or 2 units");
  if (cfg.hit_clocks < 1 || cfg.pci.fill_clocks() < 1) throw Error("system model: latencies must be >= 1");
  cache.begin_frame(frame);
  if (cfg.unit == SystemUnit::kBoard) return run_units<hls::VuFit<2>>(img, weights, frame, rays, cache, cfg, results);
  return run_units<hls::Vu>(img, weights, frame, rays, cache, cfg, results);
}

}  // namespace rbcvr::sim
