#include "engine/io/results_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <system_error>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_layout.hpp"
#include "engine/io/results_manifest.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/io/results_size.hpp"
#include "engine/io/results_validation.hpp"

namespace isac::io {

namespace fs = std::filesystem;

namespace {

// What can be judged before taking the lock (whose file sits beside `path`).
void check_path(const std::string& path) {
  if (path.empty()) throw ResultsFileError("''", "is not a file name (the output path is empty)");
  std::error_code ec;
  const fs::path target(path);
  if (fs::is_directory(target, ec)) throw ResultsFileError(path, "is a directory");
  const fs::path parent = target.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw ResultsFileError(path,
                           "cannot be created: directory " + parent.string() + " does not exist");
  }
}

void check_creatable(const std::string& path, bool force) {
  std::error_code ec;
  if (fs::exists(path, ec) && !force) {
    throw ResultsFileError(path, "exists; use --force to overwrite or --resume to continue");
  }
}

FileHandle open_for_writing(const std::string& path) {
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (id < 0) {
    const std::string detail = hdf5_error_detail();
    const bool locked = detail.find("lock") != std::string::npos;
    throw ResultsFileError(path, "cannot be opened for writing (" + detail + ")" +
                                     (locked ? "; is another isac run writing it?" : ""));
  }
  return FileHandle(id, path, "H5Fopen");
}

void require_same_plan(const ResultsManifest& stored, const ResultsManifest& planned,
                       const std::string& path) {
  if (stored.job_file_hash != planned.job_file_hash ||
      stored.job_file_text != planned.job_file_text) {
    throw ResultsFileError(path, "was made from a different job file (" + stored.job_file_path +
                                     "); use --force to start over");
  }
  if (stored.seed != planned.seed) {
    throw ResultsFileError(path, "was made with seed " + std::to_string(stored.seed) + ", not " +
                                     std::to_string(planned.seed) + "; use --force to start over");
  }
  if (stored.algorithms != planned.algorithms || stored.job_point != planned.job_point ||
      stored.job_realization != planned.job_realization ||
      stored.job_algorithm != planned.job_algorithm) {
    throw ResultsFileError(path, "has a job table that differs from this engine's expansion of " +
                                     planned.job_file_path + "; use --force to start over");
  }
}

// The lock is held, so a temporary file left at `temporary` can only be from
// a creation that died; it is removed. Anything else there is refused, a
// symbolic link above all: H5Fcreate would follow it and truncate its target.
void clear_temporary(const std::string& path, const std::string& temporary) {
  struct stat info {};
  if (lstat(temporary.c_str(), &info) != 0) return;
  if (!S_ISREG(info.st_mode)) {
    throw ResultsFileError(path, "cannot be created: " + temporary + " is " +
                                     (S_ISLNK(info.st_mode) ? "a symbolic link" : "not a file") +
                                     "; remove it (isac never follows one)");
  }
  if (unlink(temporary.c_str()) != 0) {
    throw ResultsFileError(
        path, "cannot be created: " + temporary + " cannot be removed: " + std::strerror(errno));
  }
}

bool has_nan(const std::vector<double>& values) {
  return std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); });
}

}  // namespace

ResultsFile::ResultsFile(std::string path, FileHandle file, std::vector<params::JobShapes> shapes)
    : path_(std::move(path)), file_(std::move(file)), shapes_(std::move(shapes)) {}

std::vector<params::JobShapes> ResultsFile::plan_shapes(const params::SweepPlan& plan) {
  std::vector<params::JobShapes> shapes(plan.job_count());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    shapes[i] = plan.shapes(i);
    const params::JobShapes& s = shapes[i];
    if (s.uavs < 0 || s.slots < 0 || s.targets < 0 || s.history_capacity < 0) {
      throw std::logic_error("SweepPlan::shapes(" + std::to_string(i) + ") is negative");
    }
  }
  return shapes;
}

std::vector<std::int64_t> ResultsFile::offsets_of(std::size_t field) const {
  const layout::ArrayField& f = layout::array_fields()[field];
  std::vector<std::int64_t> offsets(shapes_.size() + 1, 0);
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    offsets[i + 1] = offsets[i] + layout::element_count(f.shape(shapes_[i]));
  }
  return offsets;
}

