// Subcommands register themselves here: each host_sw/cli/cmd_*.cpp defines one
// subcommand and a static Registration, so adding a command touches one file.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace rbcvr::cli {

// Adds the subcommand's options to `sub`; returns the function that runs it.
using Setup = std::function<std::function<int()>(CLI::App& sub)>;

struct Command {
  std::string name, description;
  Setup setup;
};

std::vector<Command>& commands();

struct Registration {
  Registration(std::string name, std::string description, Setup setup) {
    commands().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace rbcvr::cli
