#include "engine/sweep/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace isac::sweep {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

ProgressMeter::ProgressMeter(std::string label, std::size_t total, std::size_t already_done,
                             std::ostream* out, bool interactive)
    : label_(std::move(label)),
      total_(total),
      done_(already_done),
      start_done_(already_done),
      out_(out),
      interactive_(interactive),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressMeter::expect_work(double work) {
  work_expected_ = work;
}

double ProgressMeter::eta_seconds(double elapsed) const {
  if (work_expected_ > 0 && work_done_ > 0)
    return std::max(0.0, work_expected_ - work_done_) * elapsed / work_done_;
  const double rate = elapsed > 0 ? (done_ - start_done_) / elapsed : 0.0;
  return rate > 0 ? (total_ - done_) / rate : NAN;
}

void ProgressMeter::advance(std::size_t jobs, double work) {
  done_ += jobs;
  work_done_ += work;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since >= (interactive_ ? 0.25 : 5.0)) {
    last_print_ = now;
    print(false);
  }
}

void ProgressMeter::finish() {
  print(true);
}

void ProgressMeter::print(bool final) {
  if (!out_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? (done_ - start_done_) / elapsed : 0.0;
  const double eta = eta_seconds(elapsed);
  char line[160];
  std::snprintf(line, sizeof line, "%s: %zu/%zu jobs (%.1f%%), %.1f jobs/s, %s %s", label_.c_str(),
                done_, total_, total_ ? 100.0 * done_ / total_ : 100.0, rate,
                final ? "elapsed" : "ETA", format_duration(final ? elapsed : eta).c_str());
  if (interactive_)
    *out_ << '\r' << line << "\033[K" << (final ? "\n" : "") << std::flush;
  else
    *out_ << line << '\n' << std::flush;
}

}  // namespace isac::sweep
