#include "engine/io/results_merge.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_layout.hpp"
#include "engine/io/results_manifest.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/io/results_rows.hpp"
#include "engine/io/results_validation.hpp"

namespace isac::io {

namespace {

constexpr std::size_t kCopyBlock = 1024;  // jobs per read and write
constexpr std::size_t kListedRanges = 4;  // missing ranges named in the message

// Every check `isac summary` makes (ResultsReader: layout, shapes, offsets,
// done flags, statuses, history lengths; then NaN in the per-job columns),
// so a damaged shard is refused naming it before anything is written.
ShardHeader read_header(const std::string& path) {
  const ResultsReader reader(path);
  const ResultsManifest& m = reader.manifest();
  ShardHeader h;
  h.path = path;
  h.job_file_path = m.job_file_path;
  h.job_file_hash = m.job_file_hash;
  h.seed = m.seed;
  h.job_count = m.job_count();
  h.job_file_text = m.job_file_text;
  for (const layout::ScalarField& f : layout::scalar_fields()) reader.scalar(f.name);
  check_no_nan(reader.wall_time(), layout::kWallTime, path);
  try {
    h.provenance = read_provenance(reader.hdf5_id(), h.job_count, path);
    h.done =
        read_done_rows(reader.hdf5_id(), path, h.provenance.shard.begin, h.provenance.shard.size());
  } catch (const Hdf5Error& e) {
    throw_damaged(path, e);
  }
  return h;
}

std::string label(const ShardHeader& h) {
  return h.path + " with " + h.provenance.shard.describe(h.job_count);
}

void check_same_sweep(const ShardHeader& first, const ShardHeader& other) {
  if (other.job_file_hash != first.job_file_hash || other.job_file_text != first.job_file_text ||
      other.seed != first.seed || other.job_count != first.job_count) {
    throw MergeError(other.path + " was made from job file " + other.job_file_path + " (FNV-1a " +
                     hash_hex(other.job_file_hash) + ") and " + first.path + " from " +
                     first.job_file_path + " (FNV-1a " + hash_hex(first.job_file_hash) +
                     "): shards of different job files cannot be merged");
  }
}

// Every build that created or wrote into a shard, with the first shard it
// was seen in.
void check_builds(const std::vector<ShardHeader>& shards) {
  std::map<std::string, std::string> seen;
  for (const ShardHeader& s : shards) {
    const Provenance& p = s.provenance;
    seen.emplace(p.recorded ? p.build.key() : "(not recorded)", s.path);
    for (const RunRecord& r : p.runs) seen.emplace(r.build, s.path);
  }
  if (seen.size() <= 1) return;
  const auto a = seen.begin(), b = std::next(a);
  throw MergeError(a->second + " was written by build " + a->first + " and " + b->second +
                   " by build " + b->first + "; --allow-mixed-builds merges them anyway");
}

void check_no_overlap(const std::vector<ShardHeader>& sorted) {
  for (std::size_t k = 1; k < sorted.size(); ++k) {
    const ShardRange& a = sorted[k - 1].provenance.shard;
    const ShardRange& b = sorted[k].provenance.shard;
    if (b.size() > 0 && a.size() > 0 && b.begin < a.end) {
      throw MergeError(label(sorted[k - 1]) + " and " + label(sorted[k]) +
                       " overlap: each job must come from one shard");
    }
  }
}

struct Gap {
  std::uint64_t begin, end;
  std::string why;
};

std::string jobs_text(std::uint64_t begin, std::uint64_t end) {
  return end - begin == 1 ? std::to_string(begin)
                          : std::to_string(begin) + "-" + std::to_string(end - 1);
}

// The jobs not done in any shard, as ranges with the reason.
std::vector<Gap> find_gaps(const std::vector<ShardHeader>& sorted, std::uint64_t job_count) {
  std::vector<Gap> gaps;
  std::uint64_t cursor = 0;
  for (const ShardHeader& s : sorted) {
    const ShardRange& r = s.provenance.shard;
    if (r.begin > cursor) gaps.push_back({cursor, r.begin, "in no shard given"});
    for (std::uint64_t i = 0; i < r.size();) {
      if (s.done[i] == 1) {
        ++i;
        continue;
      }
      std::uint64_t j = i;
      while (j < r.size() && s.done[j] != 1) ++j;
      gaps.push_back({r.begin + i, r.begin + j, "not done in " + s.path});
      i = j;
    }
    cursor = std::max(cursor, r.end);
  }
  if (cursor < job_count) gaps.push_back({cursor, job_count, "in no shard given"});
  return gaps;
}

std::string describe_gaps(const std::vector<Gap>& gaps) {
  std::string text;
  for (std::size_t k = 0; k < gaps.size() && k < kListedRanges; ++k) {
    text += (k ? ", " : "") + jobs_text(gaps[k].begin, gaps[k].end) + " (" + gaps[k].why + ")";
  }
  if (gaps.size() > kListedRanges)
    text += " and " + std::to_string(gaps.size() - kListedRanges) + " more ranges";
  return text;
}

// The job table and array sizes this build expands the job file to must be
// the ones stored in every shard, or the rows would land in the wrong places.
void check_expansion(const params::SweepPlan& plan, const ShardHeader& shard) {
  // check_shards had every shard pass the isolated check.
  const ResultsReader stored(shard.path, ReaderTrust::checked);
  const ResultsManifest& m = stored.manifest();
  const ResultsManifest planned = manifest_from_plan(plan, m.engine_version);
  std::string differs;
  if (m.algorithms != planned.algorithms || m.job_point != planned.job_point ||
      m.job_realization != planned.job_realization || m.job_algorithm != planned.job_algorithm)
    differs = "a job table";
  for (const layout::ArrayField& f : layout::array_fields()) {
    if (!differs.empty()) break;
    const std::string name = layout::offset_path(f.name);
    const auto offsets = read_all<std::int64_t>(stored.hdf5_id(), name, shard.path);
    std::int64_t at = 0;
    for (std::size_t i = 0; differs.empty() && i < plan.job_count(); ++i) {
      at += layout::element_count(f.shape(plan.shapes(i)));
      if (offsets[i + 1] != at) differs = name + " (at job " + std::to_string(i) + ", or damaged)";
    }
  }
  if (!differs.empty()) {
    throw MergeError(shard.path + " has " + differs +
                     " that differs from this build's expansion of " + shard.job_file_path +
                     "; merge with the build that ran the shards");
  }
}

// False when `stop` was set before every row was copied.
bool copy_rows(const ShardHeader& shard, ResultsFile& out, const std::atomic<bool>* stop) {
  const FileHandle file = open_results_for_reading(shard.path);
  const ShardRange& r = shard.provenance.shard;
  for (std::uint64_t at = 0; at < r.size(); at += kCopyBlock) {
    if (stop && stop->load()) return false;
    const std::uint64_t n = std::min<std::uint64_t>(kCopyBlock, r.size() - at);
    const std::vector<std::uint8_t> done(shard.done.begin() + static_cast<std::ptrdiff_t>(at),
                                         shard.done.begin() + static_cast<std::ptrdiff_t>(at + n));
    if (std::none_of(done.begin(), done.end(), [](std::uint8_t d) { return d == 1; })) continue;
    try {
      out.write(read_job_records(file.get(), shard.path, r.begin + at, done));
    } catch (const Hdf5Error& e) {
      throw ResultsFileError(shard.path, std::string("is damaged: ") + e.what());
    }
  }
  return true;
}

}  // namespace

MergePlan check_shards(const std::vector<std::string>& paths, const MergeOptions& options) {
  if (paths.empty()) throw MergeError("give at least one shard file");
  MergePlan merge;
  for (const std::string& path : paths) {
    merge.shards.push_back(read_header(path));
    check_same_sweep(merge.shards.front(), merge.shards.back());
  }
  if (!options.allow_mixed_builds) check_builds(merge.shards);
  std::stable_sort(merge.shards.begin(), merge.shards.end(),
                   [](const ShardHeader& a, const ShardHeader& b) {
                     return a.provenance.shard.begin < b.provenance.shard.begin;
                   });
  check_no_overlap(merge.shards);
  merge.job_count = merge.shards.front().job_count;
  const std::vector<Gap> gaps = find_gaps(merge.shards, merge.job_count);
  std::uint64_t missing = 0;
  for (const Gap& g : gaps) missing += g.end - g.begin;
  merge.done = merge.job_count - missing;
  merge.missing = describe_gaps(gaps);
  if (missing > 0 && !options.partial) {
    throw MergeError(std::to_string(missing) + " of " + std::to_string(merge.job_count) +
                     " jobs are missing: " + merge.missing +
                     "; --partial merges what is done and leaves the rest to isac run --resume");
  }
  return merge;
}

bool write_merged(const std::string& out, const MergePlan& merge, const params::SweepPlan& plan,
                  const std::string& engine_version, const MergeOptions& options) {
  const ShardHeader& first = merge.shards.front();
  for (const ShardHeader& s : merge.shards) check_expansion(plan, s);
  for (const ShardHeader& s : merge.shards) {
    if (std::filesystem::exists(out) && std::filesystem::equivalent(out, s.path)) {
      throw MergeError(out + " is also one of the shards; write the merge to a new file");
    }
  }
  FileOrigin origin;
  if (first.provenance.recorded) origin.build = first.provenance.build;
  origin.shard = {0, 1, 0, merge.job_count};
  for (const ShardHeader& s : merge.shards)
    origin.runs.insert(origin.runs.end(), s.provenance.runs.begin(), s.provenance.runs.end());
  // Staged: OUT appears only once every row is in, so a merge that fails or
  // is stopped half-way leaves nothing that passes for a (partial) merge.
  ResultsFile file = ResultsFile::create_staged(out, plan, engine_version, options.force, origin);
  for (const ShardHeader& s : merge.shards) {
    if (!copy_rows(s, file, options.stop)) return false;
  }
  file.close();
  return true;
}

}  // namespace isac::io
