#include "host_sw/preprocess/encoders_variants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "host_sw/common/error.hpp"
#include "host_sw/formats/rbc_format.hpp"

namespace rbcvr {

namespace {

constexpr const char* kNames[] = {"btc", "mse", "threshold", "interp", "interp-search"};

int round_level(double x) { return int(std::floor(x + 0.5)); }

// The code of a partition (bit p of `upper` set = voxel p upper) with the
// given levels, clamped so the element stays non-empty and Dc <= Cu.
BtcCode make_code(uint16_t upper, int cu, int cl) {
  BtcCode c;
  cu = std::clamp(cu, 1, 255);
  cl = std::clamp(cl, 0, cu);
  c.cu = uint8_t(cu);
  c.dc = uint8_t(cu - cl);
  c.decision = upper;
  return c;
}

// The levels that minimise the voxels' squared error for a partition: the
// group means, rounded.
BtcCode means_code(uint16_t upper, const uint8_t v[kBlockVoxels]) {
  int su = 0, nu = 0, sl = 0, nl = 0;
  for (int p = 0; p < kBlockVoxels; ++p) {
    if (upper >> p & 1u) { su += v[p]; ++nu; }
    else { sl += v[p]; ++nl; }
  }
  if (nu == 0) return make_code(uint16_t((1u << kBlockVoxels) - 1), round_level(double(sl) / nl), 0);
  const int cu = round_level(double(su) / nu);
  return make_code(upper, cu, nl ? round_level(double(sl) / nl) : cu);
}

// Least-squares two-level quantisation of 12 values: in sorted order the
// optimal groups are a prefix and a suffix (1D 2-means), so try every cut
// between distinct values and keep the least squared error.
uint16_t mse_partition(const uint8_t v[kBlockVoxels]) {
  std::array<int, kBlockVoxels> order;
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return v[a] < v[b]; });
  int64_t total = 0, total2 = 0;
  for (int p = 0; p < kBlockVoxels; ++p) { total += v[p]; total2 += int64_t(v[p]) * v[p]; }
  double best = -1;
  int best_cut = 0;
  int64_t prefix = 0;
  for (int k = 1; k < kBlockVoxels; ++k) {
    prefix += v[order[size_t(k - 1)]];
    if (v[order[size_t(k - 1)]] == v[order[size_t(k)]]) continue;
    // SSE = sum v^2 - S_l^2/n_l - S_u^2/n_u; maximise the subtracted part.
    const double gain = double(prefix) * double(prefix) / k +
                        double(total - prefix) * double(total - prefix) / (kBlockVoxels - k);
    if (gain > best) { best = gain; best_cut = k; }
  }
  uint16_t upper = 0;
  for (int k = best_cut; k < kBlockVoxels; ++k) upper |= uint16_t(1u << order[size_t(k)]);
  return upper;  // best_cut 0 (all equal): every voxel upper
}

// Trilinear weights of the 12 voxels at sample points spread over the
// element's two cells (x in [0, 2], y and z in [0, 1]), reduced to their
// Gram matrix G = W^T W: the squared error of the interpolated samples of a
// decoded block d against the original v is (d - v)^T G (d - v).
struct InterpGram {
  double g[kBlockVoxels][kBlockVoxels] = {};
  InterpGram() {
    constexpr int kSteps = 4;  // samples per unit along each axis
    auto hat = [](double t) { return std::max(0.0, 1.0 - std::fabs(t)); };
    for (int ix = 0; ix <= 2 * kSteps; ++ix)
      for (int iy = 0; iy <= kSteps; ++iy)
        for (int iz = 0; iz <= kSteps; ++iz) {
          const double x = double(ix) / kSteps, y = double(iy) / kSteps, z = double(iz) / kSteps;
          double w[kBlockVoxels];
          for (int dx = 0; dx < 3; ++dx)
            for (int dz = 0; dz < 2; ++dz)
              for (int dy = 0; dy < 2; ++dy)
                w[element::voxel_position(dx, dy, dz)] = hat(x - dx) * hat(y - dy) * hat(z - dz);
          for (int p = 0; p < kBlockVoxels; ++p)
            for (int q = 0; q < kBlockVoxels; ++q) g[p][q] += w[p] * w[q];
        }
  }
  double form(const double* a, const double* b) const {
    double s = 0;
    for (int p = 0; p < kBlockVoxels; ++p)
      for (int q = 0; q < kBlockVoxels; ++q) s += a[p] * g[p][q] * b[q];
    return s;
  }
};

const InterpGram& interp_gram() {
  static const InterpGram g;
  return g;
}

// Levels (cl, cu) minimising the interpolated error for the partition:
// decoded = cl * 1 + (cu - cl) * d, a 2x2 least-squares problem in G's metric.
BtcCode interp_code(uint16_t upper, const uint8_t v[kBlockVoxels]) {
  const InterpGram& gram = interp_gram();
  double one[kBlockVoxels], d[kBlockVoxels], val[kBlockVoxels];
  int nu = 0;
  for (int p = 0; p < kBlockVoxels; ++p) {
    one[p] = 1;
    d[p] = upper >> p & 1u;
    val[p] = v[p];
    nu += int(d[p]);
  }
  if (nu == 0 || nu == kBlockVoxels) return means_code(upper, v);
  const double a11 = gram.form(one, one), a12 = gram.form(one, d), a22 = gram.form(d, d);
  const double b1 = gram.form(one, val), b2 = gram.form(d, val);
  const double det = a11 * a22 - a12 * a12;
  if (std::fabs(det) < 1e-12) return means_code(upper, v);
  const double cl = (b1 * a22 - b2 * a12) / det, span = (a11 * b2 - a12 * b1) / det;
  return make_code(upper, round_level(cl + span), round_level(cl));
}

