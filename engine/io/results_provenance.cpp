#include "engine/io/results_provenance.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/io/hdf5_attributes.hpp"
#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_layout.hpp"

namespace isac::io {

namespace {

nlohmann::json record_object(const RunRecord& r) {
  return {{"host", r.host},
          {"threads", r.threads},
          {"start", r.start},
          {"end", r.end},
          {"build", r.build},
          {"shard_index", r.shard_index},
          {"shard_count", r.shard_count},
          {"jobs_run", r.jobs_run}};
}

std::string record_json(const RunRecord& r) {
  return record_object(r).dump();
}

RunRecord parse_record(const std::string& text, const std::string& path) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    RunRecord r;
    r.host = j.at("host").get<std::string>();
    r.threads = j.at("threads").get<int>();
    r.start = j.at("start").get<std::string>();
    r.end = j.at("end").get<std::string>();
    r.build = j.at("build").get<std::string>();
    r.shard_index = j.at("shard_index").get<std::int64_t>();
    r.shard_count = j.at("shard_count").get<std::int64_t>();
    r.jobs_run = j.at("jobs_run").get<std::uint64_t>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw ResultsFileError(path, std::string("is damaged: a row of ") + layout::kRunLog +
                                     " is not a run record (" + e.what() + ")");
  }
}

// Rows of the run log, empty rows included as "".
std::vector<std::string> read_rows_as_text(hid_t file_id, const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_all<std::uint8_t>(file_id, layout::kRunLog, path);
  std::vector<std::string> rows;
  for (std::size_t at = 0; at + kRunRowBytes <= bytes.size(); at += kRunRowBytes) {
    const auto* first = reinterpret_cast<const char*>(bytes.data() + at);
    rows.emplace_back(first, std::find(first, first + kRunRowBytes, '\0'));
  }
  return rows;
}

bool has_run_log(hid_t file_id) {
  return H5Lexists(file_id, "/provenance", H5P_DEFAULT) > 0 &&
         H5Lexists(file_id, layout::kRunLog, H5P_DEFAULT) > 0;
}

// The first start and the last end of a set of runs. A run killed with
// kill -9 leaves no end; once a later run completed the file, that is history
// (counted as interrupted), not an unfinished file.
std::string span_of(const std::vector<RunRecord>& runs, bool complete) {
  std::string first, last;
  std::size_t interrupted = 0;
  for (const RunRecord& r : runs) {
    if (first.empty() || r.start < first) first = r.start;
    if (r.end.empty()) ++interrupted;
    if (r.end > last) last = r.end;
  }
  std::string span = first + " to ";
  if (!complete && interrupted > 0)
    span += "(unfinished)";
  else if (last.empty())
    span += "(no run recorded its end)";
  else
    span += last;
  if (complete && interrupted > 0)
    span += " (" + std::to_string(interrupted) + (interrupted == 1 ? " run" : " runs") +
            " interrupted)";
  return span;
}

}  // namespace

std::string ShardRange::describe(std::uint64_t job_count) const {
  if (count <= 1 && whole(job_count)) return "all " + std::to_string(job_count) + " jobs";
  std::string jobs =
      size() == 0 ? "no jobs" : "jobs " + std::to_string(begin) + "-" + std::to_string(end - 1);
  return "shard " + std::to_string(index) + "/" + std::to_string(count) + " (" + jobs + ")";
}

void write_provenance(hid_t file_id, const BuildIdentity& build, const ShardRange& shard,
                      const std::vector<RunRecord>& runs, const std::string& path) {
  write_attribute(file_id, layout::kBuildVersionAttr, build.version, path);
  write_attribute(file_id, layout::kBuildDirtyAttr, std::int64_t{build.dirty ? 1 : 0}, path);
  write_attribute(file_id, layout::kBuildCompilerAttr, build.compiler, path);
  write_attribute(file_id, layout::kBuildFlagsAttr, build.flags, path);
  write_attribute(file_id, layout::kShardIndexAttr, shard.index, path);
  write_attribute(file_id, layout::kShardCountAttr, shard.count, path);
  write_attribute(file_id, layout::kShardBeginAttr, shard.begin, path);
  write_attribute(file_id, layout::kShardEndAttr, shard.end, path);
  const std::size_t rows = runs.size() + kRunLogSpare;
  std::vector<std::uint8_t> table(rows * kRunRowBytes, 0);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string text = record_json(runs[k]);
    std::copy_n(text.begin(), std::min(text.size(), kRunRowBytes - 1),
                table.begin() + static_cast<std::ptrdiff_t>(k * kRunRowBytes));
  }
  write_row_table(file_id, layout::kRunLog, {rows, kRunRowBytes}, table, path);
}

