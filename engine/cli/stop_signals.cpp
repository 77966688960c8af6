#include "engine/cli/stop_signals.hpp"

#include <signal.h>

#include <csignal>

namespace isac::cli {

namespace {

// A signal handler can only reach static storage: this flag is the one
// process-wide state of `isac run` and `isac merge`.
std::atomic<bool> g_stop_requested{false};

extern "C" void request_stop(int) {
  g_stop_requested.store(true);
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

void mask_signals(int how) {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : kSignals) sigaddset(&set, s);
  sigprocmask(how, &set, nullptr);
}

}  // namespace

void hold_stop_signals() {
  mask_signals(SIG_BLOCK);
}

void release_stop_signals() {
  mask_signals(SIG_UNBLOCK);
}

StopOnSignals::StopOnSignals() {
  g_stop_requested = false;
  for (const int s : kSignals) std::signal(s, request_stop);
  release_stop_signals();
}

StopOnSignals::~StopOnSignals() {
  for (const int s : kSignals) std::signal(s, SIG_DFL);
}

const std::atomic<bool>* StopOnSignals::flag() const {
  return &g_stop_requested;
}

}  // namespace isac::cli
