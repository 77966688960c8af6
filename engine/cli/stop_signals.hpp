#pragma once
// SIGINT, SIGTERM and SIGHUP from the first instruction of `isac run` and
// `isac merge`: main holds (blocks) them before parsing the command line;
// the command installs its handler and then releases them, so a signal sent
// at any moment after exec stops it cleanly instead of killing the process:
// `run` between jobs, with a complete, resumable file; `merge` between
// blocks of rows, with no output at all. Every other command releases them
// before it starts and keeps the default action (Ctrl-C ends it).
#include <atomic>

namespace isac::cli {

void hold_stop_signals();
void release_stop_signals();

// Installs the handler, then releases held signals (a pending one sets the
// flag at once); restores the default action on destruction.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  // Set once a stop signal arrived; read by the scheduler between jobs and
  // by merge between blocks.
  const std::atomic<bool>* flag() const;
};

}  // namespace isac::cli
