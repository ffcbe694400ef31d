// The clocked HLS Visualization Unit against the known-answer vectors and the
// golden model: results.bin byte for byte, and every RayResult field
// (including the five counters results.bin does not carry) equal to golden_ray.
#include <gtest/gtest.h>

#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/golden/golden_vu.hpp"
#include "sim/hls/hls_backend.hpp"
#include "tests/support.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

namespace {

std::string describe(const RayResult& r) {
  return "A=" + std::to_string(r.acc[0]) + "," + std::to_string(r.acc[1]) + "," + std::to_string(r.acc[2]) + "," +
         std::to_string(r.acc[3]) + " O=" + std::to_string(r.opaque) + " landed=" + std::to_string(r.landed) +
         " visited=" + std::to_string(r.count.visited) + " empty=" + std::to_string(r.count.empty) +
         " discarded=" + std::to_string(r.count.discarded) + " below=" + std::to_string(r.count.below) +
         " full=" + std::to_string(r.count.full);
}

class HlsVectors : public ::testing::TestWithParam<std::tuple<std::string, bool>> {
 protected:
};

TEST_P(HlsVectors, MatchesKnownAnswersAndGolden) {
  const auto& [frame, strip_skips] = GetParam();
  const std::string dir = test::vectors_dir(frame);
  const TestVectors tv = read_vectors(dir);
  RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  if (strip_skips) img = without_skips(img);
  ASSERT_FALSE(tv.rays.empty());
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  auto backend = make_backend("hls", {.threads = 2});
  EXPECT_EQ(backend->name(), "hls");
  std::vector<RayResult> got;
  backend->run(setup, tv.rays, got);
  ASSERT_EQ(got.size(), tv.rays.size());
  size_t mismatches = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    const RayResult want = golden_ray(img, weight_table().data(), tv.frame, tv.rays[i]);
    if (!(got[i] == want) && ++mismatches <= 3)
      ADD_FAILURE() << frame << " ray " << i << " id " << tv.rays[i].id << ": hls " << describe(got[i])
                    << "; golden " << describe(want);
  }
  EXPECT_EQ(mismatches, 0u);
  if (!strip_skips) {
    EXPECT_EQ(pack_results(got), read_file(dir + "/results.bin")) << frame << ": results.bin differs";
  } else {
    // Pixels (A, O, landed) equal the known answers with every skip code 0.
    for (size_t i = 0; i < got.size(); ++i) {
      RayResult pixel = tv.results[i];
      pixel.count = got[i].count;
      EXPECT_TRUE(same_record(pixel, got[i])) << frame << " ray " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, HlsVectors,
                         ::testing::Combine(::testing::Values("surface", "mip", "mixed", "blend"), ::testing::Bool()));

// The same frames with a slow, jittery memory that also withholds req_ready:
// the valid/ready ports must make timing irrelevant to the results.
TEST(HlsVectorsSlowMemory, ResultsDoNotDependOnMemoryTiming) {
  for (const std::string frame : {"surface", "mip", "mixed", "blend"}) {
    const std::string dir = test::vectors_dir(frame);
    const TestVectors tv = read_vectors(dir);
    const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
    sim::IdealMemory::Config mem;
    mem.latency = 1;
    mem.max_extra = 20;
    mem.stall_percent = 30;
    mem.seed = 7;
    std::vector<RayResult> got(tv.rays.size());
    sim::UnitRunStats stats;
    ASSERT_TRUE(sim::run_hls_rays(img, weight_table().data(), tv.frame, tv.rays.data(), tv.rays.size(), got.data(),
                                  mem, &stats));
    EXPECT_FALSE(stats.errors) << frame;
    EXPECT_EQ(pack_results(got), read_file(dir + "/results.bin")) << frame;
  }
}

TEST(HlsBackend, RegisteredByName) {
  const auto names = backend_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "hls"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "hls-system"), names.end());
}

// The 12-bit limits are the interface's (check_rays), so every back end refuses.
TEST(Backends, RejectRaysTheCounterCannotHold) {
  const std::string dir = test::vectors_dir("surface");
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  std::vector<RayParams> rays(1, tv.rays[0]);
  for (const std::string& name : backend_names()) {
    std::vector<RayParams> bad = rays;
    bad[0].N = 4096;
    std::vector<RayResult> got;
    EXPECT_EQ(test::error_of([&] { make_backend(name, {.threads = 1})->run(setup, bad, got); }),
              "ray " + std::to_string(bad[0].id) + ": N = 4096 is not 1..4095")
        << name;
    bad[0].N = 10;
    bad[0].m[3] = 0;
    EXPECT_EQ(test::error_of([&] { make_backend(name, {.threads = 1})->run(setup, bad, got); }),
              "ray " + std::to_string(bad[0].id) + ": m[3] = 0 is not 1..4095")
        << name;
  }
}

}  // namespace
