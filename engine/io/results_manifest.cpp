#include "engine/io/results_manifest.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "engine/io/hdf5_attributes.hpp"
#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_layout.hpp"

namespace isac::io {

namespace {

void check_key(const std::string& key, const std::string& job_file) {
  if (key.empty() || key == "." || key.find('/') != std::string::npos) {
    throw std::invalid_argument(job_file + ": swept key '" + key +
                                "' cannot name a results column (empty, '.' or containing '/')");
  }
}

SweptColumn make_column(const params::SweepPlan& plan, std::size_t k) {
  SweptColumn column;
  column.key = plan.swept_keys[k];
  check_key(column.key, plan.job_file_path);
  column.numeric = true;
  for (const params::ParameterPoint& point : plan.points) {
    if (point.swept_values.size() != plan.swept_keys.size()) {
      throw std::logic_error("SweepPlan: a point has " + std::to_string(point.swept_values.size()) +
                             " swept values for " + std::to_string(plan.swept_keys.size()) +
                             " swept keys");
    }
    const std::string& text = point.swept_values[k];
    double value = 0;
    column.texts.push_back(text);
    if (column.numeric && parse_number(text, value)) {
      column.numbers.push_back(value);
    } else {
      column.numeric = false;
    }
  }
  if (column.numeric) {
    column.texts.clear();
  } else {
    column.numbers.clear();
  }
  return column;
}

ResultsManifest read_checked(hid_t file_id, const std::string& path) {
  ResultsManifest m;
  m.format_version = read_int64_attribute(file_id, layout::kFormatVersionAttr, path);
  if (m.format_version > layout::kFormatVersion || m.format_version < 1) {
    throw ResultsFileError(path, "has results format version " + std::to_string(m.format_version) +
                                     "; this engine reads version " +
                                     std::to_string(layout::kFormatVersion));
  }
  m.engine_version = read_string_attribute(file_id, layout::kEngineVersionAttr, path);
  m.job_file_path = read_string_attribute(file_id, layout::kJobFilePathAttr, path);
  m.job_file_hash = read_uint64_attribute(file_id, layout::kJobFileHashAttr, path);
  m.seed = read_uint64_attribute(file_id, layout::kSeedAttr, path);
  m.realizations = static_cast<int>(read_int64_attribute(file_id, layout::kRealizationsAttr, path));
  if (has_attribute(file_id, layout::kRealizationsMinAttr, path)) {
    params::PrecisionTarget& t = m.precision;
    t.max = m.realizations;
    t.min = static_cast<int>(read_int64_attribute(file_id, layout::kRealizationsMinAttr, path));
    t.batch = static_cast<int>(read_int64_attribute(file_id, layout::kRealizationsBatchAttr, path));
    t.ci_rel = read_double_attribute(file_id, layout::kRealizationsCiRelAttr, path);
    if (t.min < 2 || t.min > t.max || t.batch < 1 || !(t.ci_rel > 0 && t.ci_rel < 1))
      throw ResultsFileError(path,
                             "is damaged: its precision target (realizations_min, _batch, "
                             "_ci_rel) does not fit its realizations");
  }
  const auto job_count = read_uint64_attribute(file_id, layout::kJobCountAttr, path);
  m.job_file_text = read_string_scalar(file_id, layout::kJobFileText, path);
  m.algorithms = read_string_list(file_id, layout::kAlgorithms, path);
  m.point_json = read_string_list(file_id, layout::kPointJson, path);
  for (const std::string& key : read_string_list(file_id, layout::kSweptKeys, path)) {
    SweptColumn column;
    column.key = key;
    const std::string column_path = layout::point_column(key);
    column.numeric = !is_string_dataset(file_id, column_path, path);
    if (column.numeric) {
      column.numbers = read_all<double>(file_id, column_path, path);
    } else {
      column.texts = read_string_list(file_id, column_path, path);
    }
    const std::size_t n = column.numeric ? column.numbers.size() : column.texts.size();
    if (n != m.point_json.size()) {
      throw ResultsFileError(path, "is damaged: " + column_path + " has " + std::to_string(n) +
                                       " rows for " + std::to_string(m.point_json.size()) +
                                       " points");
    }
    m.swept.push_back(std::move(column));
  }
  m.job_point = read_all<std::int64_t>(file_id, layout::kJobPoint, path);
  m.job_realization = read_all<std::int32_t>(file_id, layout::kJobRealization, path);
  m.job_algorithm = read_all<std::int32_t>(file_id, layout::kJobAlgorithm, path);
  if (m.job_point.size() != job_count || m.job_realization.size() != job_count ||
      m.job_algorithm.size() != job_count) {
    throw ResultsFileError(path, "is damaged: the job table does not have job_count = " +
                                     std::to_string(job_count) + " rows");
  }
  for (std::size_t i = 0; i < job_count; ++i) {
    if (m.job_point[i] < 0 || static_cast<std::size_t>(m.job_point[i]) >= m.point_count() ||
        m.job_algorithm[i] < 0 ||
        static_cast<std::size_t>(m.job_algorithm[i]) >= m.algorithms.size()) {
      throw ResultsFileError(path, "is damaged: job " + std::to_string(i) +
                                       " refers to a point or algorithm that does not exist");
    }
  }
  return m;
}

}  // namespace

bool parse_number(const std::string& text, double& value) {
  std::string digits;
  for (char c : text) {
    if (c != '_' && c != ' ') digits.push_back(c);
  }
  if (!digits.empty() && digits.front() == '+') digits.erase(0, 1);
  if (digits.empty()) return false;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

ResultsManifest manifest_from_plan(const params::SweepPlan& plan,
                                   const std::string& engine_version) {
  ResultsManifest m;
  m.format_version = layout::kFormatVersion;
  m.engine_version = engine_version;
  m.job_file_path = plan.job_file_path;
  m.job_file_text = plan.job_file_text;
  m.job_file_hash = plan.job_file_hash;
  m.seed = plan.seed;
  m.realizations = plan.realizations;
  m.precision = plan.precision;
  m.algorithms = plan.algorithms;
  for (std::size_t k = 0; k < plan.swept_keys.size(); ++k) m.swept.push_back(make_column(plan, k));
  for (const params::ParameterPoint& point : plan.points) m.point_json.push_back(point.json);
  const std::size_t n = plan.job_count();
  m.job_point.resize(n);
  m.job_realization.resize(n);
  m.job_algorithm.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const params::JobSpec job = plan.job(i);
    m.job_point[i] = static_cast<std::int64_t>(job.point);
    m.job_realization[i] = job.realization;
    m.job_algorithm[i] = job.algorithm;
  }
  return m;
}

void write_manifest(hid_t file_id, const ResultsManifest& m, const std::string& path,
                    Allocation job_tables) {
  write_attribute(file_id, layout::kFormatAttr, std::string(layout::kFormatName), path);
  write_attribute(file_id, layout::kFormatVersionAttr, m.format_version, path);
  write_attribute(file_id, layout::kEngineVersionAttr, m.engine_version, path);
  write_attribute(file_id, layout::kJobFilePathAttr, m.job_file_path, path);
  write_attribute(file_id, layout::kJobFileHashAttr, m.job_file_hash, path);
  write_attribute(file_id, layout::kSeedAttr, m.seed, path);
  write_attribute(file_id, layout::kRealizationsAttr, static_cast<std::int64_t>(m.realizations),
                  path);
  write_attribute(file_id, layout::kJobCountAttr, static_cast<std::uint64_t>(m.job_count()), path);
  if (m.precision.active()) {
    write_attribute(file_id, layout::kRealizationsMinAttr,
                    static_cast<std::int64_t>(m.precision.min), path);
    write_attribute(file_id, layout::kRealizationsBatchAttr,
                    static_cast<std::int64_t>(m.precision.batch), path);
    write_attribute(file_id, layout::kRealizationsCiRelAttr, m.precision.ci_rel, path);
  }
  // The job file can exceed the 64 KiB limit of an attribute, so it is a dataset.
  write_string_scalar(file_id, layout::kJobFileText, m.job_file_text, path);
  write_string_list(file_id, layout::kAlgorithms, m.algorithms, path);
  std::vector<std::string> keys;
  for (const SweptColumn& c : m.swept) keys.push_back(c.key);
  write_string_list(file_id, layout::kSweptKeys, keys, path);
  create_group(file_id, layout::kPointsGroup, path);
  for (const SweptColumn& c : m.swept) {
    if (c.numeric) {
      write_row_table(file_id, layout::point_column(c.key), {c.numbers.size()}, c.numbers, path);
    } else {
      write_string_list(file_id, layout::point_column(c.key), c.texts, path);
    }
  }
  write_string_list(file_id, layout::kPointJson, m.point_json, path);
  const hsize_t n = m.job_count();
  write_row_table(file_id, layout::kJobPoint, {n}, m.job_point, path, job_tables);
  write_row_table(file_id, layout::kJobRealization, {n}, m.job_realization, path, job_tables);
  write_row_table(file_id, layout::kJobAlgorithm, {n}, m.job_algorithm, path, job_tables);
}

ResultsManifest read_manifest(hid_t file_id, const std::string& path) {
  const auto not_ours = [&] {
    return ResultsFileError(path, "is not an isac results file (no format = \"" +
                                      std::string(layout::kFormatName) + "\" attribute)");
  };
  try {
    if (!has_attribute(file_id, layout::kFormatAttr, path)) throw not_ours();
    if (read_string_attribute(file_id, layout::kFormatAttr, path) != layout::kFormatName) {
      throw not_ours();
    }
  } catch (const Hdf5Error&) {
    throw not_ours();
  }
  try {
    return read_checked(file_id, path);
  } catch (const Hdf5Error& e) {
    throw ResultsFileError(path, std::string("is damaged: ") + e.what());
  }
}

}  // namespace isac::io
