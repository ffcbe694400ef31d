// The clocked system model (not synthesizable).
#include "vu_system.hpp"

#include "error.hpp"
#include "vu.hpp"
#include "vu_tb.hpp"

namespace hls {
namespace {

constexpr int kMaxVus = 2;

// The cache controller and the PCI master, as per-unit pending answers (each
// unit has at most one request outstanding) and the bus's next free clock.
// A request accepted at the edge of clock t is answered in clock t + hit_clocks
// on a hit, and t + fill_clocks on a miss when the bus is free (later when a
// fill is still on the bus). The simple controller accepts a request only when
// no other is pending; with hit_under_miss it accepts one every clock.
struct Pending {
  bool valid = false;
  uint64_t answer_at = 0;
  uint32_t element = 0;
  uint32_t block = 0;
  bool fill = false;  // this request's answer is a line fill
};

uint32_t key_of(const rbcvr::BlockCoord& b) { return (b.x & 0xFFu) | (b.y & 0xFFu) << 8 | (b.z & 0xFFu) << 16; }

}  // namespace

SystemStats run_system(const rbcvr::RbcImage& img, const uint8_t* weights, const rbcvr::FrameParams& frame,
                       const std::vector<rbcvr::RayParams>& rays, rbcvr::BlockCache& cache,
                       const SystemConfig& cfg, std::vector<rbcvr::RayResult>* results) {
  if (cfg.vus < 1 || cfg.vus > kMaxVus) throw rbcvr::Error("vu_system: 1 or 2 units");
  if (cfg.hit_clocks < 1 || cfg.pci.fill_clocks() < 1) throw rbcvr::Error("vu_system: latencies must be >= 1");
  cache.begin_frame(frame);
  const int nv = cfg.vus;
  Vu vu[kMaxVus];
  tb::Prom prom[kMaxVus] = {tb::Prom(weights), tb::Prom(weights)};
  tb::RegWrite writes[kMaxVus][tb::kFrameWrites + tb::kRayWrites];
  int write_pos[kMaxVus], write_end[kMaxVus];
  for (int u = 0; u < nv; ++u) {
    tb::frame_writes(frame, writes[u]);
    write_pos[u] = 0;
    write_end[u] = tb::kFrameWrites;
  }
  if (results) results->assign(rays.size(), rbcvr::RayResult{});
  Pending pend[kMaxVus];
  uint64_t bus_free_at = 0;
  SystemStats st;
  size_t next_ray = 0, done = 0;
  int rr_ray = 0, rr_grant = 0;
  const uint64_t limit = 1000 + uint64_t(rays.size()) * (4096u * uint64_t(cfg.pci.fill_clocks() + 4) * 2);
  uint64_t now = 0;
  for (; done < rays.size(); ++now) {
    if (now > limit) throw rbcvr::Error("vu_system: the frame did not finish");
    VuOut o[kMaxVus];
    for (int u = 0; u < nv; ++u) o[u] = vu[u].out();

    // Host: hand the next ray to a unit whose shadow registers are free, in turn.
    for (int k = 0; k < nv && next_ray < rays.size(); ++k) {
      const int u = (rr_ray + k) % nv;
      if (write_pos[u] == write_end[u] && o[u].shadow_free) {
        tb::ray_writes(rays[next_ray], uint32_t(next_ray), writes[u]);
        write_pos[u] = 0;
        write_end[u] = tb::kRayWrites;
        ++next_ray;
        rr_ray = (u + 1) % nv;
        break;
      }
    }

    // Controller outputs for this clock.
    bool rsp_valid[kMaxVus] = {false, false};
    bool can_accept = true;
    for (int u = 0; u < nv; ++u) {
      rsp_valid[u] = pend[u].valid && pend[u].answer_at == now;
      if (pend[u].valid && !rsp_valid[u] && !cfg.hit_under_miss) can_accept = false;
    }
    int grant = -1;
    if (can_accept) {
      for (int k = 0; k < nv; ++k) {
        const int u = (rr_grant + k) % nv;
        if (o[u].req_valid && !pend[u].valid) {
          grant = u;
          break;
        }
      }
    }

    for (int u = 0; u < nv; ++u) {
      VuIn in;
      if (write_pos[u] < write_end[u]) {
        in.wr_valid = true;
        in.wr_addr = writes[u][write_pos[u]].addr;
        in.wr_data = writes[u][write_pos[u]].data;
        ++write_pos[u];
      }
      in.req_ready = grant == u;
      in.rsp_valid = rsp_valid[u];
      in.rsp_data = pend[u].element;
      in.prom_data = prom[u].data();
      in.res_ready = true;
      if (o[u].res_valid) {
        const uint32_t idx = o[u].res_id.to_uint();
        rbcvr::RayResult r = tb::result_of(o[u]);
        r.id = rays[idx].id;
        st.raypoints += r.count.visited;
        if (results) (*results)[idx] = r;
        ++done;
      }
      if (o[u].err_mult_hazard || o[u].err_protocol) st.errors = true;
      if (!o[u].idle) ++st.vu_busy_clocks[u];
      vu[u].tick(in);
      prom[u].tick(o[u].prom_addr.to_uint());
    }

    // Controller edge.
    for (int u = 0; u < nv; ++u)
      if (rsp_valid[u]) pend[u].valid = false;
    if (grant >= 0) {
      const uint32_t addr = o[grant].req_addr.to_uint();
      const uint32_t index = (addr - frame.base) >> 2;
      if (index >= img.slots.size()) throw rbcvr::Error("vu_system: element address outside the image");
      const rbcvr::BlockCoord b = rbcvr::block_of_cell(o[grant].req_x.to_uint(), o[grant].req_y.to_uint(),
                                                       o[grant].req_z.to_uint());
      Pending& p = pend[grant];
      p.valid = true;
      p.element = img.slots[index];
      p.block = key_of(b);
      ++st.fetches;
      rr_grant = (grant + 1) % nv;
      if (cache.access(b)) {
        ++st.hits;
        p.fill = false;
        p.answer_at = now + uint64_t(cfg.hit_clocks);
        // A hit on a block still on its way over the bus waits for that fill.
        for (int u = 0; u < nv; ++u)
          if (u != grant && pend[u].valid && pend[u].fill && pend[u].block == p.block && pend[u].answer_at > p.answer_at)
            p.answer_at = pend[u].answer_at;
      } else {
        ++st.misses;
        p.fill = true;
        const uint64_t start = bus_free_at > now ? bus_free_at : now;
        p.answer_at = start + uint64_t(cfg.pci.fill_clocks());
        bus_free_at = p.answer_at;
        st.bus_clocks += uint64_t(cfg.pci.fill_clocks());
      }
    }
  }
  st.clocks = now;
  return st;
}

}  // namespace hls
