// Signals are received synchronously (sigtimedwait) by one thread, never by handlers: SIGINT
// and SIGTERM request shutdown, SIGHUP a reload of the run-time parameters. Call
// BlockDaemonSignals() in main() before any thread starts, so every thread inherits the mask
// and only the waiting thread ever sees these signals.
#pragma once

#include "common/time.h"

namespace coopnav::daemon {

enum class SignalEvent { kNone, kShutdown, kReload };

void BlockDaemonSignals();

// Waits up to `timeout` for one of the blocked signals.
SignalEvent WaitForSignal(Duration timeout);

}  // namespace coopnav::daemon
