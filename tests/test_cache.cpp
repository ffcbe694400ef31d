// The cache organisations of cache_model.hpp: the paper's Manhattan cache's
// defining behaviour, and every organisation against an independent
// brute-force simulation of the same access sequence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "host_sw/perf/cache_model.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

FrameParams frame_with_mdrp(int mx, int my, int mz, AddressMap map = {8, 8, 8}) {
  FrameParams f;
  f.map = map;
  f.mdrp[0] = uint8_t(mx);
  f.mdrp[1] = uint8_t(my);
  f.mdrp[2] = uint8_t(mz);
  return f;
}

using Key = std::tuple<uint32_t, uint32_t, uint32_t>;
Key key(const BlockCoord& b) { return {b.x, b.y, b.z}; }

// Brute-force models, written independently of cache_model.cpp: a map from
// line index to the block it holds (direct mapped) and a recency-stamped set (LRU).
struct BruteDirect {
  std::map<uint32_t, Key> lines;
  bool access(uint32_t index, const BlockCoord& b) {
    auto it = lines.find(index);
    if (it != lines.end() && it->second == key(b)) return true;
    lines[index] = key(b);
    return false;
  }
};
struct BruteLru {
  size_t capacity;
  std::map<Key, uint64_t> stamp;
  uint64_t now = 0;
  bool access(const BlockCoord& b) {
    ++now;
    auto it = stamp.find(key(b));
    if (it != stamp.end()) { it->second = now; return true; }
    if (stamp.size() == capacity) {
      auto oldest = stamp.begin();
      for (auto j = stamp.begin(); j != stamp.end(); ++j)
        if (j->second < oldest->second) oldest = j;
      stamp.erase(oldest);
    }
    stamp[key(b)] = now;
    return false;
  }
};

uint32_t brute_manhattan(const BlockCoord& b, const FrameParams& f) {
  return uint32_t(std::abs(int(b.x) - f.mdrp[0]) + std::abs(int(b.y) - f.mdrp[1]) +
                  std::abs(int(b.z) - f.mdrp[2]));
}
uint32_t brute_block_index(const BlockCoord& b, const FrameParams& f) {
  const uint32_t wx = 1u << (f.map.bx - 1), wy = 1u << (f.map.by - 1);
  return (b.z * wy + b.y) * wx + b.x;
}
// x | y << 7 | z << 14 folded by XOR into `bits`-bit pieces, bit by bit.
uint32_t brute_hash(const BlockCoord& b, int lines) {
  int bits = 1;
  while ((1 << bits) < lines) ++bits;
  const uint64_t v = uint64_t(b.x) + (uint64_t(b.y) << 7) + (uint64_t(b.z) << 14);
  uint32_t r = 0;
  for (int i = 0; i < 21; ++i)
    if ((v >> i) & 1u) r ^= 1u << (i % bits);
  return r;
}

// Hits of every organisation over `seq` (frames change MDRP at the given
// positions), counted once by the model and once by brute force.
void expect_matches_brute_force(const std::vector<BlockCoord>& seq, const std::vector<FrameParams>& frames,
                                size_t frame_len, int lines) {
  for (CacheKind kind : kAllCacheKinds) {
    auto cache = make_cache(kind, lines);
    BruteDirect direct;
    BruteLru lru;
    lru.capacity = size_t(lines);
    size_t model_hits = 0, brute_hits = 0;
    for (size_t i = 0; i < seq.size(); ++i) {
      const FrameParams& f = frames[(i / frame_len) % frames.size()];
      if (i % frame_len == 0) cache->begin_frame(f);
      model_hits += cache->access(seq[i]);
      bool hit = false;
      switch (kind) {
        case CacheKind::kNone: break;
        case CacheKind::kManhattan: hit = direct.access(brute_manhattan(seq[i], f) % lines, seq[i]); break;
        case CacheKind::kDirectAddress: hit = direct.access(brute_block_index(seq[i], f) % lines, seq[i]); break;
        case CacheKind::kLru: hit = lru.access(seq[i]); break;
        case CacheKind::kHashed: hit = direct.access(brute_hash(seq[i], lines) % lines, seq[i]); break;
      }
      brute_hits += hit;
    }
    EXPECT_EQ(model_hits, brute_hits) << cache->name();
    if (kind != CacheKind::kNone) {
      EXPECT_GT(model_hits, 0u) << cache->name() << ": no hits, the comparison proves nothing";
    }
  }
}

}  // namespace

