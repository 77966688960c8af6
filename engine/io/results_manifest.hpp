#pragma once
// What a results file says about the sweep that made it: the job file, the
// swept keys and their values at each point, and the job table. Written once
// at creation; the reader and resume() read it back.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <hdf5.h>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/params/sweep_plan.hpp"

namespace isac::io {

// One swept key's value at every parameter point. A key whose values all parse
// as numbers is stored as float64 (`numbers`); any other key keeps its TOML
// text (`texts`).
struct SweptColumn {
  std::string key;
  bool numeric = false;
  std::vector<double> numbers;
  std::vector<std::string> texts;
};

struct ResultsManifest {
  std::int64_t format_version = 0;
  std::string engine_version;
  std::string job_file_path;
  std::string job_file_text;
  std::uint64_t job_file_hash = 0;
  std::uint64_t seed = 0;
  int realizations = 1;
  params::PrecisionTarget precision;  // inactive for a fixed number of realizations
  std::vector<std::string> algorithms;
  std::vector<SweptColumn> swept;
  std::vector<std::string> point_json;
  std::vector<std::int64_t> job_point;
  std::vector<std::int32_t> job_realization;
  std::vector<std::int32_t> job_algorithm;

  std::size_t job_count() const { return job_point.size(); }
  std::size_t point_count() const { return point_json.size(); }
};

// Throws std::invalid_argument (naming the job file) for a swept key that
// cannot be a dataset name, std::logic_error for an inconsistent plan.
ResultsManifest manifest_from_plan(const params::SweepPlan& plan,
                                   const std::string& engine_version);

// `job_tables`: how the per-job tables of /jobs are stored (compressed in a
// shard file, hdf5_datasets.hpp).
void write_manifest(hid_t file_id, const ResultsManifest& manifest, const std::string& path,
                    Allocation job_tables = Allocation::early);

// Throws ResultsFileError when the file is not an isac results file, was
// written by a newer format, or its manifest is damaged.
ResultsManifest read_manifest(hid_t file_id, const std::string& path);

// Parses one TOML scalar as a number ("1e-06", "+3", "1_000"); false for
// anything else (strings, arrays, booleans, inf/nan).
bool parse_number(const std::string& text, double& value);

}  // namespace isac::io
