#pragma once
// `isac run` on a precision-driven job file (params::PrecisionTarget): rounds
// of the scheduler, each over the jobs the stopping rule asks for next
// (engine/io/precision_rule.hpp), decided from the results in the file, so
// that a resumed run continues exactly where the interrupted one stood.
#include "engine/io/results_file.hpp"
#include "engine/params/sweep_plan.hpp"
#include "engine/sweep/scheduler.hpp"

namespace isac::run {

sweep::SweepStats run_to_precision(const params::SweepPlan& plan, io::ResultsFile& file,
                                   sweep::ResultSink& sink, const sweep::SchedulerOptions& options,
                                   sweep::ProgressMeter* progress);

}  // namespace isac::run
