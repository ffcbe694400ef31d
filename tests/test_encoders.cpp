// The alternative encoders that the same VU decodes: each must fill a valid
// element (non-empty, Dc <= Cu), the paper's BTC must stay byte for byte,
// the least-squares encoder must be the least-squares one (checked against
// brute force over all 4096 partitions), and the threshold encoder must put
// exactly the voxels at or above T in the upper group.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "host_sw/preprocess/btc.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/preprocess/encoders_variants.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/formats/rbc_format.hpp"

namespace rbcvr {
namespace {

using Block = std::array<uint8_t, kBlockVoxels>;

std::vector<Block> random_blocks(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Block> out;
  for (int i = 0; i < n; ++i) {
    Block b;
    const int kind = i % 3;  // smooth, two tissues with noise, sparse
    const int base = int(rng() % 200), jump = int(rng() % 55);
    for (int p = 0; p < kBlockVoxels; ++p) {
      if (kind == 0) {
        b[size_t(p)] = uint8_t(base + int(rng() % 20));
      } else if (kind == 1) {
        b[size_t(p)] = uint8_t(std::min(255, (rng() % 2 ? base + jump : base) + int(rng() % 8)));
      } else {
        b[size_t(p)] = uint8_t(rng() % 4 == 0 ? rng() % 256 : 0);
      }
    }
    b[0] = std::max<uint8_t>(b[0], 1);  // every block non-empty
    out.push_back(b);
  }
  return out;
}

// The least squared error of any partition with rounded group means: brute force.
int64_t brute_force_sse(const Block& v) {
  int64_t best = INT64_MAX;
  for (uint32_t upper = 1; upper < (1u << kBlockVoxels); ++upper) {
    int su = 0, nu = 0, sl = 0, nl = 0;
    for (int p = 0; p < kBlockVoxels; ++p) {
      if (upper >> p & 1u) {
        su += v[size_t(p)];
        ++nu;
      } else {
        sl += v[size_t(p)];
        ++nl;
      }
    }
    const int cu = int(std::floor(double(su) / nu + 0.5)), cl = nl ? int(std::floor(double(sl) / nl + 0.5)) : cu;
    int64_t s = 0;
    for (int p = 0; p < kBlockVoxels; ++p) {
      const int d = (upper >> p & 1u) ? cu : cl;
      s += int64_t(d - v[size_t(p)]) * (d - v[size_t(p)]);
    }
    best = std::min(best, s);
  }
  return best;
}

TEST(Encoders, NamesRoundTripAndUnknownIsRefused) {
  for (const auto& n : encoder_names()) EXPECT_EQ(encoder_name(parse_encoder(n)), n);
  EXPECT_THROW(parse_encoder("jpeg"), std::exception);
  EXPECT_EQ(parse_encoder("btc"), EncoderKind::kBtc);
}

TEST(Encoders, BtcKindIsThePapersBtcBitForBit) {
  for (const Block& b : random_blocks(3000, 1)) {
    const BtcCode a = btc_encode(b.data()), c = encode_block(EncoderKind::kBtc, b.data(), 40);
    ASSERT_EQ(a.cu, c.cu);
    ASSERT_EQ(a.dc, c.dc);
    ASSERT_EQ(a.decision, c.decision);
  }
}

TEST(Encoders, EveryKindFillsAValidNonEmptyElement) {
  std::vector<Block> blocks = random_blocks(2000, 2);
  Block edge{};
  edge[5] = 1;  // one faint voxel among zeros
  blocks.push_back(edge);
  edge[5] = 255;
  blocks.push_back(edge);
  blocks.push_back(Block{255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255});
  blocks.push_back(Block{0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255});
  for (const auto& n : encoder_names())
    for (const Block& b : blocks) {
      const BtcCode c = encode_block(parse_encoder(n), b.data(), 40);
      ASSERT_GE(c.cu, 1) << n;
      ASSERT_LE(c.dc, c.cu) << n;
      ASSERT_LT(c.decision, 1u << kBlockVoxels) << n;
    }
}

TEST(Encoders, MseIsTheLeastSquaresTwoLevelCode) {
  int64_t sum_mse = 0, sum_btc = 0;
  for (const Block& b : random_blocks(300, 3)) {
    const int64_t m = block_sse(encode_block(EncoderKind::kMse, b.data(), 40), b.data());
    ASSERT_EQ(m, brute_force_sse(b));
    sum_mse += m;
    sum_btc += block_sse(btc_encode(b.data()), b.data());
  }
  EXPECT_LT(sum_mse, sum_btc);  // BTC preserves moments, not the squared error
}

TEST(Encoders, TheBruteForceCheckCatchesAPlantedWrongCode) {
  // The check above must be able to fail: swap the groups of an MSE code.
  const Block b{10, 10, 10, 10, 10, 10, 200, 200, 200, 200, 200, 200};
  BtcCode c = encode_block(EncoderKind::kMse, b.data(), 40);
  EXPECT_EQ(block_sse(c, b.data()), 0);
  c.decision = uint16_t(~c.decision & 0xFFFu);
  EXPECT_NE(block_sse(c, b.data()), brute_force_sse(b));
}

TEST(Encoders, ThresholdSplitsStraddlingBlocksAtT) {
  const int t = 40;
  for (const Block& b : random_blocks(2000, 4)) {
    const BtcCode c = encode_block(EncoderKind::kThreshold, b.data(), t);
    bool above = false, below = false;
    for (uint8_t v : b) (v >= t ? above : below) = true;
    if (!(above && below)) continue;
    for (int p = 0; p < kBlockVoxels; ++p) {
      const int decoded = (c.decision >> p & 1u) ? c.cu : c.cu - c.dc;
      ASSERT_EQ(bool(c.decision >> p & 1u), b[size_t(p)] >= t);
      if (b[size_t(p)] >= t) {
        ASSERT_GE(decoded, t) << "an upper voxel must still land";
      }
    }
  }
}

// The sample metric from its definition: trilinear samples at 1/4 steps over
// x in [0, 2], y and z in [0, 1], decoded against original.
double sampled_error(const BtcCode& c, const Block& v) {
  double s = 0;
  for (int ix = 0; ix <= 8; ++ix)
    for (int iy = 0; iy <= 4; ++iy)
      for (int iz = 0; iz <= 4; ++iz) {
        const double x = ix / 4.0, y = iy / 4.0, z = iz / 4.0;
        double e = 0;
        for (int dx = 0; dx < 3; ++dx)
          for (int dy = 0; dy < 2; ++dy)
            for (int dz = 0; dz < 2; ++dz) {
              const int p = element::voxel_position(dx, dy, dz);
              const double w = std::max(0.0, 1 - std::fabs(x - dx)) * (dy ? y : 1 - y) * (dz ? z : 1 - z);
              const int decoded = (c.decision >> p & 1u) ? c.cu : c.cu - c.dc;
              e += w * (decoded - v[size_t(p)]);
            }
        s += e * e;
      }
  return s;
}

TEST(Encoders, InterpSearchIsNeverWorseThanInterpBetweenTheVoxels) {
  int better = 0;
  double sum_interp = 0, sum_search = 0;
  const std::vector<Block> blocks = random_blocks(2000, 5);
  for (const Block& b : blocks) {
    const BtcCode i = encode_block(EncoderKind::kInterp, b.data(), 40);
    const BtcCode s = encode_block(EncoderKind::kInterpSearch, b.data(), 40);
    const double ei = interp_sample_error(i, b.data()), es = interp_sample_error(s, b.data());
    ASSERT_NEAR(ei, sampled_error(i, b), 1e-6 * (1 + ei));  // the metric is the samples' error
    ASSERT_NEAR(es, sampled_error(s, b), 1e-6 * (1 + es));
    ASSERT_LE(es, ei + 1e-9);
    better += es < ei - 1e-9;
    sum_interp += ei;
    sum_search += es;
  }
  EXPECT_GT(better, int(blocks.size()) / 10) << "the search must find better splits than least squares' in places";
  EXPECT_LT(sum_search, sum_interp);
}

TEST(Encoders, EncodeRbcDefaultIsTheBtcImageAndVariantsKeepTheEmptyElements) {
  PreprocessOptions po;
  po.threads = 1;
  const ShadedScene s = preprocess("synthetic:marschner-lobb:24", po).scene;
  const RbcImage a = encode_rbc(s, 3), b = encode_rbc(s, 3, EncodeOptions{});
  EXPECT_EQ(a.slots, b.slots);
  EncodeOptions eo;
  eo.encoder = EncoderKind::kInterp;
  const RbcImage c = encode_rbc(s, 3, eo);
  ASSERT_EQ(a.slots.size(), c.slots.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.slots.size(); ++i) {
    ASSERT_EQ(element::empty(a.slots[i]), element::empty(c.slots[i]));
    if (element::empty(a.slots[i])) {
      ASSERT_EQ(a.slots[i], c.slots[i]);  // same skip codes
    }
    differ += a.slots[i] != c.slots[i];
  }
  EXPECT_GT(differ, 0u);  // the encoder option reaches the elements
}

}  // namespace
}  // namespace rbcvr
