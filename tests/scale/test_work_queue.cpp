// The MPI layer in one process (no launcher): the work queue runs every task
// in order on the caller, a throwing task is an outcome rather than the end of
// the run, the test fault hook fires once, and the split render is the back
// end itself. The runs over two ranks are scale_test.sh's.
#include <cstdlib>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "host_sw/common/error.hpp"
#include "host_sw/scale/split_backend.hpp"
#include "host_sw/scale/work_queue.hpp"
#include "host_sw/scale/world.hpp"

namespace rbcvr::scale {
namespace {

TEST(WorkQueue, OneProcessIsAWorldOfOne) {
  EXPECT_EQ(size(), 1);
  EXPECT_EQ(rank(), 0);
  EXPECT_TRUE(is_root());
  EXPECT_FALSE(mpi_active());  // not started by mpirun: MPI is never initialised
  EXPECT_EQ(gather_to_root({1, 2, 3}), (std::vector<std::vector<uint8_t>>{{1, 2, 3}}));
  EXPECT_EQ(sum_all(7), 7u);
}

TEST(WorkQueue, RunsEveryTaskInOrder) {
  std::vector<size_t> done_order;
  QueueOptions o;
  o.on_done = [&](size_t t, const TaskOutcome& out) {
    done_order.push_back(t);
    EXPECT_TRUE(out.ok);
  };
  const auto out = run_queue(5, [](size_t t) { return std::vector<uint8_t>{uint8_t(t * 3)}; }, o);
  ASSERT_EQ(out.size(), 5u);
  for (size_t t = 0; t < 5; ++t) {
    EXPECT_TRUE(out[t].ok);
    EXPECT_EQ(out[t].rank, 0);
    EXPECT_EQ(out[t].payload, std::vector<uint8_t>{uint8_t(t * 3)});
  }
  EXPECT_EQ(done_order, (std::vector<size_t>{0, 1, 2, 3, 4}));
}

TEST(WorkQueue, AThrowingTaskIsNamedAndTheRestRun) {
  const auto out = run_queue(4, [](size_t t) -> std::vector<uint8_t> {
    if (t == 2) throw Error("point 2 is bad");
    return {uint8_t(t)};
  });
  ASSERT_EQ(out.size(), 4u);
  EXPECT_TRUE(out[0].ok && out[1].ok && out[3].ok);
  EXPECT_FALSE(out[2].ok);
  EXPECT_EQ(out[2].error, "point 2 is bad");
  EXPECT_TRUE(out[2].payload.empty());
}

TEST(WorkQueue, TestFaultHookFailsOnlyTheFirstTaskOfItsRank) {
  ASSERT_EQ(setenv("RBCVR_SCALE_TEST_FAULT", "throw:0", 1), 0);
  std::vector<TaskOutcome> out;
  // A fresh thread: the hook fires once per thread.
  std::thread t([&] { out = run_queue(3, [](size_t) { return std::vector<uint8_t>{1}; }); });
  t.join();
  unsetenv("RBCVR_SCALE_TEST_FAULT");
  ASSERT_EQ(out.size(), 3u);
  EXPECT_FALSE(out[0].ok);
  EXPECT_NE(out[0].error.find("test fault"), std::string::npos) << out[0].error;
  EXPECT_TRUE(out[1].ok && out[2].ok);
}

class Echo : public VuBackend {
 public:
  std::string name() const override { return "echo"; }
  RunStats run(const FrameSetup&, const std::vector<RayParams>& rays, std::vector<RayResult>& results) override {
    results.assign(rays.size(), RayResult{});
    return {};
  }
};

TEST(SplitBackend, OneProcessKeepsTheBackEndItself) {
  auto inner = std::make_unique<Echo>();
  VuBackend* raw = inner.get();
  EXPECT_EQ(split_over_ranks(std::move(inner), 8).get(), raw);
  EXPECT_EQ(rank_path("out/trace.fst"), "out/trace.fst");
  EXPECT_THROW(SplitBackend(std::make_unique<Echo>(), 0), Error);
}

TEST(SplitBackend, AWorldOfOneRunsEveryRayInOrder) {
  SplitBackend split(std::make_unique<Echo>(), 4);
  FrameSetup setup;
  setup.frame.width = setup.frame.height = 16;
  std::vector<RayParams> rays(40);
  for (size_t i = 0; i < rays.size(); ++i) rays[i].id = uint32_t(i * 5);
  std::vector<RayResult> results;
  split.run(setup, rays, results);
  EXPECT_EQ(results.size(), rays.size());
  EXPECT_EQ(split.name(), "echo");
}

}  // namespace
}  // namespace rbcvr::scale
