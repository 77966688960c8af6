#pragma once
// Progress of a long run on stderr: jobs done of total, rate, ETA. On a
// terminal it redraws one line; into a file or pipe it prints a line every
// few seconds so that logs stay short.
#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>

namespace isac::sweep {

class ProgressMeter {
 public:
  // `already_done` jobs (from a resumed file) count towards done but not rate.
  ProgressMeter(std::string label, std::size_t total, std::size_t already_done, std::ostream* out,
                bool interactive);

  void advance(std::size_t jobs);
  void finish();

  std::size_t done() const { return done_; }

 private:
  void print(bool final);

  std::string label_;
  std::size_t total_;
  std::size_t done_;
  std::size_t start_done_;
  std::ostream* out_;  // null: silent
  bool interactive_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace isac::sweep
