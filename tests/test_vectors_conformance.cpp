// The known-answer vectors of tests/data/vectors (docs/design.md section 11):
// encoding and every model's per-ray results must reproduce them byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/file_io.hpp"
#include "sim/hls/hls_backend.hpp"
#include "sim/rtl/all_backends.hpp"
#include "host_sw/formats/nifti_io.hpp"
#include "tests/support.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "tables/weight_table.hpp"

using namespace rbcvr;

TEST(Conformance, EncodingReproducesSceneRbcByteForByte) {
  ShadedScene scene;
  scene.intensity = read_nifti_u8(test::data_path("vectors/shaded.nii.gz"));
  scene.material = read_nifti_u8(test::data_path("vectors/materials.nii.gz"));
  const RbcImage img = encode_rbc(scene, 3);
  const auto expected = read_file(test::data_path("vectors/scene.rbc"));
  const auto got = serialize_rbc(img);
  ASSERT_EQ(got.size(), expected.size());
  size_t first_diff = got.size();
  for (size_t i = 0; i < got.size(); ++i)
    if (got[i] != expected[i]) { first_diff = i; break; }
  EXPECT_EQ(first_diff, got.size()) << "first differing byte at offset " << first_diff;
}

TEST(Conformance, RbcFileRoundTrips) {
  const auto bytes = read_file(test::data_path("vectors/scene.rbc"));
  const RbcImage img = parse_rbc(bytes, "scene.rbc");
  EXPECT_EQ(img.nx, 27);
  EXPECT_EQ(img.ny, 22);
  EXPECT_EQ(img.nz, 19);
  EXPECT_EQ(img.rmax, 3);
  EXPECT_EQ(serialize_rbc(img), bytes);
}

class FrameVectors : public ::testing::TestWithParam<std::tuple<std::string, std::string, bool>> {};

TEST_P(FrameVectors, BackendReproducesResults) {
  const auto& [frame, backend_name, strip_skips] = GetParam();
  const std::string dir = test::vectors_dir(frame);
  const TestVectors tv = read_vectors(dir);
  RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  if (strip_skips) img = without_skips(img);
  ASSERT_FALSE(tv.rays.empty());
  ASSERT_EQ(tv.rays.size(), tv.results.size());
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  auto backend = make_backend(backend_name, {.threads = 2});
  std::vector<RayResult> got;
  backend->run(setup, tv.rays, got);
  ASSERT_EQ(got.size(), tv.results.size());
  // With skip codes forced to 0 the VU visits every raypoint, so `visited` and
  // `empty` grow; what the ray returns (A, O, landed) must not change.
  auto agrees = [&](const RayResult& g, const RayResult& w) {
    if (!strip_skips) return same_record(g, w);
    RayResult pixel = g;
    pixel.count = w.count;
    return same_record(pixel, w) && g.count.visited >= w.count.visited && g.count.empty >= w.count.empty;
  };
  size_t mismatches = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    if (!agrees(got[i], tv.results[i]) && ++mismatches <= 3) {
      ADD_FAILURE() << frame << " ray " << i << " id " << tv.rays[i].id << ": got O=" << int(got[i].opaque)
                    << " A=" << got[i].acc[0] << "," << got[i].acc[1] << "," << got[i].acc[2] << ","
                    << got[i].acc[3] << " landed=" << int(got[i].landed) << " visited=" << got[i].count.visited
                    << " empty=" << got[i].count.empty << "; want O=" << int(tv.results[i].opaque)
                    << " A=" << tv.results[i].acc[0] << "," << tv.results[i].acc[1] << ","
                    << tv.results[i].acc[2] << "," << tv.results[i].acc[3]
                    << " landed=" << int(tv.results[i].landed) << " visited=" << tv.results[i].count.visited
                    << " empty=" << tv.results[i].count.empty;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  if (!strip_skips) {
    EXPECT_EQ(pack_results(got), read_file(dir + "/results.bin"));
  }
}

// Every back end behind the VuBackend interface meets the same vectors: the
// suite runs over the registry's names, so a new back end is tested the day it
// is registered. The RTL ones run in tests/rtl (they need Verilator).
std::vector<std::string> registered_non_rtl_backends() {
  register_all_backends();
  std::vector<std::string> names;
  for (const std::string& n : backend_names())
    if (n.rfind("rtl", 0) != 0) names.push_back(n);
  return names;
}

TEST(Conformance, TheSuiteCoversEveryModelOutsideTheRtl) {
  const auto names = registered_non_rtl_backends();
  for (const char* n : {"golden", "golden-readable", "golden-scalar", "hls", "hls-fit", "hls-system"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

INSTANTIATE_TEST_SUITE_P(AllBackends, FrameVectors,
                         ::testing::Combine(::testing::Values("surface", "mip", "mixed", "blend"),
                                            ::testing::ValuesIn(registered_non_rtl_backends()),
                                            ::testing::Bool()),
                         [](const auto& info) {
                           std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param) +
                                              (std::get<2>(info.param) ? "_noskip" : "_skip");
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });
