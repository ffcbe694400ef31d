// The whole card under bus faults and resets: random host-memory wait
// states, disconnects with and without data, Retry of the card's fills,
// master wait states of the host CPU, GNT# removal with short latency timers,
// several seeds, one VU, two VUs and two with the hit-under-miss cache
// controller: the same results, no ray lost or repeated
// (the harness checks every result's tag against the rays it sent), and the
// monitor sees no violation (it would end the run with an error). A reset
// in mid frame followed by the frame again gives the known answers; a line
// fill the host memory aborts ends the frame with an error instead of a
// hang.
#include <gtest/gtest.h>

#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "tables/weight_table.hpp"
#include "tests/rtl/card_configs.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

struct Frame {
  TestVectors tv;
  RbcImage img;
  std::vector<uint8_t> results_bin;
};

Frame load_frame(const std::string& name) {
  Frame f;
  const std::string dir = test::vectors_dir(name);
  f.tv = read_vectors(dir);
  f.img = read_rbc(resolve_rbc_path(dir, f.tv));
  f.results_bin = read_file(dir + "/results.bin");
  return f;
}

TEST(RtlSystemFaults, BusFaultsChangeNoResult) {
  const Frame f = load_frame("mixed");
  sim::RtlSystemStats clean;
  {
    sim::RtlSystem sys;
    sys.load_volume(f.img);
    std::vector<RayResult> got;
    clean = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got);
  }
  uint64_t retries = 0, disconnects = 0, waits = 0, removals = 0;
  for (int config : test::kCardConfigs) {
    for (uint32_t seed : {1u, 2u, 3u}) {
      sim::RtlSystemOptions opt = test::card_options(config);
      opt.seed = seed + 10 * uint32_t(config);
      opt.faults = true;
      sim::RtlSystem sys(opt);
      sys.load_volume(f.img);
      std::vector<RayResult> got;
      const sim::RtlSystemStats st = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got);
      ASSERT_TRUE(st.finished);
      EXPECT_EQ(pack_results(got), f.results_bin) << "configuration " << config << ", seed " << seed;
      EXPECT_EQ(st.rays, f.tv.rays.size());
      retries += st.memory_retries;
      disconnects += st.memory_disconnects;
      waits += st.memory_wait_states;
      removals += st.gnt_removals;
      // The faults cost time, never correctness.
      if (config == 2) {
        EXPECT_GT(st.clocks, clean.clocks) << "seed " << seed;
      }
    }
  }
  // The faults really happened, every kind of them.
  EXPECT_GT(retries, 100u);
  EXPECT_GT(disconnects, 100u);
  EXPECT_GT(waits, 100u);
  EXPECT_GT(removals, 100u);
}

TEST(RtlSystemFaults, FaultsOnASecondFrameWithAWarmCache) {
  const Frame f = load_frame("blend");
  sim::RtlSystemOptions opt;
  opt.seed = 11;
  opt.faults = true;
  sim::RtlSystem sys(opt);
  sys.load_volume(f.img);
  for (int k = 0; k < 2; ++k) {
    std::vector<RayResult> got;
    sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got);
    EXPECT_EQ(pack_results(got), f.results_bin) << "frame " << k;
  }
}

TEST(RtlSystemFaults, ResetInMidFrameThenTheFrameAgain) {
  const Frame f = load_frame("surface");
  for (int vus : {1, 2}) {
    for (uint64_t stop : {3000u, 17000u}) {
      // The later stop on the k+1 card with hit-under-miss, the earlier on the board.
      sim::RtlSystemOptions opt = test::card_options(stop > 10000 && vus == 2 ? 3 : vus);
      opt.seed = uint32_t(stop) + uint32_t(vus);
      sim::RtlSystem sys(opt);
      sys.load_volume(f.img);
      std::vector<RayResult> got;
      const sim::RtlSystemStats cut = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got, stop);
      ASSERT_FALSE(cut.finished);
      EXPECT_GT(cut.rays, 0u) << "rays must be in flight when the reset comes";
      EXPECT_LT(cut.rays, f.tv.rays.size());
      EXPECT_NE(test::error_of([&] { sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got); })
                    .find("reset() the card first"),
                std::string::npos);
      sys.reset();
      const sim::RtlSystemStats again = sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got);
      ASSERT_TRUE(again.finished);
      EXPECT_EQ(pack_results(got), f.results_bin) << vus << " VUs, reset after " << stop << " clocks";
    }
  }
}

TEST(RtlSystemFaults, AnAbortedLineFillEndsTheFrameWithAnError) {
  const Frame f = load_frame("surface");
  sim::RtlSystemOptions opt;
  // Host memory target-aborts reads of the image's second half.
  opt.abort_begin = uint32_t(f.img.bytes() / 2);
  opt.abort_end = uint32_t(f.img.bytes());
  sim::RtlSystem sys(opt);
  sys.load_volume(f.img);
  std::vector<RayResult> got;
  const std::string e = test::error_of([&] { sys.run_frame(weight_table().data(), f.tv.frame, f.tv.rays, got); });
  EXPECT_NE(e.find("a line fill failed"), std::string::npos) << e;
}

}  // namespace
