#include "host_sw/cli/cosim_regress.hpp"

#ifdef RBCVR_HAVE_RTL
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/vector_files.hpp"
#include "host_sw/scale/work_queue.hpp"
#include "host_sw/scale/world.hpp"
#include "host_sw/backend/vu_backend.hpp"
#include "sim/rtl/rtl_system.hpp"
#include "tables/weight_table.hpp"

namespace rbcvr::cli {
namespace {

using nlohmann::json;

struct RegressFrame {
  std::string name, vectors, scene;
};

struct RegressArgs {
  std::string suite, report;
  int seeds = -1;  // -1: the suite's
};

struct Task {
  size_t frame = 0;
  uint32_t seed = 0;
};

struct Suite {
  std::vector<RegressFrame> frames;
  int vus = 2, seeds = 1;
};

Suite load_regress_suite(const std::string& path) {
  json j;
  try {
    const std::vector<uint8_t> bytes = read_file(path);
    j = json::parse(bytes.begin(), bytes.end());
  } catch (const json::exception& e) {
    throw Error(path + ": not JSON (" + e.what() + ")");
  }
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return std::filesystem::path(p).is_absolute() ? p : (base / p).lexically_normal().string();
  };
  Suite s;
  if (!j.is_object() || !j.contains("frames") || !j["frames"].is_array() || j["frames"].empty())
    throw Error(path + ": field 'frames' must be a non-empty array");
  if (j.contains("vus")) {
    if (!j["vus"].is_number_integer() || (j["vus"] != 1 && j["vus"] != 2))
      throw Error(path + ": field 'vus' is " + j["vus"].dump() + ", expected 1 or 2");
    s.vus = j["vus"];
  }
  if (j.contains("seeds")) {
    if (!j["seeds"].is_number_integer() || j["seeds"] < 0 || j["seeds"] > 100000)
      throw Error(path + ": field 'seeds' is " + j["seeds"].dump() + ", expected 0..100000");
    s.seeds = j["seeds"];
  }
  for (size_t i = 0; i < j["frames"].size(); ++i) {
    const json& f = j["frames"][i];
    const std::string where = path + ": frames[" + std::to_string(i) + "]";
    if (!f.is_object() || !f.contains("vectors") || !f["vectors"].is_string())
      throw Error(where + ": field 'vectors' (a test-vector directory) is missing");
    RegressFrame r;
    r.vectors = resolve(f["vectors"]);
    r.name = f.contains("name") && f["name"].is_string() ? f["name"].get<std::string>()
                                                          : std::filesystem::path(r.vectors).filename().string();
    if (f.contains("scene")) {
      if (!f["scene"].is_string()) throw Error(where + ": field 'scene' is not a path");
      r.scene = resolve(f["scene"]);
    }
    if (!std::filesystem::is_directory(r.vectors)) throw Error(where + ": vectors '" + r.vectors + "' is not a directory");
    s.frames.push_back(r);
  }
  return s;
}

// The line that reruns one task alone.
std::string rerun_command(const RegressFrame& f, uint32_t seed, int vus, bool hum) {
  std::string c = "rbcvr cosim " + f.vectors + " --vus " + std::to_string(vus);
  if (seed) c += " --faults --seed " + std::to_string(seed);
  if (hum) c += " --card k1 --hit-under-miss";
  if (!f.scene.empty()) c += " --scene " + f.scene;
  return c;
}

size_t count_differ(const std::vector<RayResult>& got, const std::vector<RayResult>& want) {
  size_t n = 0;
  for (size_t i = 0; i < got.size() && i < want.size(); ++i) n += !same_record(got[i], want[i]);
  return n + (got.size() > want.size() ? got.size() - want.size() : want.size() - got.size());
}

// One frame at one seed through the card: a JSON record (no wall times, so a
// run on K ranks reports exactly what one process does).
json run_task(const RegressFrame& f, uint32_t seed, int vus, bool hum, int threads) {
  const TestVectors tv = read_vectors(f.vectors);
  const RbcImage img = read_rbc(f.scene.empty() ? resolve_rbc_path(f.vectors, tv) : f.scene);
  FrameSetup setup{&img, weight_table().data(), tv.frame};
  check_frame(setup);
  check_rays(tv.rays);
  sim::RtlSystemOptions so;
  so.vus = vus;
  so.seed = seed;
  so.faults = seed != 0;
  so.hit_under_miss = hum;
  // Hit-under-miss exists only on the k+1 study card.
  if (hum) so.card = sim::RtlCard::kK1;
  sim::RtlSystem sys(so);
  sys.load_volume(img);
  std::vector<RayResult> got;
  const sim::RtlSystemStats st = sys.run_frame(setup.weights, tv.frame, tv.rays, got);
  std::vector<RayResult> golden;
  make_backend("golden", {.threads = threads})->run(setup, tv.rays, golden);
  const size_t vs_results = tv.results.empty() ? 0 : count_differ(got, tv.results);
  const bool bytes = tv.results.empty() || pack_results(got) == read_file(f.vectors + "/results.bin");
  const size_t vs_golden = count_differ(got, golden);
  json r{{"frame", f.name}, {"seed", seed}, {"faults", seed != 0}, {"vus", vus}, {"rays", tv.rays.size()},
         {"finished", st.finished}, {"clocks", st.clocks}, {"hits", st.hits}, {"misses", st.misses},
         {"bus_total", st.bus.total()}, {"memory_retries", st.memory_retries},
         {"memory_disconnects", st.memory_disconnects}, {"gnt_removals", st.gnt_removals},
         {"differ_results_bin", vs_results}, {"differ_golden", vs_golden},
         {"pass", st.finished && vs_results == 0 && bytes && vs_golden == 0},
         {"command", rerun_command(f, seed, vus, hum)}};
  return r;
}

int run_regress(const RegressArgs& a, CLI::App& sub) {
  const Suite suite = load_regress_suite(a.suite);
  const int seeds = a.seeds >= 0 ? a.seeds : suite.seeds;
  int vus = suite.vus;
  if (auto* o = sub.get_option_no_throw("--vus"); o && o->count()) vus = o->as<int>();
  bool hum = false;
  if (auto* o = sub.get_option_no_throw("--hit-under-miss"); o && o->count()) hum = true;
  int threads = 0;
  if (auto* o = sub.get_option_no_throw("--threads"); o && o->count()) threads = o->as<int>();
  if (!a.report.empty()) check_output_path(a.report);

  std::vector<Task> tasks;
  for (size_t f = 0; f < suite.frames.size(); ++f) {
    if (seeds == 0) tasks.push_back({f, 0});
    for (int s = 1; s <= seeds; ++s) tasks.push_back({f, uint32_t(s)});
  }
  scale::QueueOptions qo;
  qo.describe = [&](size_t t) {
    return suite.frames[tasks[t].frame].name + " seed " + std::to_string(tasks[t].seed) + " (" +
           rerun_command(suite.frames[tasks[t].frame], tasks[t].seed, vus, hum) + ")";
  };
  size_t finished = 0;
  qo.on_done = [&](size_t, const scale::TaskOutcome&) {
    std::fprintf(stderr, "\rcosim --regress: %zu/%zu runs on %d rank%s", ++finished, tasks.size(), scale::size(),
                 scale::size() > 1 ? "s" : "");
    if (finished == tasks.size()) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
  const auto outcomes = scale::run_queue(
      tasks.size(),
      [&](size_t t) {
        const std::string line = run_task(suite.frames[tasks[t].frame], tasks[t].seed, vus, hum, threads).dump();
        return std::vector<uint8_t>(line.begin(), line.end());
      },
      qo);
  if (!scale::is_root()) return 0;

  // In task order, whatever order the ranks finished in.
  json report = json::array();
  size_t failed = 0;
  for (size_t t = 0; t < tasks.size(); ++t) {
    const RegressFrame& f = suite.frames[tasks[t].frame];
    json r;
    if (outcomes[t].ok) {
      r = json::parse(outcomes[t].payload.begin(), outcomes[t].payload.end());
    } else {
      r = {{"frame", f.name}, {"seed", tasks[t].seed}, {"faults", tasks[t].seed != 0}, {"vus", vus},
           {"pass", false}, {"error", outcomes[t].error}, {"command", rerun_command(f, tasks[t].seed, vus, hum)}};
    }
    const bool pass = r["pass"].get<bool>();
    if (pass) {
      std::printf("PASS %-12s seed %-4u %llu clocks, hit ratio %.1f%%\n", f.name.c_str(), tasks[t].seed,
                  static_cast<unsigned long long>(r["clocks"].get<uint64_t>()),
                  r["hits"].get<uint64_t>() + r["misses"].get<uint64_t>()
                      ? 100.0 * double(r["hits"].get<uint64_t>()) /
                            double(r["hits"].get<uint64_t>() + r["misses"].get<uint64_t>())
                      : 0.0);
    } else {
      ++failed;
      const std::string why =
          r.contains("error") ? r["error"].get<std::string>()
                              : std::to_string(r["differ_results_bin"].get<size_t>()) + " rays differ from results.bin, " +
                                    std::to_string(r["differ_golden"].get<size_t>()) + " from golden" +
                                    (r["finished"].get<bool>() ? "" : ", not finished");
      std::printf("FAIL %-12s seed %-4u %s (rank %d)\n     rerun: %s\n", f.name.c_str(), tasks[t].seed, why.c_str(),
                  outcomes[t].rank, r["command"].get<std::string>().c_str());
    }
    report.push_back(r);
  }
  if (!a.report.empty()) write_file_atomic(a.report, report.dump(1) + "\n");
  std::printf("cosim --regress: %zu runs (%zu frames x %d seed%s), %zu passed, %zu failed, %d rank%s\n", tasks.size(),
              suite.frames.size(), seeds, seeds == 1 ? "" : "s", tasks.size() - failed, failed, scale::size(),
              scale::size() > 1 ? "s" : "");
  return failed ? 1 : 0;
}

}  // namespace

void add_regress_to_cosim(std::vector<Command>& commands) {
  for (Command& c : commands) {
    if (c.name != "cosim") continue;
    Setup inner = c.setup;
    c.description += "; --regress SUITE runs a regression suite (under mpirun: over the ranks)";
    c.setup = [inner](CLI::App& sub) -> std::function<int()> {
      std::function<int()> run = inner(sub);
      CLI::Option* vectors = sub.get_option_no_throw("vectors");
      if (vectors) vectors->required(false);
      auto a = std::make_shared<RegressArgs>();
      sub.add_option("--regress", a->suite,
                     "regression suite JSON: frames x fault seeds through the card (docs/scale.md)");
      sub.add_option("--seeds", a->seeds, "with --regress: fault seeds 1..N per frame (0: one run without faults)")
          ->check(CLI::Range(0, 100000));
      sub.add_option("--report", a->report, "with --regress: write every run's record (JSON) here");
      CLI::App* app = &sub;
      return [run, a, app, vectors]() -> int {
        if (a->suite.empty()) {
          if (vectors && vectors->count() == 0) throw Error("cosim: give a VECTORS_DIR or --regress SUITE");
          return run();
        }
        if (vectors && vectors->count()) throw Error("cosim: --regress SUITE and a VECTORS_DIR exclude each other");
        return run_regress(*a, *app);
      };
    };
  }
}

}  // namespace rbcvr::cli
#else
namespace rbcvr::cli {
void add_regress_to_cosim(std::vector<Command>&) {}  // no RTL built: no cosim command
}  // namespace rbcvr::cli
#endif  // RBCVR_HAVE_RTL
