// coopnav: one binary, one subcommand per job (info, record, replay, import-crowd, ...).
// `coopnav --help` lists them; `coopnav <subcommand> --help` documents each.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

#include "tools/coopnav/subcommand.h"

namespace coopnav::tools {
namespace {

std::vector<Subcommand>& Table() {
  static std::vector<Subcommand> table;
  return table;
}

}  // namespace

bool RegisterSubcommand(const Subcommand& subcommand) {
  Table().push_back(subcommand);
  return true;
}

std::vector<Subcommand> Subcommands() {
  std::vector<Subcommand> v = Table();
  std::sort(v.begin(), v.end(),
            [](const Subcommand& a, const Subcommand& b) { return std::string(a.name) < b.name; });
  return v;
}

}  // namespace coopnav::tools

int main(int argc, char** argv) {
  using namespace coopnav::tools;
  CLI::App app{"coopnav: tools for the cooperative navigation daemon (recordings, imports, ...)."};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, RunFn>> commands;
  for (const Subcommand& s : Subcommands()) {
    CLI::App* sub = app.add_subcommand(s.name, s.summary);
    commands.emplace_back(sub, s.setup(sub));
  }
  CLI11_PARSE(app, argc, argv);
  for (auto& [sub, run] : commands) {
    if (sub->parsed()) return run();
  }
  return 2;
}