Provenance read_provenance(hid_t file_id, std::uint64_t job_count, const std::string& path) {
  Provenance p;
  p.shard = {0, 1, 0, job_count};
  try {
    if (!has_attribute(file_id, layout::kBuildVersionAttr, path)) return p;
    p.recorded = true;
    p.build.version = read_string_attribute(file_id, layout::kBuildVersionAttr, path);
    p.build.dirty = read_int64_attribute(file_id, layout::kBuildDirtyAttr, path) != 0;
    p.build.compiler = read_string_attribute(file_id, layout::kBuildCompilerAttr, path);
    p.build.flags = read_string_attribute(file_id, layout::kBuildFlagsAttr, path);
    p.shard.index = read_int64_attribute(file_id, layout::kShardIndexAttr, path);
    p.shard.count = read_int64_attribute(file_id, layout::kShardCountAttr, path);
    p.shard.begin = read_uint64_attribute(file_id, layout::kShardBeginAttr, path);
    p.shard.end = read_uint64_attribute(file_id, layout::kShardEndAttr, path);
    if (has_run_log(file_id)) {
      for (const std::string& row : read_rows_as_text(file_id, path))
        if (!row.empty()) p.runs.push_back(parse_record(row, path));
    }
  } catch (const Hdf5Error& e) {
    throw ResultsFileError(path, std::string("is damaged: ") + e.what());
  }
  if (p.shard.begin > p.shard.end || p.shard.end > job_count || p.shard.count < 1 ||
      p.shard.index < 0 || p.shard.index >= p.shard.count) {
    throw ResultsFileError(
        path, "is damaged: its shard attributes (" + std::to_string(p.shard.index) + "/" +
                  std::to_string(p.shard.count) + ", jobs " + std::to_string(p.shard.begin) +
                  " to " + std::to_string(p.shard.end) + ") do not fit " +
                  std::to_string(job_count) + " jobs");
  }
  return p;
}

RunLog::RunLog(DatasetHandle table, std::size_t rows, std::size_t next, std::string path)
    : table_(std::move(table)), rows_(rows), next_(next), path_(std::move(path)) {}

RunLog RunLog::open(hid_t file_id, const std::string& path) {
  if (!has_run_log(file_id)) {
    throw ResultsFileError(path, std::string("has no run log (") + layout::kRunLog +
                                     "): it was written by an isac without provenance");
  }
  const std::vector<std::string> rows = read_rows_as_text(file_id, path);
  const auto used =
      static_cast<std::size_t>(std::find(rows.begin(), rows.end(), std::string()) - rows.begin());
  return RunLog(open_dataset(file_id, layout::kRunLog, path), rows.size(), used, path);
}

void RunLog::write_row(std::size_t row, const RunRecord& record) {
  std::string text = record_json(record);
  text.resize(kRunRowBytes, '\0');
  text.back() = '\0';
  write_rows(table_, native_type<std::uint8_t>(), row, 1, text.data(), layout::kRunLog, path_);
  check_hdf5(H5Fflush(table_.get(), H5F_SCOPE_LOCAL), path_, "H5Fflush");
}

void RunLog::begin(const RunRecord& record) {
  if (rows_ == 0) return;
  current_ = std::min(next_, rows_ - 1);
  record_ = record;
  write_row(current_, record_);
}

void RunLog::end(std::uint64_t jobs_run) {
  if (rows_ == 0) return;
  record_.end = utc_now();
  record_.jobs_run = jobs_run;
  write_row(current_, record_);
}

std::string hash_hex(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

RunRecord start_record(int threads, const ShardRange& shard) {
  RunRecord r;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  r.host = host;
  r.threads = threads;
  r.start = utc_now();
  r.build = this_build().key();
  r.shard_index = shard.index;
  r.shard_count = shard.count;
  return r;
}

std::string provenance_line(const Provenance& p, const std::string& job_file_path,
                            std::uint64_t job_file_hash, std::uint64_t job_count,
                            std::uint64_t done) {
  std::string line = "provenance: job file " + job_file_path + " (FNV-1a " +
                     hash_hex(job_file_hash) + "), " + p.shard.describe(job_count);
  if (!p.recorded) return line + "; build and runs not recorded";
  line += "; built from " + p.build.version + (p.build.dirty ? " (dirty)" : "") + " by " +
          p.build.compiler + " [" + p.build.flags + "]";
  if (p.runs.empty()) return line + "; no runs";
  std::set<std::string> hosts, builds;
  int least = std::numeric_limits<int>::max(), most = 0;
  for (const RunRecord& r : p.runs) {
    hosts.insert(r.host);
    builds.insert(r.build);
    least = std::min(least, r.threads);
    most = std::max(most, r.threads);
  }
  const std::string threads =
      least == most ? std::to_string(least) : std::to_string(least) + "-" + std::to_string(most);
  line += "; " + std::to_string(p.runs.size()) + (p.runs.size() == 1 ? " run" : " runs") + " on ";
  line += hosts.size() == 1 ? *hosts.begin() : std::to_string(hosts.size()) + " hosts";
  line += ", " + threads + (most == 1 ? " thread, " : " threads, ") +
          span_of(p.runs, done >= p.shard.size());
  if (builds.size() > 1) line += "; MIXED BUILDS (" + std::to_string(builds.size()) + ")";
  return line;
}

nlohmann::json provenance_json(const Provenance& p, std::uint64_t job_file_hash) {
  nlohmann::json j;
  j["job_file_hash"] = hash_hex(job_file_hash);
  j["recorded"] = p.recorded;
  j["shard"] = {{"index", p.shard.index},
                {"count", p.shard.count},
                {"begin", p.shard.begin},
                {"end", p.shard.end}};
  if (!p.recorded) {
    j["build"] = nullptr;
    j["runs"] = nlohmann::json::array();
    return j;
  }
  j["build"] = {{"version", p.build.version},
                {"dirty", p.build.dirty},
                {"compiler", p.build.compiler},
                {"flags", p.build.flags}};
  j["runs"] = nlohmann::json::array();
  for (const RunRecord& r : p.runs) {
    nlohmann::json run = record_object(r);
    if (r.end.empty()) run["end"] = nullptr;  // killed: no end, as JSON readers test it
    j["runs"].push_back(run);
  }
  return j;
}

}  // namespace isac::io
