// Testbench side of the Visualization Unit (not synthesizable).
#include "vu_tb.hpp"

namespace hls::tb {

void frame_writes(const rbcvr::FrameParams& f, RegWrite out[kFrameWrites]) {
  uint32_t props = 0;
  for (int t = 0; t < kMaterialsHw; ++t) props |= uint32_t(f.materials[t] & 3u) << (2 * t);
  out[0] = {kRegBase, f.base};
  out[1] = {kRegBits, uint32_t(f.map.bx) | uint32_t(f.map.by) << 4 | uint32_t(f.map.bz) << 8};
  out[2] = {kRegThreshold, f.threshold};
  out[3] = {kRegLanding, f.landing_run};
  out[4] = {kRegMaterials, props};
}

void ray_writes(const rbcvr::RayParams& r, uint32_t tag, RegWrite out[kRayWrites]) {
  int k = 0;
  out[k++] = {kRegId, tag};
  out[k++] = {kRegX, r.X};
  out[k++] = {kRegY, r.Y};
  out[k++] = {kRegZ, r.Z};
  out[k++] = {kRegF0, r.F0};
  out[k++] = {kRegCount, uint32_t(r.N & 0xFFFu) | uint32_t(r.octant & 7u) << 12};
  for (int s = 0; s < kSkipEntries; ++s) {
    const uint32_t m = r.m[s];
    const uint8_t a = uint8_t(kRegIncBase + 8 * s);
    // Products modulo the register widths: adding them wraps like the signed step.
    out[k++] = {uint8_t(a + kIncX), m * uint32_t(r.dX)};
    out[k++] = {uint8_t(a + kIncY), m * uint32_t(r.dY)};
    out[k++] = {uint8_t(a + kIncZ), m * uint32_t(r.dZ)};
    out[k++] = {uint8_t(a + kIncF), m * uint32_t(r.dF)};
    out[k++] = {uint8_t(a + kIncM), m};
  }
  out[k++] = {kRegStart, 1};
}

rbcvr::RayResult result_of(const VuOut& o) {
  rbcvr::RayResult r;
  for (int t = 0; t < kMaterialsHw; ++t) r.acc[t] = o.res_acc[t].to_uint();
  r.opaque = uint8_t(o.res_opaque.to_uint());
  r.landed = o.res_landed ? 1 : 0;
  r.count.visited = o.res_count[0].to_uint();
  r.count.empty = o.res_count[1].to_uint();
  r.count.discarded = o.res_count[2].to_uint();
  r.count.below = o.res_count[3].to_uint();
  r.count.full = o.res_count[4].to_uint();
  return r;
}

IdealMemory::IdealMemory(const rbcvr::RbcImage* img, uint32_t base, const Config& cfg)
    : img_(img), base_(base), cfg_(cfg), rng_(cfg.seed * 2654435761u + 12345u) {
  if (cfg_.latency < 1) cfg_.latency = 1;
  if (cfg_.latency + cfg_.max_extra >= kSlots) cfg_.max_extra = kSlots - 1 - cfg_.latency;
}

uint32_t IdealMemory::rand() {
  rng_ ^= rng_ << 13;
  rng_ ^= rng_ >> 17;
  rng_ ^= rng_ << 5;
  return rng_;
}

void IdealMemory::tick(bool req_valid, uint32_t req_addr) {
  valid_[cycle_ % kSlots] = false;
  if (req_valid && ready_q_) {
    ++requests_;
    const uint32_t index = (req_addr - base_) >> 2;
    uint32_t e = 0;
    if ((req_addr - base_) % 4 != 0 || index >= img_->slots.size()) {
      ++bad_;
    } else {
      e = img_->slots[index];
    }
    const int lat = cfg_.latency + (cfg_.max_extra ? int(rand() % uint32_t(cfg_.max_extra + 1)) : 0);
    const uint64_t at = (cycle_ + uint64_t(lat)) % kSlots;
    valid_[at] = true;
    data_[at] = e;
  }
  ready_q_ = cfg_.stall_percent == 0 || int(rand() % 100) >= cfg_.stall_percent;
  ++cycle_;
}

bool run_rays(const rbcvr::RbcImage& img, const uint8_t* weights, const rbcvr::FrameParams& frame,
              const rbcvr::RayParams* rays, size_t n, rbcvr::RayResult* results,
              const IdealMemory::Config& mem_cfg, RunStats* stats, uint64_t max_clocks) {
  Vu vu;
  IdealMemory mem(&img, frame.base, mem_cfg);
  Prom prom(weights);
  RegWrite fw[kFrameWrites];
  frame_writes(frame, fw);
  RegWrite rw[kRayWrites];
  int fi = 0;             // next frame write
  size_t next_ray = 0;    // next ray to load
  int wi = kRayWrites;    // next write of the ray being loaded (kRayWrites: none in progress)
  size_t done = 0;
  uint64_t clocks = 0, raypoints = 0;
  bool errors = false;
  if (max_clocks == 0) max_clocks = 64 + uint64_t(n) * (8u * 4096u + 256u);
  while (done < n) {
    if (clocks >= max_clocks) return false;
    const VuOut o = vu.out();
    VuIn in;
    // Host: frame registers, then each ray's shadow set as soon as it is free.
    if (fi < kFrameWrites) {
      in.wr_valid = true;
      in.wr_addr = fw[fi].addr;
      in.wr_data = fw[fi].data;
      ++fi;
    } else {
      if (wi == kRayWrites && next_ray < n && o.shadow_free) {
        ray_writes(rays[next_ray], uint32_t(next_ray), rw);
        ++next_ray;
        wi = 0;
      }
      if (wi < kRayWrites) {
        in.wr_valid = true;
        in.wr_addr = rw[wi].addr;
        in.wr_data = rw[wi].data;
        ++wi;
      }
    }
    in.req_ready = mem.req_ready();
    in.rsp_valid = mem.rsp_valid();
    in.rsp_data = mem.rsp_data();
    in.prom_data = prom.data();
    in.res_ready = true;
    if (o.res_valid) {
      const uint32_t idx = o.res_id.to_uint();
      rbcvr::RayResult r = result_of(o);
      r.id = rays[idx].id;
      results[idx] = r;
      raypoints += r.count.visited;
      ++done;
    }
    if (o.err_mult_hazard || o.err_protocol) errors = true;
    vu.tick(in);
    mem.tick(o.req_valid, o.req_addr.to_uint());
    prom.tick(o.prom_addr.to_uint());
    ++clocks;
  }
  if (mem.bad_addresses()) errors = true;
  if (stats) {
    stats->clocks = clocks;
    stats->raypoints = raypoints;
    stats->requests = mem.requests();
    stats->errors = errors;
  }
  return true;
}

}  // namespace hls::tb
