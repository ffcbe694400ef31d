// The RTL back ends behind the VuBackend door on the four known-answer
// frames, as tests/test_vectors_conformance.cpp runs the others: "rtl" (the
// whole card on the PCI bus, two VUs) and "rtl-vu" (the RTL unit alone with
// an ideal memory), results.bin byte for byte with the skip codes as stored,
// the same pixels with them forced to 0.
#include <gtest/gtest.h>

#include <algorithm>

#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "tables/weight_table.hpp"
#include "tests/support.hpp"
#include "tests/rtl/rtl_support.hpp"

using namespace rbcvr;

namespace {

class RtlConformance : public ::testing::TestWithParam<std::tuple<std::string, std::string, bool>> {};

TEST_P(RtlConformance, BackendReproducesResults) {
  const auto& [frame, backend_name, strip_skips] = GetParam();
  const std::string dir = test::vectors_dir(frame);
  const TestVectors tv = read_vectors(dir);
  RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  if (strip_skips) img = without_skips(img);
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  auto backend = make_backend(backend_name, {.threads = 2, .vus = 2, .seed = 5});
  EXPECT_EQ(backend->name(), backend_name);
  std::vector<RayResult> got;
  const RunStats st = backend->run(setup, tv.rays, got);
  ASSERT_EQ(got.size(), tv.results.size());
  EXPECT_TRUE(st.clocked);
  EXPECT_GT(st.clocks, 0u);
  EXPECT_EQ(st.hits + st.misses, st.fetches);
  if (backend_name == "rtl") {
    EXPECT_GT(st.misses, 0u);
    EXPECT_GT(st.bus_cycles, 0u);
  }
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

// Over the registry's RTL names, so a new RTL back end is tested the day it is
// registered.

INSTANTIATE_TEST_SUITE_P(RtlBackends, RtlConformance,
                         ::testing::Combine(::testing::Values("surface", "mip", "mixed", "blend"),
                                            ::testing::ValuesIn(test::registered_rtl_backends()), ::testing::Bool()),
                         [](const auto& info) {
                           std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param) +
                                              (std::get<2>(info.param) ? "_noskip" : "_skip");
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(RtlConformance, BackendsAreRegisteredWithSummaries) {
  const auto names = backend_names();
  for (const char* n : {"rtl", "rtl-vu"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_FALSE(backend_summary(n).empty()) << n;
  }
}

TEST(RtlConformance, TheRtlBackendRefusesWhatEveryBackendRefuses) {
  const std::string dir = test::vectors_dir("surface");
  const TestVectors tv = read_vectors(dir);
  const RbcImage img = read_rbc(resolve_rbc_path(dir, tv));
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  std::vector<RayParams> rays(tv.rays.begin(), tv.rays.begin() + 4);
  rays[2].N = 0;  // N is 1..4095
  std::vector<RayResult> got;
  for (const char* n : {"rtl", "rtl-vu"}) {
    auto b = make_backend(n);
    EXPECT_NE(test::error_of([&] { b->run(setup, rays, got); }), "(no error)") << n;
  }
}

}  // namespace
