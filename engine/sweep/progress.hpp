#pragma once
// Progress of a long run on stderr: jobs done of total, rate, ETA. On a
// terminal it redraws one line; into a file or pipe it prints a line every
// few seconds so that logs stay short. The ETA weighs the jobs by their
// expected cost where the caller gives it (expect_work): the cheap jobs of a
// sweep finishing first would make a count-based ETA optimistic.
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

  // The expected cost (any unit) of all the jobs this run will do; each
  // advance() then says how much of it its jobs were.
  void expect_work(double work);
  void advance(std::size_t jobs, double work = 0);
  void finish();

  std::size_t done() const { return done_; }
  // Seconds left: the work left at the rate of the work done so far, or
  // without work weights the jobs left at the job rate; NaN before any.
  double eta_seconds(double elapsed) const;

 private:
  void print(bool final);

  std::string label_;
  std::size_t total_;
  std::size_t done_;
  std::size_t start_done_;
  double work_expected_ = 0, work_done_ = 0;
  std::ostream* out_;  // null: silent
  bool interactive_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace isac::sweep
