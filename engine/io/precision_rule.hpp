#pragma once
// The stopping rule of a precision-driven sweep (params::PrecisionTarget,
// docs/job-files.md): which realizations each point needs, given the sum
// rates of the jobs done so far. The rule looks only at whole batches, so
// the jobs a sweep runs depend on the results alone, never on the thread
// count, the order jobs finish in, or where a run was interrupted; `isac
// run` and `isac summary` replay it from the same file.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/params/sweep_plan.hpp"

namespace isac::io {

// The jobs' geometry: job = (point * realizations + realization) *
// algorithms + algorithm (params::SweepPlan).
struct PrecisionGrid {
  params::PrecisionTarget target;
  std::size_t points = 0;
  int realizations = 0;  // target.max
  std::size_t algorithms = 0;
};

struct PointPrecision {
  int needed = 0;        // realizations [0, needed) must be done
  bool met = false;      // the target holds over the first `needed` realizations
  bool settled = false;  // met, or max reached with every needed job done
};

// `done` and `sum_rate` per job of the whole plan.
PointPrecision point_precision(const PrecisionGrid& grid, std::size_t point,
                               const std::vector<std::uint8_t>& done,
                               const std::vector<double>& sum_rate);

// The jobs of the next round: true for every job the sweep may skip now
// (done, or not needed yet or ever). All true: every point is settled.
std::vector<bool> precision_round_skip(const PrecisionGrid& grid,
                                       const std::vector<std::uint8_t>& done,
                                       const std::vector<double>& sum_rate);

}  // namespace isac::io
