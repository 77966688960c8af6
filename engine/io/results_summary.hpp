#pragma once
// `isac summary`: per (parameter point, algorithm), over the done jobs (the
// realizations), the mean and 95% Student-t interval of the sum rate, the CRB
// satisfaction and the energy per UAV, and how many jobs were not `ok`.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/io/results_reader.hpp"
#include "engine/io/results_stack.hpp"
#include "engine/io/results_statistics.hpp"

namespace isac::io {

struct SummaryRow {
  std::size_t point = 0;
  int algorithm = 0;
  std::size_t jobs = 0;  // planned jobs of this (point, algorithm)
  std::size_t n = 0;     // of which done (and of the summary's status, if it has one)
  MeanInterval sum_rate;
  MeanInterval crb_satisfaction;
  MeanInterval energy_per_uav;  // per job: mean over its UAVs of energy_per_uav (J)
  std::size_t not_ok = 0;       // done jobs whose status is not ok
  // Of a precision-driven file (precision_rule.hpp) only: "met", "max"
  // (the most realizations ran, the target not met) or "running".
  std::string target;
};

struct ResultsSummary {
  ResultsManifest manifest;
  std::size_t jobs = 0;
  std::size_t done = 0;
  // Only done jobs of this status enter n and the statistics; none: every
  // done job, whatever its status.
  std::optional<algorithms::JobStatus> status;
  std::vector<SummaryRow> rows;  // point-major, then algorithm order
};

ResultsSummary summarize(const ResultsReader& reader,
                         std::optional<algorithms::JobStatus> status = std::nullopt);

// An aligned plain-text table, one row per (point, algorithm).
std::string format_summary_table(const ResultsSummary& summary, const std::string& path);

// The same numbers for machines; swept values are JSON numbers for numeric
// keys and the parsed TOML/JSON value (or its text) otherwise.
nlohmann::json summary_to_json(const ResultsSummary& summary, const std::string& path);

// Several files in one table (results_stack.hpp): a header line and the
// provenance line (`provenance[f]`) of each file, then every file's rows
// with its number and the stacked keys' values.
std::string format_stacked_table(const std::vector<ResultsSummary>& summaries,
                                 const std::vector<std::string>& paths,
                                 const std::vector<std::string>& provenance,
                                 const KeyColumns& keys);
nlohmann::json stacked_summary_to_json(const std::vector<ResultsSummary>& summaries,
                                       const std::vector<std::string>& paths,
                                       const KeyColumns& keys);

}  // namespace isac::io
