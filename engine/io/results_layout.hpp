#pragma once
// The names and shapes of a results file (docs/results-format.md is the
// description for readers). Writer and reader both go through these tables so
// the two cannot disagree.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/catalog/job_result.hpp"
#include "engine/params/sweep_plan.hpp"

namespace isac::io::layout {

inline constexpr const char* kFormatName = "isac-results";
inline constexpr std::int64_t kFormatVersion = 1;

// Root attributes.
inline constexpr const char* kFormatAttr = "format";
inline constexpr const char* kFormatVersionAttr = "format_version";
inline constexpr const char* kEngineVersionAttr = "engine_version";
inline constexpr const char* kJobFilePathAttr = "job_file_path";
inline constexpr const char* kJobFileHashAttr = "job_file_hash";
inline constexpr const char* kSeedAttr = "seed";
inline constexpr const char* kRealizationsAttr = "realizations";
// Only in files of a precision-driven sweep (params::PrecisionTarget), whose
// `realizations` is then the most per point.
inline constexpr const char* kRealizationsMinAttr = "realizations_min";
inline constexpr const char* kRealizationsBatchAttr = "realizations_batch";
inline constexpr const char* kRealizationsCiRelAttr = "realizations_ci_rel";
inline constexpr const char* kJobCountAttr = "job_count";
// Provenance (results_provenance.hpp): the creating build and the shard.
inline constexpr const char* kBuildVersionAttr = "build_version";
inline constexpr const char* kBuildDirtyAttr = "build_dirty";
inline constexpr const char* kBuildCompilerAttr = "build_compiler";
inline constexpr const char* kBuildFlagsAttr = "build_flags";
inline constexpr const char* kShardIndexAttr = "shard_index";
inline constexpr const char* kShardCountAttr = "shard_count";
inline constexpr const char* kShardBeginAttr = "shard_job_begin";
inline constexpr const char* kShardEndAttr = "shard_job_end";
// One JSON record per `isac run` into the file, NUL-padded fixed-width rows.
// Differs between runs of the same job file, like /timing.
inline constexpr const char* kRunLog = "/provenance/runs";

// Manifest datasets.
inline constexpr const char* kJobFileText = "/job_file_text";
inline constexpr const char* kAlgorithms = "/algorithms";
inline constexpr const char* kSweptKeys = "/swept_keys";
inline constexpr const char* kPointsGroup = "/points";
inline constexpr const char* kPointJson = "/point_json";
inline constexpr const char* kJobPoint = "/jobs/point";
inline constexpr const char* kJobRealization = "/jobs/realization";
inline constexpr const char* kJobAlgorithm = "/jobs/algorithm";

// Per-job results.
inline constexpr const char* kResultsGroup = "/results";
inline constexpr const char* kStatus = "/results/status";
inline constexpr const char* kDone = "/results/done";
inline constexpr const char* kHistoryLength = "/results/history_length";
// Not reproducible, hence its own group that determinism checks skip.
inline constexpr const char* kWallTime = "/timing/wall_time_s";

std::string point_column(const std::string& key);  // "/points/<key>"
std::string result_path(const char* name);         // "/results/<name>"
std::string offset_path(const char* name);         // "/results/<name>_offset"
std::string shape_path(const char* name);          // "/results/<name>_shape"

// One float64 per job.
struct ScalarField {
  const char* name;
  double (*get)(const algorithms::JobResult&);
  void (*set)(algorithms::JobResult&, double);
};
const std::array<ScalarField, 13>& scalar_fields();

// Up to three dimensions; unused trailing entries are 1.
using ArrayShape = std::array<std::int64_t, 3>;

// One array per job, stored flat: job i owns data[offset[i]:offset[i+1]], which
// reshapes to the first `rank` entries of its shape row.
struct ArrayField {
  const char* name;
  int rank;
  ArrayShape (*shape)(const params::JobShapes&);
  const std::vector<double>& (*get)(const algorithms::JobResult&);
  std::vector<double>& (*ref)(algorithms::JobResult&);
  // The stored block is the capacity; the job's data may be shorter (history,
  // whose valid length is kHistoryLength) and the rest is zero.
  bool up_to_capacity;
};
const std::array<ArrayField, 8>& array_fields();

std::int64_t element_count(const ArrayShape& shape);

}  // namespace isac::io::layout
