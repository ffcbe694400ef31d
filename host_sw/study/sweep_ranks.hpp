// rbcvr sweep under mpirun (docs/scale.md): the points still to do
// go through the dynamic work queue (host_sw/scale/work_queue.hpp), grouped by
// scene so a rank preprocesses a scene once; rank 0 appends the records to the
// results file in grid order, the order one process writes them in.
#pragma once
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "host_sw/study/sweep.hpp"

namespace rbcvr {

// Returns the exit status: 1 when a point failed (each is named, with its
// rank, the reason and the command that reruns it), else 0. `after_point`
// runs on the rank that ran a point (sweep --images writes its images there:
// on a cluster, the directory must be shared).
int sweep_over_ranks(const std::string& suite_path, const std::string& out_path, const std::vector<SceneSpec>& scenes,
                     const std::vector<SweepConfig>& configs, const std::set<std::string>& done, int threads,
                     const std::function<void(const PointResult&)>& after_point = {});

}  // namespace rbcvr
