#include "daemon/signals.h"

#include <pthread.h>
#include <signal.h>

#include <cerrno>

namespace coopnav::daemon {
namespace {

sigset_t DaemonSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

}  // namespace

void BlockDaemonSignals() {
  const sigset_t set = DaemonSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

SignalEvent WaitForSignal(Duration timeout) {
  const sigset_t set = DaemonSignals();
  timespec ts{static_cast<time_t>(timeout.ns / 1'000'000'000),
              static_cast<long>(timeout.ns % 1'000'000'000)};
  const int sig = sigtimedwait(&set, nullptr, &ts);
  if (sig == SIGINT || sig == SIGTERM) return SignalEvent::kShutdown;
  if (sig == SIGHUP) return SignalEvent::kReload;
  return SignalEvent::kNone;
}

}  // namespace coopnav::daemon
