// Routes OMPL's console output (process-wide in OMPL) into ours. OMPL's Debian build logs at
// DEBUG by default; Install... sets the level too.
#pragma once

#include <functional>
#include <string_view>

namespace coopnav::global {

enum class OmplLogLevel { kDebug, kInfo, kWarn, kError };

// Receives each OMPL message; called on whatever thread called OMPL (the planner's worker).
using OmplLogCallback = std::function<void(OmplLogLevel level, std::string_view text)>;

// Replaces OMPL's output handler by one forwarding messages at or above `min_level` to
// `callback`. Process-wide; call at start-up, before planning.
void InstallOmplLogCallback(OmplLogCallback callback, OmplLogLevel min_level = OmplLogLevel::kWarn);

// The default: forward to spdlog's default logger (debug->debug, info->info, ...), prefixed
// "ompl: ".
void InstallOmplLogToSpdlog(OmplLogLevel min_level = OmplLogLevel::kWarn);

}  // namespace coopnav::global
