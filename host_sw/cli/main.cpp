// rbcvr: one tool, one subcommand per job (encode, render, compose, ...).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>

#include "host_sw/cli/command.hpp"
#include "host_sw/cli/cosim_regress.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/scale/world.hpp"
#include "sim/rtl/all_backends.hpp"

namespace rbcvr::cli {
std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}
}  // namespace rbcvr::cli

namespace {
int run_command(CLI::App& app, int argc, char** argv, std::function<int()>& run, bool& threw);
// "rbcvr: " in one process; "rbcvr: rank 3: " on a rank other than 0.
std::string rank_prefix() {
  return rbcvr::scale::is_root() ? "rbcvr: " : "rbcvr: rank " + std::to_string(rbcvr::scale::rank()) + ": ";
}
}  // namespace

int main(int argc, char** argv) {
  using namespace rbcvr::cli;
  rbcvr::register_all_backends();
  CLI::App app{"rbcvr: Knittel's RBC volume rendering accelerator, modelled from float reference to RTL"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rbcvr 0.1");
  auto& list = commands();
  add_regress_to_cosim(list);  // cosim --regress (docs/scale.md), beside the command's own file
  std::sort(list.begin(), list.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  std::function<int()> run;
  for (auto& c : list) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    auto action = std::make_shared<std::function<int()>>();
    *action = c.setup(*sub);
    sub->callback([&run, action] { run = *action; });
  }
  // Under mpirun/srun every rank runs the same command (docs/scale.md); rank 0
  // alone speaks on stdout, errors still come from the rank that has them.
  rbcvr::scale::start(argc, argv);
  if (rbcvr::scale::size() > 1 && !rbcvr::scale::is_root()) (void)std::freopen("/dev/null", "w", stdout);
  bool threw = false;
  const int rc = run_command(app, argc, argv, run, threw);
  // A rank that failed alone must not leave the others waiting in a
  // collective; a failure the command gathered and reported (a sweep point,
  // a regression frame) is a normal end with a non-zero status.
  if (threw && rbcvr::scale::size() > 1) rbcvr::scale::abort_all(rc);
  rbcvr::scale::finish();
  return rc;
}

namespace {
int run_command(CLI::App& app, int argc, char** argv, std::function<int()>& run, bool& threw) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0 as CLI11 prints them; a bad command line is
    // an error like any other: one line, exit status 1, nothing written.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "rbcvr: error: %s\n", e.what());
    return 1;
  }
  // RBCVR_PARSE_ONLY=1: check the command line (every option, value and
  // range) and stop before any work: the docs' test runs each documented
  // command this way, so a renamed option fails it.
  const char* parse_only = std::getenv("RBCVR_PARSE_ONLY");
  if (parse_only && *parse_only && std::string(parse_only) != "0") return 0;
  try {
    return run ? run() : 0;
  } catch (const rbcvr::Error& e) {
    threw = true;
    std::fprintf(stderr, "%serror: %s\n", rank_prefix().c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    threw = true;
    std::fprintf(stderr, "%sinternal error: %s\n", rank_prefix().c_str(), e.what());
    return 3;
  }
}
}  // namespace
