#include "host_sw/scale/split_backend.hpp"

#include <cstring>
#include <filesystem>
#include <type_traits>

#include "host_sw/common/error.hpp"
#include "host_sw/scale/work_queue.hpp"
#include "host_sw/scale/world.hpp"

namespace rbcvr::scale {

static_assert(std::is_trivially_copyable_v<RayResult>, "results travel as bytes between ranks of one binary");

SplitBackend::SplitBackend(std::unique_ptr<VuBackend> inner, int block) : inner_(std::move(inner)), block_(block) {
  if (block_ < 1) throw Error("split render: block edge " + std::to_string(block_) + " is not positive");
}

RunStats SplitBackend::run(const FrameSetup& setup, const std::vector<RayParams>& rays,
                           std::vector<RayResult>& results) {
  const int k = size(), me = rank();
  const uint32_t width = setup.frame.width ? setup.frame.width : 1;
  const uint32_t blocks_x = (width + uint32_t(block_) - 1) / uint32_t(block_);
  std::vector<uint32_t> mine;  // indices into rays, issue order kept
  std::vector<RayParams> my_rays;
  for (size_t i = 0; i < rays.size(); ++i) {
    const uint32_t x = rays[i].id % width, y = rays[i].id / width;
    const uint64_t b = uint64_t(y / uint32_t(block_)) * blocks_x + x / uint32_t(block_);
    if (int(b % uint64_t(k)) == me) {
      mine.push_back(uint32_t(i));
      my_rays.push_back(rays[i]);
    }
  }
  test_fault_hook("share of the frame");
  std::vector<RayResult> my_results;
  RunStats st = inner_->run(setup, my_rays, my_results);
  if (my_results.size() != my_rays.size())
    throw Error("backend " + inner_->name() + " returned " + std::to_string(my_results.size()) + " results for " +
                std::to_string(my_rays.size()) + " rays");

  // [count u64][indices u32 x count][RayResult x count]
  std::vector<uint8_t> bytes(8 + mine.size() * (4 + sizeof(RayResult)));
  const uint64_t n = mine.size();
  std::memcpy(bytes.data(), &n, 8);
  std::memcpy(bytes.data() + 8, mine.data(), mine.size() * 4);
  std::memcpy(bytes.data() + 8 + mine.size() * 4, my_results.data(), mine.size() * sizeof(RayResult));
  const auto all = gather_to_root(bytes);

  results.assign(rays.size(), RayResult{});
  if (is_root()) {
    std::vector<bool> filled(rays.size(), false);
    for (size_t r = 0; r < all.size(); ++r) {
      const auto& b = all[r];
      uint64_t cnt = 0;
      if (b.size() < 8) throw Error("split render: rank " + std::to_string(r) + " sent no results");
      std::memcpy(&cnt, b.data(), 8);
      if (b.size() != 8 + cnt * (4 + sizeof(RayResult)))
        throw Error("split render: rank " + std::to_string(r) + " sent " + std::to_string(b.size()) + " bytes");
      for (uint64_t j = 0; j < cnt; ++j) {
        uint32_t idx = 0;
        std::memcpy(&idx, b.data() + 8 + j * 4, 4);
        if (idx >= rays.size() || filled[idx])
          throw Error("split render: rank " + std::to_string(r) + " answered ray " + std::to_string(idx) + " twice or out of range");
        std::memcpy(&results[idx], b.data() + 8 + cnt * 4 + j * sizeof(RayResult), sizeof(RayResult));
        filled[idx] = true;
      }
    }
    for (size_t i = 0; i < rays.size(); ++i)
      if (!filled[i]) throw Error("split render: no rank answered ray " + std::to_string(i));
  } else {
    for (size_t j = 0; j < mine.size(); ++j) results[mine[j]] = my_results[j];
  }
  RunStats total = st;
  total.clocks = max_all(st.clocks);
  total.fetches = sum_all(st.fetches);
  total.hits = sum_all(st.hits);
  total.misses = sum_all(st.misses);
  total.bus_cycles = sum_all(st.bus_cycles);
  return total;
}

std::unique_ptr<VuBackend> split_over_ranks(std::unique_ptr<VuBackend> inner, int block) {
  if (size() == 1) return inner;
  return std::make_unique<SplitBackend>(std::move(inner), block);
}

std::string rank_path(const std::string& path) {
  if (path.empty() || rank() == 0) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + ".rank" + std::to_string(rank()) + p.extension().string())).string();
}

}  // namespace rbcvr::scale
