// The accelerator's read-only code-element cache (paper section 6.3, docs/design.md
// section 10) and, for comparison, other organisations of the same capacity.
// A cache line holds one cache block: 4 elements, 2x2x2 cells, addressed by
// its block coordinates (cell coordinates >> 1).
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "host_sw/common/params.hpp"
#include "host_sw/formats/vu_types.hpp"

namespace rbcvr {

enum class CacheKind {
  kNone,           // every access is a line fill
  kManhattan,      // the paper's: direct mapped by Manhattan distance to the MDRP
  kDirectAddress,  // direct mapped by memory address (block index mod lines)
  kLru,            // fully associative, least recently used
  // Direct mapped by the block coordinates x | y << 7 | z << 14 XOR-folded
  // into the index's bits: a tag store in the cache SRAM, which holds
  // thousands of lines where the XC4013's CLB RAM holds 384 tags.
  kHashed,
};

struct BlockCoord {
  uint32_t x = 0, y = 0, z = 0;  // block coordinates
};

class BlockCache {
 public:
  virtual ~BlockCache() = default;
  // Looks up the block; on a miss the block is filled. Returns true on a hit.
  virtual bool access(const BlockCoord& b) = 0;
  // Clears the valid bits (once per loaded volume, not per frame).
  virtual void invalidate() = 0;
  // Per-frame state such as the MDRP; keeps the contents.
  virtual void begin_frame(const FrameParams& frame) = 0;
  virtual std::string name() const = 0;
};

std::unique_ptr<BlockCache> make_cache(CacheKind kind, int lines = kCacheLines);
CacheKind parse_cache_kind(const std::string& name);  // "none", "manhattan", "address", "lru", "hash"

// The inverse of parse_cache_kind, and every kind in a fixed order (for sweeps).
std::string cache_kind_name(CacheKind kind);
inline constexpr CacheKind kAllCacheKinds[] = {CacheKind::kNone, CacheKind::kManhattan,
                                               CacheKind::kDirectAddress, CacheKind::kLru, CacheKind::kHashed};

// A block's coordinates in one word, x | y << 8 | z << 16 (block coordinates
// are at most 127), for keys and traces; unpack_block is its inverse.
inline constexpr uint32_t pack_block(const BlockCoord& b) { return (b.x & 0xFFu) | (b.y & 0xFFu) << 8 | (b.z & 0xFFu) << 16; }
inline constexpr BlockCoord unpack_block(uint32_t k) { return {k & 0xFFu, (k >> 8) & 0xFFu, (k >> 16) & 0xFFu}; }

// The block coordinates of the block holding cell (x, y, z) (docs/design.md section 6).
inline constexpr BlockCoord block_of_cell(uint32_t x, uint32_t y, uint32_t z) { return {x >> 1, y >> 1, z >> 1}; }

// The Manhattan cache's line index: |Xb-Mx| + |Yb-My| + |Zb-Mz|.
inline constexpr uint32_t manhattan_distance(const BlockCoord& b, const uint8_t m[3]) {
  auto d = [](uint32_t u, uint32_t v) { return u > v ? u - v : v - u; };
  return d(b.x, m[0]) + d(b.y, m[1]) + d(b.z, m[2]);
}

// The hashed cache's line index for a cache of 2^bits lines: the 21 bits of
// x | y << 7 | z << 14 cut into bits-wide pieces, XORed together. Neighbours
// in x fall on neighbouring lines and the y and z strides, which collide in
// a power-of-two address map, are spread over the index.
inline constexpr uint32_t hashed_index(const BlockCoord& b, int bits) {
  uint32_t v = (b.x & 0x7Fu) | (b.y & 0x7Fu) << 7 | (b.z & 0x7Fu) << 14, r = 0;
  const uint32_t mask = (1u << bits) - 1;
  for (; v != 0; v >>= bits) r ^= v & mask;
  return r;
}

}  // namespace rbcvr
