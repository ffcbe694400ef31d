#include "host_sw/scale/work_queue.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <unistd.h>

#include "host_sw/common/error.hpp"
#include "host_sw/scale/world.hpp"

namespace rbcvr::scale {
namespace {

constexpr int kTagAsk = 7001;   // worker -> rank 0: [kind u8][task u64][payload or error]
constexpr int kTagTask = 7002;  // rank 0 -> worker: [task u64], kStop = no more
constexpr uint64_t kStop = ~uint64_t(0);
enum : uint8_t { kFirstAsk = 0, kAnswerOk = 1, kAnswerError = 2 };

void put64(std::vector<uint8_t>& b, uint64_t v) {
  for (int i = 0; i < 8; ++i) b.push_back(uint8_t(v >> (8 * i)));
}
uint64_t get64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t(p[i]) << (8 * i);
  return v;
}

// Which rank holds which task, kept as text a signal handler can write out
// as it is: when mpirun ends the job because a rank died, rank 0 gets SIGTERM
// and names the tasks that were still out. Two buffers, the handler reads the
// one last completed.
char g_in_flight[2][8192];
std::atomic<int> g_in_flight_ready{-1};
struct sigaction g_previous_term;

void on_term(int sig) {
  const int b = g_in_flight_ready.load();
  if (b >= 0) {
    const char* text = g_in_flight[b];
    ssize_t ignored = write(STDERR_FILENO, text, std::strlen(text));
    (void)ignored;
  }
  // Then whatever was there before (the output transaction's clean-up).
  sigaction(sig, &g_previous_term, nullptr);
  raise(sig);
}

void publish_in_flight(const std::map<int, size_t>& held, const QueueOptions& o) {
  std::string text = "rbcvr: the job was stopped (a rank died?); tasks still out:";
  for (const auto& [r, t] : held)
    text += " [rank " + std::to_string(r) + ": " + (o.describe ? o.describe(t) : "task " + std::to_string(t)) + "]";
  text += "\n";
  const int b = g_in_flight_ready.load() == 0 ? 1 : 0;
  std::snprintf(g_in_flight[b], sizeof g_in_flight[b], "%s", text.c_str());
  g_in_flight_ready.store(b);
}

// Which task goes next: the next of the asker's group while one is left,
// else the lowest task not handed out.
class Schedule {
 public:
  Schedule(size_t n, const std::vector<int>& group) : taken_(n, false), group_(group) {
    if (group_.size() != n) group_.assign(n, -1);
    for (size_t i = 0; i < n; ++i) by_group_[group_[i]].push_back(i);
  }
  bool next(int prefer, size_t& task) {
    auto it = by_group_.find(prefer);
    if (prefer >= 0 && it != by_group_.end()) {
      auto& [list, at] = cursor(prefer, it->second);
      while (at < list->size() && taken_[(*list)[at]]) ++at;
      if (at < list->size()) return take((*list)[at], task);
    }
    while (lowest_ < taken_.size() && taken_[lowest_]) ++lowest_;
    if (lowest_ < taken_.size()) return take(lowest_, task);
    return false;
  }
  int group_of(size_t task) const { return group_[task]; }