std::string ResultsFile::temporary_path(const std::string& path) {
  return path + ".isac-tmp";
}

ResultsFile ResultsFile::create(const std::string& path, const params::SweepPlan& plan,
                                const std::string& engine_version, bool force,
                                const FileOrigin& origin) {
  check_path(path);
  OutputLock lock = OutputLock::acquire(path);
  return create_locked(std::move(lock), path, plan, engine_version, force, origin);
}

ResultsFile ResultsFile::create_staged(const std::string& path, const params::SweepPlan& plan,
                                       const std::string& engine_version, bool force,
                                       const FileOrigin& origin) {
  check_path(path);
  OutputLock lock = OutputLock::acquire(path);
  return create_locked(std::move(lock), path, plan, engine_version, force, origin, true);
}

ResultsFile ResultsFile::resume(const std::string& path, const params::SweepPlan& plan) {
  check_path(path);
  OutputLock lock = OutputLock::acquire(path);
  return resume_locked(std::move(lock), path, plan);
}

ResultsFile ResultsFile::resume_or_create(const std::string& path, const params::SweepPlan& plan,
                                          const std::string& engine_version,
                                          const FileOrigin& origin) {
  check_path(path);
  OutputLock lock = OutputLock::acquire(path);
  std::error_code ec;
  if (fs::exists(path, ec)) return resume_locked(std::move(lock), path, plan);
  return create_locked(std::move(lock), path, plan, engine_version, false, origin);
}

ResultsFile ResultsFile::create_locked(OutputLock lock, const std::string& path,
                                       const params::SweepPlan& plan,
                                       const std::string& engine_version, bool force,
                                       const FileOrigin& origin, bool staged) {
  silence_hdf5_errors();
  check_creatable(path, force);
  // A staged file is a merge, whose size the sweep already fixed.
  require_free_space(
      path, results_file_bytes(plan),
      staged ? "free space or merge onto another file system" : "free space or lower realizations");
  const ResultsManifest manifest = manifest_from_plan(plan, engine_version);
  std::vector<params::JobShapes> shapes = plan_shapes(plan);
  const std::string temporary = temporary_path(path);
  clear_temporary(path, temporary);
  try {
    const ShardRange shard =
        origin.shard.count > 0 ? origin.shard : ShardRange{0, 1, 0, plan.job_count()};
    build_temporary(temporary, manifest, shapes, origin, shard,
                    shard.whole(plan.job_count()) ? nullptr : &shard);
    if (!staged) fs::rename(temporary, path);
  } catch (const Hdf5Error& e) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw ResultsFileError(path, std::string("cannot be created: ") + e.what());
  } catch (const fs::filesystem_error& e) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw ResultsFileError(path, std::string("cannot be created: ") + e.code().message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  if (staged) {
    ResultsFile file(temporary, FileHandle(), std::move(shapes));
    file.lock_ = std::move(lock);
    file.staged_ = StagedFile(temporary);
    file.published_path_ = path;
    file.file_ = open_for_writing(temporary);
    file.open_datasets();
    return file;
  }
  ResultsFile file(path, open_for_writing(path), std::move(shapes));
  file.lock_ = std::move(lock);
  file.open_datasets();
  return file;
}

void ResultsFile::build_temporary(const std::string& temporary, const ResultsManifest& manifest,
                                  const std::vector<params::JobShapes>& shapes,
                                  const FileOrigin& origin, const ShardRange& shard,
                                  const ShardRange* sparse) {
  // Default (earliest) file format on purpose: with the 1.10 "latest"
  // superblock, a writer killed with the file open leaves a flag that makes
  // every later open fail until `h5clear -s`.
  // Exclusive (O_EXCL): whatever appeared at `temporary` since
  // clear_temporary, a symbolic link included, makes this fail, not follow.
  const hid_t id = H5Fcreate(temporary.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) throw Hdf5Error(temporary, "H5Fcreate");
  ResultsFile building(temporary, FileHandle(id, temporary, "H5Fcreate"), shapes);
  try {
    write_manifest(building.file_.get(), manifest, temporary,
                   sparse ? Allocation::compressed : Allocation::early);
    write_provenance(building.file_.get(), origin.build, shard, origin.runs, temporary);
    building.create_datasets(sparse);
    building.close();
  } catch (const Hdf5Error&) {
    // A file whose writes failed (a full disk) must still be closed with
    // every object in it, or HDF5 tries again at exit on freed state.
    building.abandon();
    throw;
  }
}

