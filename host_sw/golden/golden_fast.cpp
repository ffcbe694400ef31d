#include "host_sw/golden/golden_fast.hpp"

#include <algorithm>
#include <atomic>

#include "host_sw/common/error.hpp"
#include "host_sw/common/parallel.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "tables/weight_table.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define RBCVR_LANES16 1
#endif

namespace rbcvr {

FastImage make_fast_image(const RbcImage& img) {
  FastImage f;
  f.slots = img.slots.data();
  f.bx = img.map.bx;
  f.by = img.map.by;
  f.bz = img.map.bz;
  for (uint32_t v = 0; v < 256; ++v) {
    // AddressMap::omega is linear in bits: each axis's share is omega of
    // that coordinate alone (the others 0). Bit 0 of x never matters.
    f.ox[v] = img.map.omega(v, 0, 0);
    f.oy[v] = img.map.omega(0, v, 0);
    f.oz[v] = img.map.omega(0, 0, v);
  }
  return f;
}

namespace {

inline uint32_t address(const FastImage& img, uint32_t px, uint32_t py, uint32_t pz) {
  return img.ox[px >> kFracBits] | img.oy[py >> kFracBits] | img.oz[pz >> kFracBits];
}

// golden_ray with the changes listed in golden_fast.hpp. The weight look-up is
// left out where it cannot change anything: C lies in Cu - dC .. Cu (because
// (W*dC + 128) >> 8 <= dC for W <= 255), so Cu < T is below the threshold and
// Cu - dC >= T above it; and once an opaque ray has landed, a raypoint whose
// largest possible I does not exceed O only counts as full.
RayResult one_ray(const FastImage& img, const uint8_t* weights, const FrameParams& f, const RayParams& r) {
  constexpr uint32_t kAhead = 6;
  RayResult o;
  o.id = r.id;
  uint32_t px = r.X & kPositionMask, py = r.Y & kPositionMask, pz = r.Z & kPositionMask, fq = r.F0;
  int32_t remaining = r.N;
  const uint32_t shift = 8 + 3 * (r.octant & 7u);
  uint32_t ix[kSkipCodes], iy[kSkipCodes], iz[kSkipCodes], iF[kSkipCodes];
  for (int k = 0; k < kSkipCodes; ++k) {
    ix[k] = r.m[k] * uint32_t(r.dX);
    iy[k] = r.m[k] * uint32_t(r.dY);
    iz[k] = r.m[k] * uint32_t(r.dZ);
    iF[k] = r.m[k] * uint32_t(r.dF);
  }
  const uint32_t ax = kAhead * uint32_t(r.dX), ay = kAhead * uint32_t(r.dY), az = kAhead * uint32_t(r.dZ);
  const uint32_t thr = f.threshold;
  const int32_t landing = int32_t(f.landing_run) + 1;
  RayCounters n;
  while (remaining > 0) {
    // Fetch the element kAhead raypoints on, assuming no skip (inside objects,
    // where the fetches cost most, that is where the ray will be).
    __builtin_prefetch(&img.slots[address(img, (px + ax) & kPositionMask, (py + ay) & kPositionMask,
                                          (pz + az) & kPositionMask)]);
    const uint32_t e = img.slots[address(img, px, py, pz)];
    ++n.visited;
    uint32_t s = 0;
    if (element::empty(e)) {
      s = (e >> shift) & 7u;
      ++n.empty;
    } else {
      const uint32_t t = element::tag(e);
      const uint8_t prop = f.materials[t];
      const uint32_t cu = element::cu(e), dc = element::dc(e);
      const uint32_t cue = (fq >> 8) & 0xFFu;
      if (prop != kOpaque && prop != kTranslucent) {
        ++n.discarded;
      } else if (cu < thr) {
        ++n.below;
      } else if (prop == kOpaque && o.landed && cu >= dc && cu - dc >= thr && mul8r(cu, cue) <= o.opaque) {
        ++n.full;
      } else {
        int32_t c = int32_t(cu);
        if (dc) {
          const uint32_t x0 = (px >> kFracBits) & 1u;
          const uint32_t a = (px >> 12) & 0xFu, b = (py >> 12) & 0xFu, g = (pz >> 12) & 0xFu;
          c -= int32_t(mul8r(weights[weight_address(element::corners(e, x0), a, b, g)], dc));
        }
        if (c < int32_t(thr)) {
          ++n.below;
        } else {
          ++n.full;
          const uint32_t i = mul8r(uint32_t(c), cue);
          if (prop == kTranslucent) {
            o.acc[t] = sat_add(o.acc[t], i);
          } else {
            if (i > o.opaque) o.opaque = uint8_t(i);
            if (!o.landed) {
              o.landed = 1;
              if (landing < remaining) remaining = landing;
            }
          }
        }
      }
    }
    px = (px + ix[s]) & kPositionMask;
    py = (py + iy[s]) & kPositionMask;
    pz = (pz + iz[s]) & kPositionMask;
    fq += iF[s];
    const int32_t step = int32_t(r.m[s]);
    remaining = remaining > step ? remaining - step : 0;
  }
  o.count = n;
  return o;
}

// Rays handed out in batches of consecutive rays to the kernels on each host
// thread. The host issues rays screen block by screen block, row by row, so a
// batch is a strip of the screen whose rays share cache blocks: one thread
// taking long strips finds in its own cache most of what the previous block
// fetched (measured: twice as fast as batches of half a block, which put
// neighbouring rays on different cores). Batches shrink as the frame runs out
// (guided scheduling), so no thread idles long at the end.
class RayQueue {
 public:
  RayQueue(size_t n, int threads, size_t min_batch) : n_(n), parts_(2 * size_t(threads)), min_(min_batch) {}
  // [begin, end) of the next batch; false (and both untouched) once every ray is handed out.
  bool claim(size_t& begin, size_t& end) {
    size_t b = next_.load(std::memory_order_relaxed);
    for (;;) {
      if (b >= n_) return false;
      const size_t size = std::max(min_, (n_ - b) / parts_);
      const size_t e = std::min(n_, b + size);
      if (next_.compare_exchange_weak(b, e, std::memory_order_relaxed)) {
        begin = b;
        end = e;
        return true;
      }
    }
  }

