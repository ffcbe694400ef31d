// The four cache organisations of cache_model.hpp. All are tag-only models:
// the data is the memory image itself, so a line holds just the block
// coordinates it caches and a valid bit, as the paper's tag RAM does.
#include "host_sw/perf/cache_model.hpp"

#include <list>
#include <unordered_map>
#include <vector>

#include "host_sw/common/error.hpp"

namespace rbcvr {
namespace {

// One tag RAM entry: block coordinates plus a valid bit (22 bits in the paper).
struct Tag {
  BlockCoord b;
  bool valid = false;
  bool matches(const BlockCoord& o) const { return valid && b.x == o.x && b.y == o.y && b.z == o.z; }
};


void check_lines(int lines) {
  if (lines < 1) throw Error("cache: lines " + std::to_string(lines) + " must be at least 1");
}

class NoCache : public BlockCache {
 public:
  bool access(const BlockCoord&) override { return false; }
  void invalidate() override {}
  void begin_frame(const FrameParams&) override {}
  std::string name() const override { return "none"; }
};

// A direct-mapped tag RAM; subclasses choose the index.
class DirectMapped : public BlockCache {
 public:
  explicit DirectMapped(int lines) : tags_(size_t(lines)) {}
  bool access(const BlockCoord& b) override {
    Tag& t = tags_[index(b) % tags_.size()];
    if (t.matches(b)) return true;
    t.b = b;
    t.valid = true;
    return false;
  }
  void invalidate() override {
    for (Tag& t : tags_) t.valid = false;
  }

 protected:
  virtual uint32_t index(const BlockCoord& b) const = 0;

 private:
  std::vector<Tag> tags_;
};

// The paper's cache (section 6.3): indexed by the Manhattan distance to the
// MDRP, so the blocks a ray meets in turn fall on consecutive lines. The MDRP
// moves per frame while the contents stay, which is why a frame can still hit
// lines filled by the previous one only if their distance is unchanged.
class ManhattanCache : public DirectMapped {
 public:
  using DirectMapped::DirectMapped;
  void begin_frame(const FrameParams& f) override {
    for (int i = 0; i < 3; ++i) mdrp_[i] = f.mdrp[i];
  }
  std::string name() const override { return "manhattan"; }

 protected:
  uint32_t index(const BlockCoord& b) const override { return manhattan_distance(b, mdrp_); }

 private:
  uint8_t mdrp_[3] = {0, 0, 0};
};

// The conventional alternative: block index (the element index Omega >> 2)
// modulo the number of lines.
class AddressCache : public DirectMapped {
 public:
  using DirectMapped::DirectMapped;
  void begin_frame(const FrameParams& f) override { map_ = f.map; }
  std::string name() const override { return "address"; }

 protected:
  uint32_t index(const BlockCoord& b) const override {
    return map_.omega(b.x << 1, b.y << 1, b.z << 1) >> 2;
  }

 private:
  // Until the first frame names the volume, assume the largest (256^3) one.
  AddressMap map_{8, 8, 8};
};

// Direct mapped on hashed_index: the index has the fewest bits that
// number every line, and a cache whose size is not a power of two takes it
// modulo the lines (as DirectMapped does).
class HashedCache : public DirectMapped {
 public:
  explicit HashedCache(int lines) : DirectMapped(lines) {
    while (bits_ < 21 && (1 << bits_) < lines) ++bits_;
  }
  void begin_frame(const FrameParams&) override {}
  std::string name() const override { return "hash"; }

 protected:
  uint32_t index(const BlockCoord& b) const override { return hashed_index(b, bits_); }

 private:
  int bits_ = 1;
};

// Fully associative with least-recently-used replacement: the upper bound a
// cache of this capacity can reach without knowing the future.
class LruCache : public BlockCache {
 public:
  explicit LruCache(int lines) : lines_(size_t(lines)) {}
  bool access(const BlockCoord& b) override {
    const uint32_t key = pack_block(b);
    auto it = where_.find(key);
    if (it != where_.end()) {
      order_.splice(order_.begin(), order_, it->second);  // most recent first
      return true;
    }
    if (order_.size() == lines_) {
      where_.erase(order_.back());
      order_.pop_back();
    }
    order_.push_front(key);
    where_[key] = order_.begin();
    return false;
  }
  void invalidate() override {
    order_.clear();
    where_.clear();
  }
  void begin_frame(const FrameParams&) override {}
  std::string name() const override { return "lru"; }

 private:
  size_t lines_;
  std::list<uint32_t> order_;
  std::unordered_map<uint32_t, std::list<uint32_t>::iterator> where_;
};

}  // namespace

std::unique_ptr<BlockCache> make_cache(CacheKind kind, int lines) {
  check_lines(lines);
  switch (kind) {
    case CacheKind::kNone: return std::make_unique<NoCache>();
    case CacheKind::kManhattan: return std::make_unique<ManhattanCache>(lines);
    case CacheKind::kDirectAddress: return std::make_unique<AddressCache>(lines);
    case CacheKind::kLru: return std::make_unique<LruCache>(lines);
    case CacheKind::kHashed: return std::make_unique<HashedCache>(lines);
  }
  throw Error("cache: unknown kind " + std::to_string(int(kind)));
}

CacheKind parse_cache_kind(const std::string& name) {
  for (CacheKind k : kAllCacheKinds)
    if (cache_kind_name(k) == name) return k;
  throw Error("cache: unknown organisation '" + name + "' (known: none, manhattan, address, lru, hash)");
}

std::string cache_kind_name(CacheKind kind) {
  switch (kind) {
    case CacheKind::kNone: return "none";
    case CacheKind::kManhattan: return "manhattan";
    case CacheKind::kDirectAddress: return "address";
    case CacheKind::kLru: return "lru";
    case CacheKind::kHashed: return "hash";
  }
  return "unknown";
}

}  // namespace rbcvr
