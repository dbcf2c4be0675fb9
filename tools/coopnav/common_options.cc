#include "tools/coopnav/common_options.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>

namespace coopnav::tools {
namespace {

volatile std::sig_atomic_t g_stop = 0;

void OnStopSignal(int) {
  if (g_stop != 0) _exit(130);  // second Ctrl-C: the user really wants out
  g_stop = 1;
}

}  // namespace

void AddParticipantOptions(CLI::App* app, transport::ParticipantOptions* options) {
  app->add_option("--domain", options->domain_id, "DDS domain id")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app->add_option("--profiles-file", options->profiles_file, "Fast DDS XML profiles file");
  app->add_option("--profile", options->profile_name, "participant profile in that file");
}

std::vector<std::string> SplitList(const std::vector<std::string>& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries) {
    size_t start = 0;
    while (start <= e.size()) {
      size_t end = e.find(',', start);
      if (end == std::string::npos) end = e.size();
      if (end > start) out.push_back(e.substr(start, end - start));
      start = end + 1;
    }
  }
  return out;
}

void InstallStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool StopRequested() { return g_stop != 0; }

std::string HumanBytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 4) bytes /= 1024.0, ++u;
  char buf[32];
  std::snprintf(buf, sizeof(buf), u == 0 ? "%.0f %s" : "%.2f %s", bytes, units[u]);
  return buf;
}

}  // namespace coopnav::tools