 private:
  const size_t n_, parts_, min_;
  std::atomic<size_t> next_{0};
};

void scalar_rays(const FastImage& img, const uint8_t* weights, const FrameParams& f, const RayParams* rays,
                 RayResult* results, RayQueue& queue) {
  size_t b, e;
  while (queue.claim(b, e))
    for (size_t i = b; i < e; ++i) results[i] = one_ray(img, weights, f, rays[i]);
}

#ifdef RBCVR_LANES16
// Lane groups in flight per thread: 2 measured best of 1 to 4 (one group
// leaves the gather's latency exposed; more spill more state).
constexpr int kLaneGroups = 2;

// Sixteen rays in the sixteen 32-bit lanes of AVX-512 registers: a lane
// group. Per lane the arithmetic is one_ray's, step for step (masks stand for
// its branches); the state a lane does not touch this step is kept by masked
// operations. When a lane's ray ends, its result is written and the next ray
// loaded into that lane alone. Several groups advance in turn, so that the
// element fetches of one overlap the arithmetic of the others: each group's
// step waits on its own fetch, the loop's critical path.
struct LaneGroup {
  static constexpr int kW = 16;
  // In registers while the group runs.
  __m512i v_px, v_py, v_pz, v_fq, v_rem, v_shift, v_dx, v_dy, v_dz, v_df;
  __m512i v_opq, v_emp, v_dis, v_bel, v_ful, v_acc[kMaterials];
  __mmask16 active, landed, ended;  // ended: lanes whose result is not yet written
  int parity = 0;
  // Memory side: a new ray's registers are loaded from here, results spilled here.
  alignas(64) uint32_t px[kW], py[kW], pz[kW], fq[kW], rem[kW], shift[kW];
  alignas(64) uint32_t dx[kW], dy[kW], dz[kW], df[kW];
  alignas(64) uint32_t ax[kW], ay[kW], az[kW];  // kAhead * m[0] * d: the prefetch distance
  alignas(64) uint32_t m[kSkipCodes][kW];       // m[s] of lane l at [s][l]
  alignas(64) uint32_t opq[kW], emp[kW], dis[kW], bel[kW], ful[kW], acc[kMaterials][kW];
  uint32_t ray[kW];
};

// Everything up to pop_options (the lambdas included) may use AVX-512; it is
// only called where the CPU has it (fast_kernel_available).
// GCC 12's AVX-512 intrinsics start from _mm512_undefined_epi32 (a
// self-initialised variable), which -Wmaybe-uninitialized reports falsely.
#pragma GCC push_options
#pragma GCC target("avx512f")
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// weight_entry (tables/weight_table.cpp) computed in the lanes instead of
// gathered from the 1 MiB table, which competes with the image for the cache.
// With wx0 = 31 - 2a, wx1 = 2a + 1 (likewise y with b, z with g) and corner
// c = 4 ax + 2 az + ay counted where bit c of D8 is 0,
//   N = sum_ax wx[ax] * T(ax),  T(ax) = sum_az wz[az] * S(ax, az),
//   S(ax, az) = sum_ay [bit c clear] wy[ay],   W = min(255, (N + 64) >> 7).
// Every S is at most 32, T at most 1024, N at most 32768, so two of them share
// a lane in 16-bit halves and one 32-bit multiply forms a two-term dot product
// in its upper half, with nothing carried in from the lower one:
//   (lo + hi << 16) * (v + u << 16) = lo * v + (lo * u + hi * v) << 16 (mod 2^32)
// where lo * v < 2^16. Per-lane constants come from in-register tables indexed
// by 4-bit fields (vpermd looks at the index's low 4 bits only).
struct WeightConsts {
  __m512i keep;  // [n]: byte k (k < 4) 0xFF where bit k of n is 0 (a corner of omega_l)
  __m512i wy4;   // [b]: bytes wy0, wy1, wy0, wy1
  __m512i w01;   // [u]: (2u + 1) | (31 - 2u) << 16, for z and for x
  __m512i lo8, hi16, half;
};

inline WeightConsts weight_consts() {
  alignas(64) uint32_t keep[16], wy4[16], w01[16];
  for (uint32_t u = 0; u < 16; ++u) {
    keep[u] = 0;
    for (uint32_t k = 0; k < 4; ++k)
      if (!(u & (1u << k))) keep[u] |= 0xFFu << (8 * k);
    const uint32_t lo = 31 - 2 * u, hi = 2 * u + 1;
    wy4[u] = lo | hi << 8 | lo << 16 | hi << 24;
    w01[u] = hi | lo << 16;
  }
  return WeightConsts{_mm512_load_si512(keep), _mm512_load_si512(wy4), _mm512_load_si512(w01),
                      _mm512_set1_epi32(0x00FF00FF), _mm512_set1_epi32(int(0xFFFF0000u)),
                      _mm512_set1_epi32(64 << 16)};
}

// weight_entry(weight_address(element::corners(e, X0), a, b, g)) per lane, from
// the element and the 8.16 positions (X0 = bit 16 of px; a, b, g = bits 15:12).
inline __m512i weight16(const WeightConsts& k, __m512i e, __m512i px, __m512i py, __m512i pz) {
  const __m512i x0x4 = _mm512_and_si512(_mm512_srli_epi32(px, 14), _mm512_set1_epi32(4));
  const __m512i d_lo = _mm512_srlv_epi32(e, _mm512_add_epi32(x0x4, _mm512_set1_epi32(16)));  // D8 in bits 7:0
  const __m512i wy = _mm512_permutexvar_epi32(_mm512_srli_epi32(py, 12), k.wy4);
  // ax = 0 from D8 bits 3:0, ax = 1 from bits 7:4. Bytes: [az ay] = [00, 01, 10, 11].
  const __m512i q0 = _mm512_and_si512(_mm512_permutexvar_epi32(d_lo, k.keep), wy);
  const __m512i q1 = _mm512_and_si512(_mm512_permutexvar_epi32(_mm512_srli_epi32(d_lo, 4), k.keep), wy);
  // S(ax, 0) | S(ax, 1) << 16.
  const __m512i s0 = _mm512_and_si512(_mm512_add_epi32(q0, _mm512_srli_epi32(q0, 8)), k.lo8);
  const __m512i s1 = _mm512_and_si512(_mm512_add_epi32(q1, _mm512_srli_epi32(q1, 8)), k.lo8);
  // T(ax) in the upper half: S(ax, 0) * wz0 + S(ax, 1) * wz1.
  const __m512i wz = _mm512_permutexvar_epi32(_mm512_srli_epi32(pz, 12), k.w01);
  const __m512i t0 = _mm512_mullo_epi32(s0, wz), t1 = _mm512_mullo_epi32(s1, wz);
  // T(0) | T(1) << 16, then N = T(0) * wx0 + T(1) * wx1 in the upper half.
  const __m512i t = _mm512_or_si512(_mm512_srli_epi32(t0, 16), _mm512_and_si512(t1, k.hi16));
  const __m512i wx = _mm512_permutexvar_epi32(_mm512_srli_epi32(px, 12), k.w01);
  const __m512i nn = _mm512_mullo_epi32(t, wx);
  // (N + 64) >> 7 from N << 16 plus a lower half below 2^16 (N + 64 < 2^16).
  return _mm512_min_epu32(_mm512_srli_epi32(_mm512_add_epi32(nn, k.half), 23), _mm512_set1_epi32(255));
}

template <uint32_t kAhead, bool kArithmeticWeights, bool kAllOpaque, int kGroups>
void lanes16(const FastImage& img, const uint8_t* weights, const FrameParams& f, const RayParams* rays,
             RayResult* results, RayQueue& queue) {
  const WeightConsts wk = weight_consts();
  size_t next = 0, end = 0;  // the batch of rays claimed from the queue
  // Puts the next ray with N > 0 into lane l of g's memory side (rays of N = 0
  // visit nothing: their result is written at once). False if none is left.
  auto take = [&](LaneGroup& g, int l) {
    for (;; ++next) {
      if (next == end && !queue.claim(next, end)) return false;
      const RayParams& r = rays[next];
      if (r.N == 0) {
        RayResult o;
        o.id = r.id;
        results[next] = o;
        continue;
      }
      g.px[l] = r.X & kPositionMask;
      g.py[l] = r.Y & kPositionMask;
      g.pz[l] = r.Z & kPositionMask;
      g.fq[l] = r.F0;
      g.rem[l] = r.N;
      g.shift[l] = 8 + 3 * (r.octant & 7u);
      g.dx[l] = uint32_t(r.dX);
      g.dy[l] = uint32_t(r.dY);
      g.dz[l] = uint32_t(r.dZ);
      g.df[l] = uint32_t(r.dF);
      g.ax[l] = kAhead * r.m[0] * uint32_t(r.dX);
      g.ay[l] = kAhead * r.m[0] * uint32_t(r.dY);
      g.az[l] = kAhead * r.m[0] * uint32_t(r.dZ);
      for (int k = 0; k < kSkipCodes; ++k) g.m[k][l] = r.m[k];
      g.ray[l] = uint32_t(next++);
      return true;
    }
  };
  // The result of lane l, from the spilled accumulators and counters.
  auto finish = [&](const LaneGroup& g, int l) {
    RayResult& o = results[g.ray[l]];
    o = RayResult{};
    o.id = rays[g.ray[l]].id;
    for (int t = 0; t < kMaterials; ++t) o.acc[t] = g.acc[t][l];
    o.opaque = uint8_t(g.opq[l]);
    o.landed = (g.landed >> l) & 1u;
    // Every visited raypoint is in exactly one of the four classes.
    o.count = RayCounters{g.emp[l] + g.dis[l] + g.bel[l] + g.ful[l], g.emp[l], g.dis[l], g.bel[l], g.ful[l]};
  };

  const __m512i one = _mm512_set1_epi32(1), zero = _mm512_setzero_si512();
  const __m512i ff = _mm512_set1_epi32(0xFF), pos_mask = _mm512_set1_epi32(int(kPositionMask));
  const __m512i thr = _mm512_set1_epi32(f.threshold);
  const __m512i landing = _mm512_set1_epi32(int32_t(f.landing_run) + 1);
  const __m512i acc_max = _mm512_set1_epi32(int(kAccMax)), round = _mm512_set1_epi32(128);
  const __m512i props = _mm512_setr_epi32(f.materials[0], f.materials[1], f.materials[2], f.materials[3], 0, 0, 0,
                                          0, 0, 0, 0, 0, 0, 0, 0, 0);
  // Omega (AddressMap::omega) from the 8.16 positions:
  //   X[bx-1:1] << 2 | Y[by-1:1] << (bx+1) | Z[bz-1:1] << (bx+by) | Z[0] << 1 | Y[0].
  const int bx = img.bx, by = img.by;
  const __m512i xm = _mm512_set1_epi32(int(((1u << (bx - 1)) - 1) << 2));
  const __m512i ym = _mm512_set1_epi32(int(((1u << (by - 1)) - 1) << (bx + 1)));
  const __m512i zm = _mm512_set1_epi32(int(((1u << (img.bz - 1)) - 1) << (bx + by)));
  const unsigned ysh = unsigned(16 - bx), zsh = unsigned(17 - bx - by);  // bx, by <= 8
  const __m512i two = _mm512_set1_epi32(2), four = _mm512_set1_epi32(4), seven = _mm512_set1_epi32(7);
  auto omega = [&](__m512i x, __m512i y, __m512i z) {
    return _mm512_or_si512(
        _mm512_or_si512(_mm512_and_si512(_mm512_srli_epi32(x, 15), xm),
                        _mm512_and_si512(_mm512_srl_epi32(y, _mm_cvtsi32_si128(int(ysh))), ym)),
        _mm512_or_si512(_mm512_or_si512(_mm512_and_si512(_mm512_srl_epi32(z, _mm_cvtsi32_si128(int(zsh))), zm),
                                        _mm512_and_si512(_mm512_srli_epi32(z, 15), two)),
                        _mm512_and_si512(_mm512_srli_epi32(y, 16), one)));
  };
  const uint32_t* slots = img.slots;

  // The registers of the lanes in `fresh` from their new rays (take wrote
  // them to memory), the accumulators and counters of the lanes in `ended`
  // cleared: only those lanes change.
  auto reload = [&](LaneGroup& g, __mmask16 ended, __mmask16 fresh) {
    g.landed &= __mmask16(~ended);
    g.active |= fresh;
    g.v_px = _mm512_mask_load_epi32(g.v_px, fresh, g.px);
    g.v_py = _mm512_mask_load_epi32(g.v_py, fresh, g.py);
    g.v_pz = _mm512_mask_load_epi32(g.v_pz, fresh, g.pz);
    g.v_fq = _mm512_mask_load_epi32(g.v_fq, fresh, g.fq);
    g.v_rem = _mm512_mask_load_epi32(g.v_rem, fresh, g.rem);
    g.v_shift = _mm512_mask_load_epi32(g.v_shift, fresh, g.shift);
    g.v_dx = _mm512_mask_load_epi32(g.v_dx, fresh, g.dx);
    g.v_dy = _mm512_mask_load_epi32(g.v_dy, fresh, g.dy);
    g.v_dz = _mm512_mask_load_epi32(g.v_dz, fresh, g.dz);
    g.v_df = _mm512_mask_load_epi32(g.v_df, fresh, g.df);
    const __mmask16 keep = __mmask16(~ended);
    g.v_opq = _mm512_maskz_mov_epi32(keep, g.v_opq);
    g.v_emp = _mm512_maskz_mov_epi32(keep, g.v_emp);
    g.v_dis = _mm512_maskz_mov_epi32(keep, g.v_dis);
    g.v_bel = _mm512_maskz_mov_epi32(keep, g.v_bel);
    g.v_ful = _mm512_maskz_mov_epi32(keep, g.v_ful);
    for (int t = 0; t < kMaterials; ++t) g.v_acc[t] = _mm512_maskz_mov_epi32(keep, g.v_acc[t]);
  };
  // Lanes whose ray ended this step give their result and take the next ray.
  auto refill = [&](LaneGroup& g, __mmask16 ended) {
    _mm512_store_si512(g.opq, g.v_opq);
    _mm512_store_si512(g.emp, g.v_emp);
    _mm512_store_si512(g.dis, g.v_dis);
    _mm512_store_si512(g.bel, g.v_bel);
    _mm512_store_si512(g.ful, g.v_ful);
    for (int t = 0; t < kMaterials; ++t) _mm512_store_si512(g.acc[t], g.v_acc[t]);
    __mmask16 fresh = 0;
    for (__mmask16 e = ended; e; e &= __mmask16(e - 1)) {
      const int l = __builtin_ctz(e);
      finish(g, l);
      if (take(g, l)) fresh |= __mmask16(1u << l);
    }
    reload(g, ended, fresh);
  };

  // One raypoint of every active lane of g: one_ray's loop body.
  auto advance = [&](LaneGroup& g) {
    const __mmask16 active = g.active;
    // Step 1: the element of each active lane's cell.
    const __m512i e = _mm512_mask_i32gather_epi32(zero, active, omega(g.v_px, g.v_py, g.v_pz), slots, 4);
    if constexpr (kAhead > 0) {
      // Touch the elements kAhead raypoints on (assuming no skip, as inside
      // objects, where the fetches cost most), so that they are cached by then.
      alignas(64) uint32_t ahead[LaneGroup::kW];
      _mm512_store_si512(ahead, omega(_mm512_and_si512(_mm512_add_epi32(g.v_px, _mm512_load_si512(g.ax)), pos_mask),
                                      _mm512_and_si512(_mm512_add_epi32(g.v_py, _mm512_load_si512(g.ay)), pos_mask),
                                      _mm512_and_si512(_mm512_add_epi32(g.v_pz, _mm512_load_si512(g.az)), pos_mask)));
      const int h = (g.parity ^= 8);
      for (int l = h; l < h + 8; ++l) __builtin_prefetch(slots + ahead[l]);
    }
    // Step 2: classify and process.
    const __m512i cu = _mm512_and_si512(e, ff);
    const __mmask16 is_empty = _mm512_mask_cmpeq_epi32_mask(active, cu, zero);
    const __mmask16 filled = active & ~is_empty;
    g.v_emp = _mm512_mask_add_epi32(g.v_emp, is_empty, g.v_emp, one);
    if (filled) {
      const __m512i t = _mm512_and_si512(_mm512_srli_epi32(e, 28), _mm512_set1_epi32(3));
      __mmask16 opaque = filled, transl = 0, valid = filled;
      if constexpr (!kAllOpaque) {
        const __m512i prop = _mm512_permutexvar_epi32(t, props);
        opaque = _mm512_mask_cmpeq_epi32_mask(filled, prop, one);
        transl = _mm512_mask_cmpeq_epi32_mask(filled, prop, two);
        valid = opaque | transl;
        g.v_dis = _mm512_mask_add_epi32(g.v_dis, filled & ~valid, g.v_dis, one);
      }
      const __m512i dc = _mm512_and_si512(_mm512_srli_epi32(e, 8), ff);
      const __mmask16 below1 = _mm512_mask_cmplt_epu32_mask(valid, cu, thr);
      // All sixteen lanes share the weight computation, so (unlike one_ray)
      // there is nothing to gain from sorting out raypoints that need none.
      const __mmask16 work = valid & ~below1;
      __mmask16 below = below1;
      if (work) {
        __m512i c = cu;
        const __mmask16 weighted = _mm512_mask_cmpneq_epi32_mask(work, dc, zero);
        if (weighted) {
          __m512i w;
          if constexpr (kArithmeticWeights) {
            w = weight16(wk, e, g.v_px, g.v_py, g.v_pz);
          } else {
            // A = D8 << 12 | g << 8 | b << 4 | a; D8 = D >> (4 * X0) (element::corners).
            const __m512i x0x4 = _mm512_and_si512(_mm512_srli_epi32(g.v_px, 14), four);
            const __m512i d8 = _mm512_and_si512(_mm512_srlv_epi32(e, _mm512_add_epi32(x0x4, _mm512_set1_epi32(16))), ff);
            const __m512i addr = _mm512_or_si512(
                _mm512_or_si512(_mm512_slli_epi32(d8, 12), _mm512_and_si512(_mm512_srli_epi32(g.v_pz, 4), _mm512_set1_epi32(0xF00))),
                _mm512_or_si512(_mm512_and_si512(_mm512_srli_epi32(g.v_py, 8), _mm512_set1_epi32(0xF0)),
                                _mm512_and_si512(_mm512_srli_epi32(g.v_px, 12), _mm512_set1_epi32(0xF))));
            // Bytes are gathered as the aligned word holding them (never past the table's end).
            const __m512i word = _mm512_mask_i32gather_epi32(zero, weighted, _mm512_andnot_si512(_mm512_set1_epi32(3), addr),
                                                             weights, 1);
            w = _mm512_and_si512(
                _mm512_srlv_epi32(word, _mm512_slli_epi32(_mm512_and_si512(addr, _mm512_set1_epi32(3)), 3)), ff);
          }
          const __m512i wdc = _mm512_srli_epi32(_mm512_add_epi32(_mm512_mullo_epi32(w, dc), round), 8);
          c = _mm512_mask_sub_epi32(c, weighted, cu, wdc);
        }
        const __mmask16 below2 = _mm512_mask_cmplt_epi32_mask(work, c, thr);
        const __mmask16 hit = work & ~below2;
        below |= below2;
        g.v_ful = _mm512_mask_add_epi32(g.v_ful, hit, g.v_ful, one);
        if (hit) {
          const __m512i cue = _mm512_and_si512(_mm512_srli_epi32(g.v_fq, 8), ff);
          const __m512i i = _mm512_srli_epi32(_mm512_add_epi32(_mm512_mullo_epi32(c, cue), round), 8);
          const __mmask16 hit_t = hit & transl;
          if (hit_t)
            for (int k = 0; k < kMaterials; ++k) {
              const __mmask16 mk = _mm512_mask_cmpeq_epi32_mask(hit_t, t, _mm512_set1_epi32(k));
              g.v_acc[k] = _mm512_mask_min_epu32(g.v_acc[k], mk, _mm512_add_epi32(g.v_acc[k], i), acc_max);
            }
          const __mmask16 hit_o = hit & opaque;
          g.v_opq = _mm512_mask_max_epu32(g.v_opq, hit_o, g.v_opq, i);
          const __mmask16 lands = hit_o & ~g.landed;
          g.landed |= lands;
          g.v_rem = _mm512_mask_min_epi32(g.v_rem, lands, g.v_rem, landing);
        }
      }
      g.v_bel = _mm512_mask_add_epi32(g.v_bel, below, g.v_bel, one);
    }
    // Step 3: advance by m[s] raypoints: m[0] where the lane is not empty (s = 0).
    __m512i step = _mm512_load_si512(g.m[0]);
    if (is_empty) {
      // m[s] by a tree of blends on the bits of s: a few cycles on the loop's
      // critical path, where a gather would take tens.
      const __m512i s = _mm512_maskz_and_epi32(is_empty, _mm512_srlv_epi32(e, g.v_shift), seven);
      const __mmask16 b0 = _mm512_test_epi32_mask(s, one), b1 = _mm512_test_epi32_mask(s, two),
                      b2 = _mm512_test_epi32_mask(s, four);
      const __m512i m01 = _mm512_mask_mov_epi32(step, b0, _mm512_load_si512(g.m[1]));
      const __m512i m23 = _mm512_mask_mov_epi32(_mm512_load_si512(g.m[2]), b0, _mm512_load_si512(g.m[3]));
      const __m512i m45 = _mm512_mask_mov_epi32(_mm512_load_si512(g.m[4]), b0, _mm512_load_si512(g.m[5]));
      const __m512i m67 = _mm512_mask_mov_epi32(_mm512_load_si512(g.m[6]), b0, _mm512_load_si512(g.m[7]));
      step = _mm512_mask_mov_epi32(_mm512_mask_mov_epi32(m01, b1, m23), b2, _mm512_mask_mov_epi32(m45, b1, m67));
    }
    g.v_px = _mm512_and_si512(_mm512_add_epi32(g.v_px, _mm512_mullo_epi32(step, g.v_dx)), pos_mask);
    g.v_py = _mm512_and_si512(_mm512_add_epi32(g.v_py, _mm512_mullo_epi32(step, g.v_dy)), pos_mask);
    g.v_pz = _mm512_and_si512(_mm512_add_epi32(g.v_pz, _mm512_mullo_epi32(step, g.v_dz)), pos_mask);
    g.v_fq = _mm512_add_epi32(g.v_fq, _mm512_mullo_epi32(step, g.v_df));
    g.v_rem = _mm512_max_epi32(_mm512_sub_epi32(g.v_rem, step), zero);
    g.active = _mm512_mask_cmpgt_epi32_mask(active, g.v_rem, zero);
    // A refill costs nearly as much for one lane as for several: wait for four
    // (measured best of 1-4). An ended lane's result no longer changes: its
    // accumulators, counters and flags are updated only under masks within
    // `active`, and its remaining count stays 0.
    g.ended |= active & ~g.active;
    if (__builtin_popcount(g.ended) >= 4 || (!g.active && g.ended)) {
      refill(g, g.ended);
      g.ended = 0;
    }
  };

  LaneGroup groups[kGroups];
  bool any = false;
  for (LaneGroup& g : groups) {
    g.landed = g.active = g.ended = 0;
    g.v_px = g.v_py = g.v_pz = g.v_fq = g.v_rem = g.v_shift = zero;
    g.v_dx = g.v_dy = g.v_dz = g.v_df = g.v_opq = g.v_emp = g.v_dis = g.v_bel = g.v_ful = zero;
    for (int t = 0; t < kMaterials; ++t) g.v_acc[t] = zero;
    __mmask16 fresh = 0;
    for (int l = 0; l < LaneGroup::kW; ++l)
      if (take(g, l)) fresh |= __mmask16(1u << l);
    // Lanes left without a ray are never active, so their memory side is never read.
    reload(g, 0xFFFF, fresh);
    any |= g.active != 0;
  }
  while (any) {
    any = false;
    for (LaneGroup& g : groups)
      if (g.active) {
        advance(g);
        any = true;
      }
  }
}
#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif

}  // namespace

bool fast_kernel_available(FastKernel kernel) {
  switch (kernel) {
    case FastKernel::kAuto:
    case FastKernel::kScalar:
      return true;
    case FastKernel::kLanes16:
#ifdef RBCVR_LANES16
      return __builtin_cpu_supports("avx512f");
#else
      return false;
#endif
  }
  return false;
}

namespace {
FastKernel resolve(FastKernel k) {
  if (k != FastKernel::kAuto) return k;
  static const FastKernel best = fast_kernel_available(FastKernel::kLanes16) ? FastKernel::kLanes16 : FastKernel::kScalar;
  return best;
}
}  // namespace

// For tests/test_golden_fast.cpp, which declares it: weight16 on n values
// addr[i] = weight_address(D8, a, b, g), each once with X0 = 0 and once with
// X0 = 1 (out[2i], out[2i + 1]), the other bits of the inputs junk. False (and
// nothing written) where the vector kernel is not built or the CPU lacks it.
#ifdef RBCVR_LANES16
#pragma GCC push_options
#pragma GCC target("avx512f")
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
namespace {
void weight16_lanes(const uint32_t* addr, uint8_t* out, size_t n) {
  const WeightConsts k = weight_consts();
  for (size_t i = 0; i < n; i += 8) {
    alignas(64) uint32_t e[16], px[16], py[16], pz[16], w[16];
    for (int l = 0; l < 16; ++l) {
      const size_t j = i + size_t(l / 2);
      const uint32_t a = j < n ? addr[j] : 0, x0 = uint32_t(l & 1);
      const uint32_t d8 = (a >> 12) & 0xFFu, junk = ~a & 0xFu;
      e[l] = 0x5AA5u | (x0 ? d8 << 20 | junk << 16 : d8 << 16 | junk << 24) | 0x30000000u;
      px[l] = (a & 0xFu) << 12 | x0 << 16 | 0x00AA0FFFu;
      py[l] = ((a >> 4) & 0xFu) << 12 | 0x00CD0FFFu;
      pz[l] = ((a >> 8) & 0xFu) << 12 | 0x00EF0FFFu;
    }
    _mm512_store_si512(w, weight16(k, _mm512_load_si512(e), _mm512_load_si512(px), _mm512_load_si512(py),
                                   _mm512_load_si512(pz)));
    for (int l = 0; l < 16; ++l)
      if (i + size_t(l / 2) < n) out[2 * i + size_t(l)] = uint8_t(w[l]);
  }
}
}  // namespace
#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif

bool weight16_for_test(const uint32_t* addr, uint8_t* out, size_t n) {
#ifdef RBCVR_LANES16
  if (!fast_kernel_available(FastKernel::kLanes16)) return false;
  weight16_lanes(addr, out, n);
  return true;
#else
  (void)addr, (void)out, (void)n;
  return false;
#endif
}

const char* fast_kernel_name(FastKernel kernel) {
  return resolve(kernel) == FastKernel::kLanes16 ? "lanes16 (AVX-512)" : "scalar";
}

void fast_golden_rays(const FastImage& img, const uint8_t* weights, const FrameParams& f, const RayParams* rays,
                      RayResult* results, size_t n, int threads, FastKernel kernel) {
  kernel = resolve(kernel);
  if (!fast_kernel_available(kernel)) throw Error(std::string("golden: kernel ") + fast_kernel_name(kernel) + " is not available on this CPU");
  threads = std::max(1, std::min(resolve_threads(threads), int((n + 63) / 64)));  // no pool for a handful of rays
  // Down to 64 rays: a screen block, two lane groups' worth.
  RayQueue queue(n, threads, 64);
  parallel_for(size_t(threads), threads, [&](size_t) {
#ifdef RBCVR_LANES16
    if (kernel == FastKernel::kLanes16) {
      // Four raypoints ahead measured best on ch2 (0 to 8 tried; 0 is 1.4x slower on the surface).
      // The PROM's own table is computed in the lanes (weight16); any other is gathered.
      // Where every material is opaque (the surface and MIP defaults) the
      // property look-up and the translucent path are compiled out.
      const bool all_opaque = std::all_of(f.materials, f.materials + kMaterials, [](uint8_t p) { return p == kOpaque; });
      if (weights == weight_table().data())
        return all_opaque ? lanes16<4, true, true, kLaneGroups>(img, weights, f, rays, results, queue)
                          : lanes16<4, true, false, kLaneGroups>(img, weights, f, rays, results, queue);
      return all_opaque ? lanes16<4, false, true, kLaneGroups>(img, weights, f, rays, results, queue)
                        : lanes16<4, false, false, kLaneGroups>(img, weights, f, rays, results, queue);
    }
#endif
    scalar_rays(img, weights, f, rays, results, queue);
  }, 1);
}

}  // namespace rbcvr