ResultsFile ResultsFile::resume_locked(OutputLock lock, const std::string& path,
                                       const params::SweepPlan& plan) {
  silence_hdf5_errors();
  {
    // Judge the file read-only first (ResultsReader checks every dataset's
    // shape): a file that is not ours or is damaged is never opened for
    // writing, not even briefly.
    const ResultsReader existing(path);
    require_same_plan(existing.manifest(),
                      manifest_from_plan(plan, existing.manifest().engine_version), path);
  }
  FileHandle handle = open_for_writing(path);
  ResultsFile file(path, std::move(handle), plan_shapes(plan));
  file.lock_ = std::move(lock);
  try {
    file.open_datasets();
    for (std::size_t f = 0; f < file.arrays_.size(); ++f) {
      const char* name = layout::array_fields()[f].name;
      const auto stored_offsets =
          read_all<std::int64_t>(file.file_.get(), layout::offset_path(name), path);
      if (stored_offsets != file.arrays_[f].offsets) {
        throw ResultsFileError(path, std::string("has ") + name +
                                         " shapes that differ from this plan's; use --force "
                                         "to start over");
      }
    }
    file.done_ = read_all<std::uint8_t>(file.file_.get(), layout::kDone, path);
  } catch (const Hdf5Error& e) {
    throw_damaged(path, e);
  }
  if (file.done_.size() != file.shapes_.size()) {
    throw_damaged(path, std::string(layout::kDone) + " does not have one row per job");
  }
  check_done_flags(file.done_, path);
  return file;
}

void ResultsFile::create_datasets(const ShardRange* sparse) {
  const hid_t id = file_.get();
  const hsize_t jobs = shapes_.size();
  // A shard file allocates the rows of its own jobs now, so that writing them
  // changes raw data only; the rows of other shards' jobs never take space.
  // Its chunks are an eighth of its rows at most, so that the chunks at
  // either end of its range pad it by a quarter at most.
  const auto make = [&](const std::string& name, hid_t type, hsize_t rows, hsize_t first,
                        hsize_t count) {
    const DatasetHandle dataset = create_row_dataset(
        id, name, type, {rows}, path_, sparse ? Allocation::on_write : Allocation::early,
        sparse ? std::max<hsize_t>(1, (count + 7) / 8) : 0);
    if (sparse) allocate_rows(dataset, type, first, count, name, path_);
  };
  const hsize_t first = sparse ? sparse->begin : 0;
  const hsize_t count = sparse ? sparse->size() : jobs;
  // A shard's copies of the sweep-wide tables are written once, here.
  const Allocation tables = sparse ? Allocation::compressed : Allocation::early;
  create_group(id, layout::kResultsGroup, path_);
  for (const layout::ScalarField& f : layout::scalar_fields()) {
    make(layout::result_path(f.name), native_type<double>(), jobs, first, count);
  }
  make(layout::kStatus, native_type<std::int32_t>(), jobs, first, count);
  make(layout::kHistoryLength, native_type<std::int32_t>(), jobs, first, count);
  make(layout::kDone, native_type<std::uint8_t>(), jobs, first, count);
  make(layout::kWallTime, native_type<double>(), jobs, first, count);
  for (std::size_t f = 0; f < layout::array_fields().size(); ++f) {
    const layout::ArrayField& field = layout::array_fields()[f];
    const std::vector<std::int64_t> offsets = offsets_of(f);
    const auto at = [&](hsize_t job) { return static_cast<hsize_t>(offsets[job]); };
    make(layout::result_path(field.name), native_type<double>(), at(jobs), at(first),
         at(first + count) - at(first));
    write_row_table(id, layout::offset_path(field.name), {jobs + 1}, offsets, path_, tables);
    const auto rank = static_cast<std::size_t>(field.rank);
    std::vector<std::int64_t> shape_rows;
    shape_rows.reserve(shapes_.size() * rank);
    for (const params::JobShapes& s : shapes_) {
      const layout::ArrayShape shape = field.shape(s);
      shape_rows.insert(shape_rows.end(), shape.begin(), shape.begin() + field.rank);
    }
    write_row_table(id, layout::shape_path(field.name), {jobs, rank}, shape_rows, path_, tables);
  }
}