TEST(ManhattanCache, RevisitedBlockHits) {
  auto c = make_cache(CacheKind::kManhattan);
  c->begin_frame(frame_with_mdrp(0, 0, 0));
  EXPECT_FALSE(c->access({3, 4, 5}));
  EXPECT_TRUE(c->access({3, 4, 5}));
  EXPECT_FALSE(c->access({3, 4, 6}));  // another distance, another line
  EXPECT_TRUE(c->access({3, 4, 5}));
  EXPECT_TRUE(c->access({3, 4, 6}));
}

TEST(ManhattanCache, SameDistanceEvicts) {
  auto c = make_cache(CacheKind::kManhattan);
  c->begin_frame(frame_with_mdrp(10, 10, 10));
  const BlockCoord a{12, 10, 10}, b{10, 8, 10};  // both at distance 2
  ASSERT_EQ(manhattan_distance(a, frame_with_mdrp(10, 10, 10).mdrp), 2u);
  ASSERT_EQ(manhattan_distance(b, frame_with_mdrp(10, 10, 10).mdrp), 2u);
  EXPECT_FALSE(c->access(a));
  EXPECT_FALSE(c->access(b));
  EXPECT_FALSE(c->access(a));
  EXPECT_FALSE(c->access(b));
  EXPECT_TRUE(c->access(b));
}

TEST(ManhattanCache, InvalidateClearsButNewFrameKeepsContents) {
  auto c = make_cache(CacheKind::kManhattan);
  c->begin_frame(frame_with_mdrp(0, 0, 0));
  EXPECT_FALSE(c->access({1, 2, 3}));
  c->begin_frame(frame_with_mdrp(0, 0, 0));  // valid bits survive a frame
  EXPECT_TRUE(c->access({1, 2, 3}));
  // A moved MDRP maps the block to another line: a miss, though still cached elsewhere.
  c->begin_frame(frame_with_mdrp(1, 0, 0));
  EXPECT_FALSE(c->access({1, 2, 3}));
  c->begin_frame(frame_with_mdrp(0, 0, 0));
  EXPECT_TRUE(c->access({1, 2, 3}));
  c->invalidate();
  EXPECT_FALSE(c->access({1, 2, 3}));
}

TEST(ManhattanCache, LargestVolumeFitsWithoutAliasing) {
  // Blocks of a 256^3 volume lie at distance <= 3*127 = 381 < 384 from any MDRP,
  // so the two extreme corners never share a line.
  auto c = make_cache(CacheKind::kManhattan);
  c->begin_frame(frame_with_mdrp(0, 0, 0));
  EXPECT_EQ(manhattan_distance({127, 127, 127}, frame_with_mdrp(0, 0, 0).mdrp), 381u);
  EXPECT_FALSE(c->access({127, 127, 127}));
  EXPECT_FALSE(c->access({0, 0, 0}));
  EXPECT_TRUE(c->access({127, 127, 127}));
}

TEST(OtherCaches, NoneAlwaysMisses) {
  auto c = make_cache(CacheKind::kNone);
  EXPECT_FALSE(c->access({1, 1, 1}));
  EXPECT_FALSE(c->access({1, 1, 1}));
}

TEST(OtherCaches, AddressCacheAliasesByBlockIndex) {
  auto c = make_cache(CacheKind::kDirectAddress, 4);
  c->begin_frame(frame_with_mdrp(0, 0, 0, AddressMap{4, 4, 4}));  // 8 blocks per row
  EXPECT_FALSE(c->access({0, 0, 0}));  // index 0
  EXPECT_FALSE(c->access({4, 0, 0}));  // index 4 -> line 0, evicts
  EXPECT_FALSE(c->access({0, 0, 0}));
  EXPECT_FALSE(c->access({1, 0, 0}));  // line 1
  EXPECT_TRUE(c->access({0, 0, 0}));
  c->invalidate();
  EXPECT_FALSE(c->access({1, 0, 0}));
}

