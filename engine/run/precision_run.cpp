#include "engine/run/precision_run.hpp"

#include <algorithm>

#include "engine/io/precision_rule.hpp"

namespace isac::run {

sweep::SweepStats run_to_precision(const params::SweepPlan& plan, io::ResultsFile& file,
                                   sweep::ResultSink& sink, const sweep::SchedulerOptions& options,
                                   sweep::ProgressMeter* progress) {
  const io::PrecisionGrid grid{plan.precision, plan.points.size(), plan.realizations,
                               plan.algorithms.size()};
  sweep::SweepStats total;
  for (;;) {
    const std::vector<bool> skip =
        io::precision_round_skip(grid, file.done(), file.scalar("sum_rate"));
    if (std::all_of(skip.begin(), skip.end(), [](bool s) { return s; })) break;
    const sweep::SweepStats round = sweep::run_sweep(plan, skip, sink, options, progress);
    total.completed += round.completed;
    total.seconds += round.seconds;
    if (round.interrupted) {
      total.interrupted = true;
      break;
    }
  }
  return total;
}

}  // namespace isac::run
