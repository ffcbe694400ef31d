#include "sim/rtl/rtl_backend.hpp"

#include <memory>
#include <string>

#include "host_sw/common/error.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "host_sw/common/file_io.hpp"
#include "sim/chunked_backend.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "sim/rtl/rtl_vu.hpp"

namespace rbcvr {
namespace {

// The whole card. The system (and so the cache's contents) lives as long as
// the back end; a new memory image is loaded into host memory and makes the
// next frame invalidate the cache, once per volume as the paper says.
class RtlSystemBackend : public VuBackend {
 public:
  explicit RtlSystemBackend(const BackendOptions& o) {
    opt_.card = sim::parse_rtl_card(o.card);
    opt_.vus = o.vus;
    opt_.seed = o.seed;
    opt_.trace_path = o.trace_path;
    opt_.faults = o.faults;
    opt_.interrupts = !o.poll;
    opt_.host_latency_timer = o.host_latency_timer;
    opt_.hit_under_miss = o.hit_under_miss;
    opt_.fill_queue = o.fill_queue;
    timeline_path_ = o.timeline_path;
    if (!timeline_path_.empty()) opt_.timeline_bucket = o.timeline_bucket ? o.timeline_bucket : kDefaultTimelineBucket;
    if (o.progress) {
      opt_.progress_every = 1u << 22;
      opt_.progress = [f = o.progress](const sim::RtlProgress& p) { f(p.clocks, p.rays_done, p.rays_total); };
    }
  }
  std::string name() const override { return "rtl"; }
  RunStats run(const FrameSetup& setup, const std::vector<RayParams>& rays, std::vector<RayResult>& results) override {
    check_frame(setup);
    check_rays(rays);
    if (!sys_) {
      sys_ = std::make_unique<sim::RtlSystem>(opt_);
      loaded_ = nullptr;
    }
    if (setup.image != loaded_ || setup.image->slots.data() != loaded_slots_) {
      sys_->load_volume(*setup.image);
      loaded_ = setup.image;
      loaded_slots_ = setup.image->slots.data();
    }
    sim::RtlSystemStats s;
    try {
      s = sys_->run_frame(setup.weights, setup.frame, rays, results);
    } catch (...) {
      sys_.reset();  // a failed frame leaves the bus in no known state
      throw;
    }
    // The frame over time: one file a frame (the last frame's stays).
    if (!timeline_path_.empty()) write_file_atomic(timeline_path_, sim::timeline_json(s.timeline));
    RunStats st = RunStats::of_card(s.clocks, s.fetches, s.hits, s.misses, s.bus.busy());
    st.raypoints = s.raypoints;
    st.counters = {{"bus_fills", s.bus.fills},
                   {"bus_ray_writes", s.bus.ray_writes},
                   {"bus_result_reads", s.bus.result_reads},
                   {"bus_polls", s.bus.polls},
                   {"bus_other", s.bus.other},
                   {"bus_idle", s.bus.idle},
                   {"fill_wait_clocks", s.fill_wait_clocks},
                   {"vu0_idle_clocks", s.vu_idle_clocks[0]},
                   {"vu1_idle_clocks", s.vu_idle_clocks[1]},
                   {"vu0_wait_clocks", s.vu_wait_clocks[0]},
                   {"vu1_wait_clocks", s.vu_wait_clocks[1]},
                   {"host_transactions", s.host_transactions},
                   {"memory_retries", s.memory_retries},
                   {"memory_disconnects", s.memory_disconnects},
                   {"memory_wait_states", s.memory_wait_states},
                   {"gnt_removals", s.gnt_removals}};
    return st;
  }

 private:
  sim::RtlSystemOptions opt_;
  std::string timeline_path_;
  std::unique_ptr<sim::RtlSystem> sys_;
  const RbcImage* loaded_ = nullptr;
  const uint32_t* loaded_slots_ = nullptr;
};

}  // namespace

void register_rtl_backends() {
  register_backend("rtl",
                   "the Verilog card under Verilator: 1-2 RTL VUs (--vus), cache controller, PCI unit on a "
                   "simulated PCI bus; reports clocks",
                   [](const BackendOptions& o) -> std::unique_ptr<VuBackend> {
                     return std::make_unique<RtlSystemBackend>(o);
                   });
  register_backend("rtl-vu", "the Verilog VU alone under Verilator with an ideal memory (--memory-latency)",
                   [](const BackendOptions& o) -> std::unique_ptr<VuBackend> {
                     // A seed gives every chunk's unit its own random power-up.
                     const uint32_t seed = o.seed;
                     return sim::make_chunked_backend("rtl-vu", o, [seed](size_t chunk) {
                       sim::RtlVu::Options vo;
                       vo.seed = seed ? seed + uint32_t(chunk) : 0;
                       return sim::RtlVu(vo);
                     });
                   });
}

}  // namespace rbcvr
