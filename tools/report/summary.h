// The evaluation summary of a batch (`coopnav eval`): per scenario x planner the success rate,
// collisions and the mean and percentiles of the metrics, as CSV and as a Markdown table.
#pragma once

#include <span>
#include <string>

#include "tools/report/metrics.h"

namespace coopnav::report {

// Groups `runs` by (scenario, planner) in first-seen order. False with `error` set if a file
// cannot be written.
bool WriteSummary(std::span<const Metrics> runs, const std::string& csv_path,
                  const std::string& md_path, std::string* error);

}  // namespace coopnav::report
