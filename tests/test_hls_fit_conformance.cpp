// The "hls-fit" back end (hls::VuFit<2>, the board's VU's HLS twin) on the
// four known-answer frames, as tests/test_vectors_conformance.cpp runs the
// others: results.bin byte for byte with the skip codes as stored, the same
// pixels with them forced to 0; and it refuses what every back end refuses.
#include <gtest/gtest.h>

#include <algorithm>

#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "sim/hls/hls_backend.hpp"
#include "tables/weight_table.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {

class HlsFitConformance : public ::testing::TestWithParam<std::tuple<std::string, int, bool>> {};

TEST_P(HlsFitConformance, BackendReproducesResults) {
  const auto& [frame, latency, strip_skips] = GetParam();
  const std::string dir = test::vectors_dir(frame);
  const TestVectors tv = read_vectors(dir);
  RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  if (strip_skips) img = without_skips(img);
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  auto backend = make_backend("hls-fit", {.threads = 2, .memory_latency = latency});
  EXPECT_EQ(backend->name(), "hls-fit");
  std::vector<RayResult> got;
  const RunStats st = backend->run(setup, tv.rays, got);
  ASSERT_EQ(got.size(), tv.results.size());
  EXPECT_TRUE(st.clocked);
  EXPECT_GT(st.clocks, 0u);
  EXPECT_EQ(st.hits, st.fetches);
  size_t bad = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    RayResult want = tv.results[i];
    if (strip_skips) want.count = got[i].count;  // more raypoints visited, the same pixel
    if (!same_record(got[i], want) && ++bad <= 3)
      ADD_FAILURE() << frame << " ray " << i << " id " << tv.rays[i].id << ": got O=" << int(got[i].opaque)
                    << " visited=" << got[i].count.visited << ", want O=" << int(want.opaque)
                    << " visited=" << want.count.visited;
  }
  EXPECT_EQ(bad, 0u);
  if (!strip_skips) {
    EXPECT_EQ(pack_results(got), read_file(dir + "/results.bin"));
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, HlsFitConformance,
                         ::testing::Combine(::testing::Values("surface", "mip", "mixed", "blend"),
                                            ::testing::Values(1, 2, 5), ::testing::Bool()),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_latency" + std::to_string(std::get<1>(info.param)) +
                                  (std::get<2>(info.param) ? "_noskip" : "_skip");
                         });

TEST(HlsFitBackend, IsRegisteredWithASummary) {
  const auto names = backend_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "hls-fit"), names.end());
  EXPECT_FALSE(backend_summary("hls-fit").empty());
}

TEST(HlsFitBackend, RefusesWhatEveryBackendRefuses) {
  const std::string dir = test::vectors_dir("surface");
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  std::vector<RayParams> rays(tv.rays.begin(), tv.rays.begin() + 4);
  rays[2].N = 0;  // N is 1..4095
  std::vector<RayResult> got;
  auto b = make_backend("hls-fit");
  EXPECT_NE(test::error_of([&] { b->run(setup, rays, got); }), "(no error)");
}

}  // namespace
