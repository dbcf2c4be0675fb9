// The `coopnav` multi-command binary's table of subcommands. Each subcommand lives in its own
// cmd_<name>.cc and registers itself with COOPNAV_SUBCOMMAND, so adding one (sim, eval, plot)
// is adding one file: CMake picks up every cmd_*.cc, and no shared list needs editing.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace coopnav::tools {

// Runs the subcommand once its options are parsed; returns the process exit code.
using RunFn = std::function<int()>;
// Adds the subcommand's options and positionals to `app` and returns what to run.
using SetupFn = RunFn (*)(CLI::App* app);

struct Subcommand {
  const char* name;
  const char* summary;
  SetupFn setup;
};

// Called from static initialisers (COOPNAV_SUBCOMMAND); returns true so it can initialise a bool.
bool RegisterSubcommand(const Subcommand& subcommand);
// Sorted by name.
std::vector<Subcommand> Subcommands();

}  // namespace coopnav::tools

#define COOPNAV_SUBCOMMAND(name, summary, setup)                             \
  [[maybe_unused]] static const bool coopnav_subcommand_registered_##setup = \
      ::coopnav::tools::RegisterSubcommand({name, summary, setup})
