#pragma once
// The writer of a results file (layout: docs/results-format.md).
//
// Every dataset is created at its full size when the file is made, so writing
// a job touches raw data only. A batch's rows are written and flushed before
// their `done` flags are set and flushed, so a done flag on disk always means
// the row is on disk: a writer killed at any point leaves a file that resume()
// accepts and completes to the same contents as an uninterrupted run.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/catalog/job_result.hpp"
#include "engine/io/hdf5_handle.hpp"
#include "engine/io/output_lock.hpp"
#include "engine/io/results_manifest.hpp"
#include "engine/io/results_provenance.hpp"
#include "engine/params/sweep_plan.hpp"

namespace isac::io {

using JobRecord = std::pair<std::size_t, algorithms::JobResult>;

class ResultsFile {
 public:
  // Every way to open a results file for writing first takes its OutputLock
  // (output_lock.hpp) and keeps it until the file is closed: a
  // second writer on the same path, with or without --force, is refused
  // (ResultsFileError) instead of racing the first.

  // Makes a new file for `plan`, written as temporary_path(path) and then
  // renamed, so `path` never holds a half-made file. Throws ResultsFileError
  // if `path` is empty, exists and !force, cannot be created, or would not
  // fit in the free space of its file system. `origin` is recorded as the
  // file's provenance; a shard origin allocates only the shard's rows.
  static ResultsFile create(const std::string& path, const params::SweepPlan& plan,
                            const std::string& engine_version, bool force,
                            const FileOrigin& origin = FileOrigin());

  // Reopens a file made from the same job file (same hash, text and seed) to
  // write the jobs that are not done yet. Throws ResultsFileError if the file
  // is missing, not HDF5, not a results file, damaged, or made from another
  // job file; it is then left untouched.
  static ResultsFile resume(const std::string& path, const params::SweepPlan& plan);

  // resume() when `path` exists, create() otherwise (a run killed before its
  // file was complete left none): what `isac run --resume` does, so that a
  // retry loop can always resume.
  static ResultsFile resume_or_create(const std::string& path, const params::SweepPlan& plan,
                                      const std::string& engine_version,
                                      const FileOrigin& origin = FileOrigin());

  // create() for a file that must not exist until complete (isac merge): it
  // stays at temporary_path(path), written there, and close() renames it to
  // `path`. Destroyed without close() (a failure, a stop signal), it leaves
  // neither, and an existing `path` (with force) as it was.
  static ResultsFile create_staged(const std::string& path, const params::SweepPlan& plan,
                                   const std::string& engine_version, bool force,
                                   const FileOrigin& origin);

  // The name a file is built under before it is renamed to `path`.
  static std::string temporary_path(const std::string& path);

  ResultsFile(ResultsFile&&) noexcept = default;
  ResultsFile& operator=(ResultsFile&&) noexcept = default;
  ~ResultsFile() = default;

  const std::string& path() const { return path_; }
  std::size_t job_count() const { return done_.size(); }
  // done()[i] == 1 when job i's results are in the file.
  const std::vector<std::uint8_t>& done() const { return done_; }
  std::size_t done_count() const;
  // A per-job float64 column (layout::scalar_fields()) as it stands: what a
  // precision-driven run decides from (precision_rule.hpp).
  std::vector<double> scalar(const std::string& name) const;
  // For the provenance run log, which shares the open file.
  hid_t hdf5_id() const { return file_.get(); }

  // Writes results of any jobs, in any order. The whole batch is checked first
  // and nothing is written if any record is wrong: an index out of range, a
  // job repeated or already done, an array whose size differs from
  // plan.shapes(i), an unknown status or a NaN are bugs upstream and throw
  // std::logic_error. A job with status `failed` may leave any array empty;
  // its rows are then stored as zeros.
  void write(std::span<const JobRecord> batch);

  // Flushes and closes, reporting a failure (the destructor closes silently),
  // renames a staged file into place, then releases the lock.
  void close();

 private:
  struct ArrayStore {
    DatasetHandle data;
    std::vector<std::int64_t> offsets;  // job_count + 1 entries
  };

  // Removes a staged file that was never renamed into place.
  class StagedFile {
   public:
    StagedFile() = default;
    explicit StagedFile(std::string temporary) : temporary_(std::move(temporary)) {}
    StagedFile(StagedFile&& other) noexcept : temporary_(std::exchange(other.temporary_, {})) {}
    StagedFile& operator=(StagedFile&& other) noexcept;
    StagedFile(const StagedFile&) = delete;
    StagedFile& operator=(const StagedFile&) = delete;
    ~StagedFile();
    bool pending() const { return !temporary_.empty(); }
    void published() { temporary_.clear(); }

   private:
    std::string temporary_;
  };

  ResultsFile(std::string path, FileHandle file, std::vector<params::JobShapes> shapes);
  static ResultsFile create_locked(OutputLock lock, const std::string& path,
                                   const params::SweepPlan& plan, const std::string& engine_version,
                                   bool force, const FileOrigin& origin, bool staged = false);
  static ResultsFile resume_locked(OutputLock lock, const std::string& path,
                                   const params::SweepPlan& plan);
  static void build_temporary(const std::string& temporary, const ResultsManifest& manifest,
                              const std::vector<params::JobShapes>& shapes,
                              const FileOrigin& origin, const ShardRange& shard,
                              const ShardRange* sparse);
  void release_datasets();
  void abandon() noexcept;
  static std::vector<params::JobShapes> plan_shapes(const params::SweepPlan& plan);
  std::vector<std::int64_t> offsets_of(std::size_t field) const;
  void create_datasets(const ShardRange* sparse);
  void open_datasets();
  void check(const JobRecord& record) const;
  void write_run(const std::vector<const JobRecord*>& sorted, std::size_t begin, std::size_t end);
  void write_done(std::size_t first, std::size_t count);
  void flush();

  // Destroyed last to first: the file is closed, then a staged file that was
  // not published is removed, then the lock released.
  OutputLock lock_;
  StagedFile staged_;
  std::string published_path_;  // where close() renames a staged file
  std::string path_;
  FileHandle file_;
  std::vector<params::JobShapes> shapes_;
  std::vector<DatasetHandle> scalars_;  // parallel to layout::scalar_fields()
  DatasetHandle status_;
  DatasetHandle history_length_;
  DatasetHandle wall_time_;
  DatasetHandle done_dataset_;
  std::vector<ArrayStore> arrays_;  // parallel to layout::array_fields()
  std::vector<std::uint8_t> done_;
};

}  // namespace isac::io
