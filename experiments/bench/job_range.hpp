#pragma once
// What a benchmark program runs: a job file read as `isac run` reads it (its
// keys parsed by engine/params, so a bench measures the algorithms with the
// settings a sweep would use) and a range of its realizations.
//
//   build/bench_NAME JOB.toml [--first R] [--jobs N] [program options]
#include <functional>
#include <string>

#include "engine/params/sweep_plan.hpp"

namespace isac::bench {

struct JobRange {
  params::SweepPlan plan;
  int first = 0;  // the first realization
  int jobs = 0;   // realizations first .. first + jobs - 1
};

// The program's own options: called with each option that is not --first
// or --jobs, and `value()` to take its argument; returns false for an
// option it does not know. std::stod and std::stoi may throw in it: a value
// they refuse ends the program like a bad option.
using OptionParser =
    std::function<bool(const std::string& option, const std::function<std::string()>& value)>;

// argv[1] is the job file; --first R and --jobs N select realizations (by
// default all of the job file's). A bad job file, option or range ends the
// program with one line on stderr and exit code 2.
JobRange read_job_range(int argc, char** argv, const char* program,
                        const OptionParser& options = {});

}  // namespace isac::bench