void ResultsFile::open_datasets() {
  const hid_t id = file_.get();
  scalars_.clear();
  for (const layout::ScalarField& f : layout::scalar_fields()) {
    scalars_.push_back(open_dataset(id, layout::result_path(f.name), path_));
  }
  status_ = open_dataset(id, layout::kStatus, path_);
  history_length_ = open_dataset(id, layout::kHistoryLength, path_);
  wall_time_ = open_dataset(id, layout::kWallTime, path_);
  done_dataset_ = open_dataset(id, layout::kDone, path_);
  arrays_.clear();
  for (std::size_t f = 0; f < layout::array_fields().size(); ++f) {
    arrays_.push_back({open_dataset(id, layout::result_path(layout::array_fields()[f].name), path_),
                       offsets_of(f)});
  }
  done_.assign(shapes_.size(), 0);
}

std::size_t ResultsFile::done_count() const {
  return static_cast<std::size_t>(std::count(done_.begin(), done_.end(), std::uint8_t{1}));
}

std::vector<double> ResultsFile::scalar(const std::string& name) const {
  return read_all<double>(file_.get(), layout::result_path(name.c_str()), path_);
}

void ResultsFile::check(const JobRecord& record) const {
  const auto& [index, result] = record;
  const std::string job = path_ + ": job " + std::to_string(index);
  if (index >= shapes_.size()) {
    throw std::logic_error(job + " is out of range (" + std::to_string(shapes_.size()) + " jobs)");
  }
  if (done_[index] != 0) throw std::logic_error(job + " is already done");
  const auto status = static_cast<std::int32_t>(result.status);
  if (status < static_cast<std::int32_t>(algorithms::JobStatus::ok) ||
      status > static_cast<std::int32_t>(algorithms::JobStatus::failed)) {
    throw std::logic_error(job + " has unknown status " + std::to_string(status));
  }
  for (const layout::ScalarField& f : layout::scalar_fields()) {
    if (std::isnan(f.get(result))) throw std::logic_error(job + ": " + f.name + " is NaN");
  }
  if (std::isnan(result.wall_time_s)) throw std::logic_error(job + ": wall_time_s is NaN");
  for (const layout::ArrayField& f : layout::array_fields()) {
    const std::vector<double>& values = f.get(result);
    const auto expected = static_cast<std::size_t>(layout::element_count(f.shape(shapes_[index])));
    // A failed job may have no arrays at all; its rows are then left zero.
    const bool absent = values.empty() && result.status == algorithms::JobStatus::failed;
    const bool fits =
        absent || (f.up_to_capacity ? values.size() <= expected : values.size() == expected);
    if (!fits) {
      throw std::logic_error(job + ": " + f.name + " has " + std::to_string(values.size()) +
                             " values, expected " + (f.up_to_capacity ? "at most " : "") +
                             std::to_string(expected));
    }
    if (has_nan(values)) throw std::logic_error(job + ": " + f.name + " contains NaN");
  }
}

void ResultsFile::write(std::span<const JobRecord> batch) {
  if (!file_.valid()) throw std::logic_error(path_ + ": write after close");
  std::vector<const JobRecord*> sorted;
  sorted.reserve(batch.size());
  for (const JobRecord& record : batch) {
    check(record);
    sorted.push_back(&record);
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const JobRecord* a, const JobRecord* b) { return a->first < b->first; });
  for (std::size_t k = 1; k < sorted.size(); ++k) {
    if (sorted[k]->first == sorted[k - 1]->first) {
      throw std::logic_error(path_ + ": job " + std::to_string(sorted[k]->first) +
                             " appears twice in one batch");
    }
  }
  // Runs of consecutive job indices: one hyperslab per dataset per run.
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t begin = 0; begin < sorted.size();) {
    std::size_t end = begin + 1;
    while (end < sorted.size() && sorted[end]->first == sorted[end - 1]->first + 1) ++end;
    runs.emplace_back(begin, end);
    begin = end;
  }
  for (const auto& [begin, end] : runs) write_run(sorted, begin, end);
  flush();
  for (const auto& [begin, end] : runs) write_done(sorted[begin]->first, end - begin);
  flush();
  for (const JobRecord* record : sorted) done_[record->first] = 1;
}