TEST(OtherCaches, LruEvictsLeastRecent) {
  auto c = make_cache(CacheKind::kLru, 2);
  EXPECT_FALSE(c->access({0, 0, 0}));
  EXPECT_FALSE(c->access({1, 0, 0}));
  EXPECT_TRUE(c->access({0, 0, 0}));   // {1} is now least recent
  EXPECT_FALSE(c->access({2, 0, 0}));  // evicts {1}
  EXPECT_TRUE(c->access({0, 0, 0}));
  EXPECT_FALSE(c->access({1, 0, 0}));
  c->invalidate();
  EXPECT_FALSE(c->access({0, 0, 0}));
}

TEST(OtherCaches, ParseNamesRoundTrip) {
  for (CacheKind k : kAllCacheKinds) {
    EXPECT_EQ(parse_cache_kind(cache_kind_name(k)), k);
    EXPECT_EQ(make_cache(k)->name(), cache_kind_name(k));
  }
  EXPECT_THROW(parse_cache_kind("fifo"), Error);
  EXPECT_THROW(make_cache(CacheKind::kLru, 0), Error);
}

TEST(CacheVsBruteForce, RandomWalks) {
  // Random walks of block coordinates with occasional jumps, over frames with
  // different MDRPs and a small capacity so that every organisation evicts.
  std::mt19937 rng(1234);
  std::vector<BlockCoord> seq;
  BlockCoord p{8, 8, 8};
  for (int i = 0; i < 20000; ++i) {
    auto draw = [&] { return uint32_t(rng() % 16); };
    const uint32_t r = draw();
    if (r == 0) {
      p = {draw(), draw(), draw()};
    } else if (r < 4) {
      p.x = (p.x + 1) % 16;
    } else if (r < 7) {
      p.y = (p.y + 15) % 16;
    } else if (r < 9) {
      p.z = (p.z + 1) % 16;
    }
    seq.push_back(p);
  }
  const AddressMap map{5, 5, 5};
  const std::vector<FrameParams> frames = {frame_with_mdrp(0, 0, 0, map), frame_with_mdrp(15, 3, 7, map),
                                           frame_with_mdrp(8, 8, 8, map)};
  for (int lines : {7, 48, 384}) expect_matches_brute_force(seq, frames, 3000, lines);
}

TEST(CacheVsBruteForce, GoldenRaypointSequence) {
  // The sequence the timing model sees: every raypoint's block from golden_ray's
  // observer, over a ball scene rendered by oblique rays.
  const int n = 40;
  ShadedScene scene{Volume8(n, n, n), Volume8(n, n, n)};
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double r = std::sqrt(double((x - 20) * (x - 20) + (y - 18) * (y - 18) + (z - 21) * (z - 21)));
        if (r < 12) scene.intensity(x, y, z) = uint8_t(100 + int(r * 10));
      }
  const RbcImage img = encode_rbc(scene, 3);
  FrameParams f;
  f.map = img.map;
  f.threshold = 250;  // nothing lands: rays run through the ball
  f.mdrp[0] = 0; f.mdrp[1] = 0; f.mdrp[2] = 0;
  std::vector<BlockCoord> seq;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) {
      RayParams ray;
      ray.X = uint32_t((2 + i) << 16) + 0x4000;
      ray.Y = uint32_t((3 + j) << 16) + 0x8000;
      ray.Z = 1u << 16;
      ray.dX = 0x1800; ray.dY = 0x0800; ray.dZ = 0xF000;
      ray.N = 36;
      ray.F0 = 0xFF00; ray.dF = -0x100;
      ray.octant = octant_of(ray.dX, ray.dY, ray.dZ);
      skip_table(ray.dX, ray.dY, ray.dZ, ray.m);
      golden_ray(img, weight_table().data(), f, ray,
                 [&](const RaypointEvent& ev) { seq.push_back(block_of_cell(ev.x, ev.y, ev.z)); });
    }
  ASSERT_GT(seq.size(), 5000u);
  for (int lines : {16, 384}) expect_matches_brute_force(seq, {f}, seq.size(), lines);
}
