// What `coopnav sim` and `coopnav eval` write for one run: metrics.json and the pictures
// (tools/report), and the table printed on the terminal.
#pragma once

#include <string>

#include "tools/report/metrics.h"
#include "tools/report/run_log.h"
#include "tools/sim/lockstep.h"

namespace coopnav::tools {

// Creates `dir`, computes the metrics, writes dir/metrics.json and, if `pictures`, dir/run.svg
// and dir/run.png.
bool WriteRunOutputs(const report::RunLog& log, const std::string& dir, bool pictures,
                     report::Metrics* metrics, std::string* error);

// A two-column table of one run's metrics and how the run ended.
std::string FormatRunTable(const report::Metrics& m, const sim::RunResult& result);

}  // namespace coopnav::tools