 private:
  bool take(size_t t, size_t& task) {
    taken_[t] = true;
    task = t;
    return true;
  }
  std::pair<const std::vector<size_t>*, size_t>& cursor(int g, const std::vector<size_t>& list) {
    auto [it, fresh] = cursors_.try_emplace(g, &list, size_t(0));
    return it->second;
  }
  std::vector<bool> taken_;
  std::vector<int> group_;
  std::map<int, std::vector<size_t>> by_group_;
  std::map<int, std::pair<const std::vector<size_t>*, size_t>> cursors_;
  size_t lowest_ = 0;
};

TaskOutcome run_one(size_t task, const std::function<std::vector<uint8_t>(size_t)>& work) {
  TaskOutcome o;
  o.rank = rank();
  try {
    test_fault_hook("task");
    o.payload = work(task);
    o.ok = true;
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;
}

void worker_loop(const std::function<std::vector<uint8_t>(size_t)>& work) {
  std::vector<uint8_t> msg{kFirstAsk};
  put64(msg, kStop);
  for (;;) {
    send_bytes(0, kTagAsk, msg);
    std::vector<uint8_t> reply;
    receive_bytes(0, kTagTask, reply);
    const uint64_t task = get64(reply.data());
    if (task == kStop) return;
    TaskOutcome o = run_one(size_t(task), work);
    msg.assign(1, o.ok ? kAnswerOk : kAnswerError);
    put64(msg, task);
    if (o.ok) msg.insert(msg.end(), o.payload.begin(), o.payload.end());
    else msg.insert(msg.end(), o.error.begin(), o.error.end());
  }
}

}  // namespace

void test_fault_hook(const char* where) {
  static thread_local bool fired = false;
  const char* spec = std::getenv("RBCVR_SCALE_TEST_FAULT");
  if (!spec || fired) return;
  std::string s(spec);
  const size_t colon = s.find(':');
  if (colon == std::string::npos) return;
  const std::string kind = s.substr(0, colon);
  if (std::atoi(s.c_str() + colon + 1) != rank()) return;
  fired = true;
  if (kind == "exit") {
    std::fprintf(stderr, "rbcvr: rank %d: test fault: exiting at its first %s\n", rank(), where);
    std::fflush(stderr);
    std::_Exit(13);
  }
  if (kind == "throw") throw Error(std::string("test fault (RBCVR_SCALE_TEST_FAULT=") + spec + ")");
}

std::vector<TaskOutcome> run_queue(size_t tasks, const std::function<std::vector<uint8_t>(size_t)>& work,
                                   const QueueOptions& options) {
  std::vector<TaskOutcome> out;
  if (size() == 1) {
    out.reserve(tasks);
    for (size_t t = 0; t < tasks; ++t) {
      out.push_back(run_one(t, work));
      if (options.on_done) options.on_done(t, out.back());
    }
    return out;
  }
  if (!is_root()) {
    worker_loop(work);
    return out;
  }

  // Rank 0: the schedule, a local worker thread, and the MPI loop.
  out.resize(tasks);
  Schedule schedule(tasks, options.group);
  std::mutex mu;
  std::deque<size_t> local_done;   // answers of the local thread, for on_done on this thread
  std::map<int, size_t> held;      // rank -> task it is running
  size_t answered = 0;
  struct sigaction sa {};
  sa.sa_handler = on_term;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, &g_previous_term);

  std::thread local([&] {
    int last_group = -1;
    for (;;) {
      size_t t;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (!schedule.next(last_group, t)) return;
        last_group = schedule.group_of(t);
        held[0] = t;
        publish_in_flight(held, options);
      }
      TaskOutcome o = run_one(t, work);
      std::lock_guard<std::mutex> lock(mu);
      out[t] = std::move(o);
      held.erase(0);
      publish_in_flight(held, options);
      local_done.push_back(t);
    }
  });

  std::map<int, int> last_group;  // per remote rank
  int stopped = 0;
  const int remotes = size() - 1;
  while (answered < tasks || stopped < remotes) {
    bool idle = true;
    {
      std::lock_guard<std::mutex> lock(mu);
      while (!local_done.empty()) {
        const size_t t = local_done.front();
        local_done.pop_front();
        ++answered;
        if (options.on_done) options.on_done(t, out[t]);
      }
    }
    std::vector<uint8_t> msg;
    int from = 0;
    if (try_receive_bytes(kTagAsk, msg, from)) {
      idle = false;
      if (msg.size() < 9) throw Error("scale: a short message from rank " + std::to_string(from));
      const uint64_t task = get64(msg.data() + 1);
      std::lock_guard<std::mutex> lock(mu);
      if (msg[0] != kFirstAsk) {
        if (task >= tasks) throw Error("scale: rank " + std::to_string(from) + " answered unknown task " + std::to_string(task));
        TaskOutcome& o = out[task];
        o.rank = from;
        o.ok = msg[0] == kAnswerOk;
        if (o.ok) o.payload.assign(msg.begin() + 9, msg.end());
        else o.error.assign(msg.begin() + 9, msg.end());
        held.erase(from);
        ++answered;
        if (options.on_done) options.on_done(size_t(task), o);
      }
      auto lg = last_group.try_emplace(from, -1).first;
      size_t next = 0;
      std::vector<uint8_t> reply;
      if (schedule.next(lg->second, next)) {
        lg->second = schedule.group_of(next);
        held[from] = next;
        put64(reply, next);
      } else {
        put64(reply, kStop);
        ++stopped;
      }
      publish_in_flight(held, options);
      send_bytes(from, kTagTask, reply);
    }
    if (idle) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  local.join();
  {
    std::lock_guard<std::mutex> lock(mu);
    while (!local_done.empty()) {  // (none left: answered counted them all)
      local_done.pop_front();
    }
  }
  sigaction(SIGTERM, &g_previous_term, nullptr);
  g_in_flight_ready.store(-1);
  return out;
}

}  // namespace rbcvr::scale