void ResultsFile::write_run(const std::vector<const JobRecord*>& sorted, std::size_t begin,
                            std::size_t end) {
  const std::size_t first = sorted[begin]->first;
  const std::size_t count = end - begin;
  std::vector<double> column(count);
  for (std::size_t f = 0; f < scalars_.size(); ++f) {
    const layout::ScalarField& field = layout::scalar_fields()[f];
    for (std::size_t k = 0; k < count; ++k) column[k] = field.get(sorted[begin + k]->second);
    write_rows(scalars_[f], first, count, column.data(), layout::result_path(field.name), path_);
  }
  for (std::size_t k = 0; k < count; ++k) column[k] = sorted[begin + k]->second.wall_time_s;
  write_rows(wall_time_, first, count, column.data(), layout::kWallTime, path_);

  std::vector<std::int32_t> status(count), history_length(count);
  for (std::size_t k = 0; k < count; ++k) {
    const algorithms::JobResult& r = sorted[begin + k]->second;
    status[k] = static_cast<std::int32_t>(r.status);
    history_length[k] = static_cast<std::int32_t>(r.history.size());
  }
  write_rows(status_, first, count, status.data(), layout::kStatus, path_);
  write_rows(history_length_, first, count, history_length.data(), layout::kHistoryLength, path_);

  std::vector<double> block;
  for (std::size_t f = 0; f < arrays_.size(); ++f) {
    const layout::ArrayField& field = layout::array_fields()[f];
    const std::vector<std::int64_t>& offsets = arrays_[f].offsets;
    const std::int64_t base = offsets[first];
    // Zero-filled, so the unused tail of a capacity-sized block is always 0.
    block.assign(static_cast<std::size_t>(offsets[first + count] - base), 0.0);
    for (std::size_t k = 0; k < count; ++k) {
      const std::vector<double>& values = field.get(sorted[begin + k]->second);
      std::copy(values.begin(), values.end(), block.begin() + (offsets[first + k] - base));
    }
    write_rows(arrays_[f].data, static_cast<hsize_t>(base), block.size(), block.data(),
               layout::result_path(field.name), path_);
  }
}

void ResultsFile::write_done(std::size_t first, std::size_t count) {
  const std::vector<std::uint8_t> ones(count, 1);
  write_rows(done_dataset_, first, count, ones.data(), layout::kDone, path_);
}

void ResultsFile::flush() {
  check_hdf5(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), path_, "H5Fflush");
}

void ResultsFile::release_datasets() {
  scalars_.clear();
  arrays_.clear();
  status_ = DatasetHandle();
  history_length_ = DatasetHandle();
  wall_time_ = DatasetHandle();
  done_dataset_ = DatasetHandle();
}

void ResultsFile::close() {
  if (!file_.valid()) return;
  flush();
  release_datasets();
  file_.close(path_, "H5Fclose");
  if (staged_.pending()) {
    std::error_code ec;
    fs::rename(path_, published_path_, ec);
    if (ec) throw ResultsFileError(published_path_, "cannot be written: " + ec.message());
    staged_.published();
    path_ = published_path_;
  }
  lock_ = OutputLock();
}

ResultsFile::StagedFile& ResultsFile::StagedFile::operator=(StagedFile&& other) noexcept {
  if (this != &other) {
    if (pending()) unlink(temporary_.c_str());
    temporary_ = std::exchange(other.temporary_, {});
  }
  return *this;
}

ResultsFile::StagedFile::~StagedFile() {
  if (pending()) unlink(temporary_.c_str());
}

void ResultsFile::abandon() noexcept {
  release_datasets();
  file_ = FileHandle();
}

}  // namespace isac::io
