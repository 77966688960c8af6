#pragma once
// The expansion of a job file: parameter points (the cartesian product of the
// swept keys), realizations and algorithms, and the job order
//   job = (point * realizations + realization) * algorithms + algorithm.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/params.hpp"

namespace isac::params {

struct ParameterPoint {
  model::ScenarioParams params;
  // Value of each swept key at this point, as TOML text (e.g. "1e-06", "[3, 4, 5]"),
  // in the order of SweepPlan::swept_keys.
  std::vector<std::string> swept_values;
  // Every job-file key at this point (defaults filled in), as one JSON object.
  std::string json;
};

struct JobSpec {
  std::size_t index = 0;
  std::size_t point = 0;
  int realization = 0;
  int algorithm = 0;
};

// Array sizes of one job's result (see algorithms::JobResult).
struct JobShapes {
  int uavs = 0;
  int slots = 0;
  int users = 0;             // V_total
  int targets = 0;           // K_total
  int history_capacity = 0;  // most entries JobResult::history may hold
};

// `realizations = { min, max, ci_rel, batch }` (docs/job-files.md,
// "Precision-driven realizations"): each point runs its realizations in
// batches, from `min`, until the 95 % Student-t half-width of every
// algorithm's mean sum rate is at most `ci_rel` of that mean, or `max`. The
// plan holds `max` realizations per point; the jobs a point never needs stay
// not done.
struct PrecisionTarget {
  int min = 0;
  int max = 0;  // 0: a fixed number of realizations
  int batch = 0;
  double ci_rel = 0;

  bool active() const { return max > 0; }
};

struct SweepPlan {
  std::string job_file_path;
  std::string job_file_text;
  std::uint64_t job_file_hash = 0;  // FNV-1a 64 of job_file_text
  std::uint64_t seed = 0;
  int realizations = 1;  // per point; with a precision target, its max
  PrecisionTarget precision;
  std::vector<std::string> algorithms;
  std::vector<std::string> swept_keys;
  std::vector<ParameterPoint> points;

  std::size_t job_count() const { return points.size() * realizations * algorithms.size(); }
  JobSpec job(std::size_t index) const;
  JobShapes shapes(std::size_t index) const;
};

}  // namespace isac::params
