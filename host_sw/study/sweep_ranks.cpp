#include "host_sw/study/sweep_ranks.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

#include "host_sw/common/error.hpp"
#include "host_sw/scale/work_queue.hpp"
#include "host_sw/scale/world.hpp"

namespace rbcvr {

int sweep_over_ranks(const std::string& suite_path, const std::string& out_path, const std::vector<SceneSpec>& scenes,
                     const std::vector<SweepConfig>& configs, const std::set<std::string>& done, int threads,
                     const std::function<void(const PointResult&)>& after_point) {
  const size_t nc = configs.size(), total = scenes.size() * nc;
  // Rank 0's results file decides what is left (the others may not see it).
  std::vector<uint8_t> todo_bytes;
  if (scale::is_root())
    for (size_t p = 0; p < total; ++p)
      if (!done.count(point_key(scenes[p / nc], configs[p % nc]))) {
        const uint32_t v = uint32_t(p);
        todo_bytes.insert(todo_bytes.end(), reinterpret_cast<const uint8_t*>(&v),
                          reinterpret_cast<const uint8_t*>(&v) + 4);
      }
  todo_bytes = scale::broadcast_from_root(todo_bytes);
  std::vector<uint32_t> todo(todo_bytes.size() / 4);
  if (!todo.empty()) std::memcpy(todo.data(), todo_bytes.data(), todo_bytes.size());

  std::ofstream out;
  if (scale::is_root()) {
    out.open(out_path, std::ios::app);
    if (!out) throw Error("cannot write " + out_path);
  }

  // Each rank keeps the scene it worked on last, preprocessed.
  BackendOptions bo;
  bo.threads = threads;
  auto backend = make_backend("golden", bo);
  std::unique_ptr<PreparedScene> prepared;
  size_t prepared_scene = size_t(-1);
  auto work = [&](size_t task) {
    const size_t p = todo[task], s = p / nc;
    if (prepared_scene != s) {
      prepared.reset();
      prepared = std::make_unique<PreparedScene>(scenes[s], threads);
      prepared_scene = s;
    }
    PointResult r = run_point(*prepared, configs[p % nc], *backend, threads);
    r.command = point_command(suite_path, scenes[s], configs[p % nc]);
    if (after_point) after_point(r);
    const std::string line = point_json(r);
    return std::vector<uint8_t>(line.begin(), line.end());
  };

  scale::QueueOptions qo;
  for (uint32_t p : todo) qo.group.push_back(int(p / nc));
  qo.describe = [&](size_t task) {
    const size_t p = todo[task];
    return "point " + std::to_string(p) + " (" + point_command(suite_path, scenes[p / nc], configs[p % nc]) + ")";
  };
  // Records go out in grid order: an answer waits until those before it are written.
  std::vector<const scale::TaskOutcome*> arrived(todo.size(), nullptr);
  size_t written = 0, finished = 0;
  qo.on_done = [&](size_t task, const scale::TaskOutcome& o) {
    arrived[task] = &o;
    ++finished;
    while (written < todo.size() && arrived[written]) {
      const scale::TaskOutcome& w = *arrived[written++];
      if (!w.ok) continue;
      out.write(reinterpret_cast<const char*>(w.payload.data()), std::streamsize(w.payload.size()));
      out << '\n';
      out.flush();  // a killed sweep keeps every point written so far
    }
    std::fprintf(stderr, "\rsweep: %zu/%zu points on %d ranks", finished, todo.size(), scale::size());
    if (finished == todo.size()) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
  const std::vector<scale::TaskOutcome> outcomes = scale::run_queue(todo.size(), work, qo);
  if (!scale::is_root()) return 0;

  size_t failed = 0;
  for (size_t t = 0; t < outcomes.size(); ++t)
    if (!outcomes[t].ok) {
      ++failed;
      std::fprintf(stderr, "rbcvr: sweep: %s failed on rank %d: %s\n", qo.describe(t).c_str(), outcomes[t].rank,
                   outcomes[t].error.c_str());
    }
  std::printf("sweep: %zu points, %zu already in %s, %zu new on %d ranks, %zu failed\n", total, total - todo.size(),
              out_path.c_str(), todo.size() - failed, scale::size(), failed);
  return failed ? 1 : 0;
}

}  // namespace rbcvr
