// A dynamic work queue over the ranks: tasks 0..n-1, rank 0 hands them out one
// at a time to whichever rank asks (so a slow task stalls nobody but its own
// rank) and collects the answers. Rank 0 works too: a thread of its own takes
// tasks from the same queue, while rank 0's main thread does all the MPI.
//
// A task that throws is an answer too: its message comes back with the task's
// number and rank, and the rest of the queue goes on. A rank that dies is
// ended by the launcher (mpirun ends the job when a rank exits early); rank 0
// names the tasks still out when it is told to stop (SIGTERM), so the run
// says which point was lost, not only that one was.
//
// In one process (no MPI, or a world of one) the tasks run in order on the
// calling thread: the same answers, the same order.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rbcvr::scale {

struct TaskOutcome {
  bool ok = false;
  int rank = 0;                  // the rank that ran it
  std::vector<uint8_t> payload;  // the task's answer (ok) ...
  std::string error;             // ... or why it failed
};

struct QueueOptions {
  // Tasks of one group share set-up (a sweep's scene): a rank that asks is
  // given the next task of the group it ran last, while one is left.
  std::vector<int> group;
  // What a task is, for messages ("ch2-far btc rmax 3"); empty: "task N".
  std::function<std::string(size_t)> describe;
  // Called on rank 0 as each answer arrives (any order), e.g. for progress.
  std::function<void(size_t, const TaskOutcome&)> on_done;
};

// Runs every task once somewhere. Rank 0 returns the outcomes in task order;
// the other ranks return {} once the queue is empty.
std::vector<TaskOutcome> run_queue(size_t tasks, const std::function<std::vector<uint8_t>(size_t)>& work,
                                   const QueueOptions& options = {});

// The test hook for the failure tests (tests/scale): RBCVR_SCALE_TEST_FAULT =
// "throw:R" makes rank R's first task throw, "exit:R" makes rank R exit (as a
// crash would) at its first task. Read by run_queue and by the split render.
void test_fault_hook(const char* where);

}  // namespace rbcvr::scale
