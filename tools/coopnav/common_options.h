// Options and helpers shared by the DDS subcommands: participant options, topic lists, and a
// SIGINT/SIGTERM flag so long-running commands stop cleanly (files finalised, entities deleted).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "transport/participant.h"

namespace coopnav::tools {

// --domain, --profiles-file, --profile.
void AddParticipantOptions(CLI::App* app, transport::ParticipantOptions* options);

// Splits "a,b" entries (and repeated options) into single names.
std::vector<std::string> SplitList(const std::vector<std::string>& entries);

// Installs handlers for SIGINT and SIGTERM that set StopRequested(); a second signal exits.
void InstallStopHandlers();
bool StopRequested();

// "12.3 MiB".
std::string HumanBytes(double bytes);

}  // namespace coopnav::tools
