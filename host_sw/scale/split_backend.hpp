// A frame's screen blocks over the ranks (image space, sort-last, as IceT
// splits a frame): wraps any back end; each rank runs the rays of its blocks
// (block b goes to rank b mod K, so an empty corner of the screen does not
// leave one rank idle), and rank 0 gathers every result into issue order.
// render() above it is unchanged, so rank 0's image, per-material frames and
// results.bin are byte for byte those of one process. The other ranks hold
// only their own results and write nothing.
//
// Run statistics of a clocked back end: clocks are the slowest rank's (K
// cards working side by side), fetches, hits, misses and bus cycles summed.
#pragma once
#include <memory>

#include "host_sw/backend/vu_backend.hpp"

namespace rbcvr::scale {

class SplitBackend : public VuBackend {
 public:
  SplitBackend(std::unique_ptr<VuBackend> inner, int block);
  std::string name() const override { return inner_->name(); }
  RunStats run(const FrameSetup& setup, const std::vector<RayParams>& rays, std::vector<RayResult>& results) override;

 private:
  std::unique_ptr<VuBackend> inner_;
  int block_;
};

// `inner` as it is in one process; a SplitBackend when there are ranks.
std::unique_ptr<VuBackend> split_over_ranks(std::unique_ptr<VuBackend> inner, int block);

// A trace or waveform path for this rank: rank 0 keeps it, rank R writes
// NAME.rankR.EXT beside it (K ranks must not write one file).
std::string rank_path(const std::string& path);

}  // namespace rbcvr::scale