// The interpolated samples' squared error of a code against the voxels, in
// G's metric (what interp_code minimises for a fixed partition).
double interp_error(const BtcCode& c, const uint8_t v[kBlockVoxels]) {
  const InterpGram& gram = interp_gram();
  double e[kBlockVoxels];
  for (int p = 0; p < kBlockVoxels; ++p) e[p] = ((c.decision >> p & 1u) ? c.cu : c.cu - c.dc) - double(v[p]);
  return gram.form(e, e);
}

// interp_code over every two-level split of the sorted values (a prefix lower,
// the rest upper; the least-squares split is one of them), keeping the code
// whose interpolated samples are closest: the split that is best for the
// voxels need not be best for the samples between them. Every split's
// least-squares system and error come from running sums over the upper set
// (G's row sums, G v, and the upper set's block of G), so a split costs
// O(12), not the 12x12 forms interp_code evaluates; the chosen split is then
// coded by interp_code itself, and kept only if it beats interp's own.
BtcCode interp_search_code(const uint8_t v[kBlockVoxels]) {
  const InterpGram& gram = interp_gram();
  std::array<int, kBlockVoxels> order;
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return v[a] < v[b]; });
  double row[kBlockVoxels], gv[kBlockVoxels], a11 = 0, b1 = 0, vgv = 0;
  for (int p = 0; p < kBlockVoxels; ++p) {
    row[p] = gv[p] = 0;
    for (int q = 0; q < kBlockVoxels; ++q) {
      row[p] += gram.g[p][q];
      gv[p] += gram.g[p][q] * v[q];
    }
    a11 += row[p];
    b1 += gv[p];
    vgv += v[p] * gv[p];
  }
  // Upper set U = every voxel; then the smallest leave it one by one.
  double a12 = a11, a22 = a11, b2 = b1;
  uint16_t upper = uint16_t((1u << kBlockVoxels) - 1);
  uint16_t best_upper = 0;
  double best_err = 0;
  for (int k = 1; k < kBlockVoxels; ++k) {
    const int r = order[size_t(k - 1)];
    double in_u = 0;  // sum of G[r][q] over q in U, r still in it
    for (int q = 0; q < kBlockVoxels; ++q)
      if (upper >> q & 1u) in_u += gram.g[r][q];
    a22 -= 2 * in_u - gram.g[r][r];
    a12 -= row[r];
    b2 -= gv[r];
    upper = uint16_t(upper & ~(1u << r));
    if (v[r] == v[order[size_t(k)]]) continue;
    const double det = a11 * a22 - a12 * a12;
    if (std::fabs(det) < 1e-12) continue;
    const double cl = (b1 * a22 - b2 * a12) / det, span = (a11 * b2 - a12 * b1) / det;
    const BtcCode c = make_code(upper, round_level(cl + span), round_level(cl));
    const double lo = c.cu - c.dc, dc = c.dc;  // decoded = lo + dc * [p in U]
    const double err = lo * lo * a11 + 2 * lo * dc * a12 + dc * dc * a22 - 2 * lo * b1 - 2 * dc * b2 + vgv;
    if (best_upper == 0 || err < best_err) best_upper = upper, best_err = err;
  }
  const BtcCode base = interp_code(mse_partition(v), v);
  if (best_upper == 0) return base;
  const BtcCode found = interp_code(best_upper, v);
  return interp_error(found, v) < interp_error(base, v) ? found : base;
}

}  // namespace

EncoderKind parse_encoder(const std::string& name) {
  for (size_t i = 0; i < std::size(kNames); ++i)
    if (name == kNames[i]) return EncoderKind(i);
  std::string all;
  for (const char* n : kNames) all += std::string(all.empty() ? "" : ", ") + n;
  throw Error("unknown encoder '" + name + "' (" + all + ")");
}

std::string encoder_name(EncoderKind kind) { return kNames[size_t(kind)]; }

std::vector<std::string> encoder_names() { return {std::begin(kNames), std::end(kNames)}; }

BtcCode encode_block(EncoderKind kind, const uint8_t v[kBlockVoxels], int threshold) {
  switch (kind) {
    case EncoderKind::kBtc: return btc_encode(v);
    case EncoderKind::kMse: return means_code(mse_partition(v), v);
    case EncoderKind::kInterp: return interp_code(mse_partition(v), v);
    case EncoderKind::kInterpSearch: return interp_search_code(v);
    case EncoderKind::kThreshold: {
      uint16_t upper = 0;
      int nu = 0;
      for (int p = 0; p < kBlockVoxels; ++p)
        if (v[p] >= threshold) { upper |= uint16_t(1u << p); ++nu; }
      if (nu == 0 || nu == kBlockVoxels) return means_code(mse_partition(v), v);
      return means_code(upper, v);
    }
  }
  return btc_encode(v);
}

double interp_sample_error(const BtcCode& c, const uint8_t v[kBlockVoxels]) { return interp_error(c, v); }

int64_t block_sse(const BtcCode& c, const uint8_t v[kBlockVoxels]) {
  int64_t s = 0;
  for (int p = 0; p < kBlockVoxels; ++p) {
    const int d = (c.decision >> p & 1u) ? c.cu : c.cu - c.dc;
    s += int64_t(d - v[p]) * (d - v[p]);
  }
  return s;
}

}  // namespace rbcvr
