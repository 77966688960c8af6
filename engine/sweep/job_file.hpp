#pragma once
// Job files: TOML in, a checked and expanded params::SweepPlan out. Every problem of a
// file is collected before anything runs; see docs/job-files.md.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/params/sweep_plan.hpp"

namespace isac::sweep {

// All problems of one job file; what() holds them one per line, each
// `FILE:LINE: key: message`.
class JobFileError : public std::invalid_argument {
 public:
  explicit JobFileError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Most problems a JobFileError lists; a last line counts the others.
inline constexpr std::size_t kShownProblems = 50;

// Largest expansion a job file may ask for.
inline constexpr std::size_t kMaxJobs = 10'000'000;
// Every point carries its parameters and their JSON, so points are bounded
// more tightly than jobs.
inline constexpr std::size_t kMaxPoints = 100'000;

// Reads, checks and expands the job file at `path`. `known_algorithms` are the
// names `algorithms` may use. Throws JobFileError.
params::SweepPlan load_job_file(const std::string& path,
                                const std::vector<std::string>& known_algorithms);

// The same for text already in memory; `path` only names it in messages.
params::SweepPlan parse_job_file(std::string_view text, const std::string& path,
                                 const std::vector<std::string>& known_algorithms);

std::uint64_t fnv1a64(std::string_view text);

}  // namespace isac::sweep
