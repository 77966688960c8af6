#pragma once
// What the CLI does with a results file that may be damaged, for the byte
// fuzzers and the every-offset byte-flip sweep (tests/bytes/): open it,
// summarize, export, read every job, then resume it. Each step must succeed
// or throw std::invalid_argument with one line (the CLI's exit 2), and a file
// resume refuses must be left byte for byte as it was; anything else prints
// what happened and aborts, which both callers report as a failure.
#include <string>

#include "engine/params/sweep_plan.hpp"

namespace isac::fuzz {

struct ReadOutcome {
  bool refused = false;
  std::string message;  // the first refusal's
};

ReadOutcome read_and_resume(const std::string& path, const params::SweepPlan& plan);

}  // namespace isac::fuzz
