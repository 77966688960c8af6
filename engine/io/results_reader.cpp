#include "engine/io/results_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/hdf5_structure.hpp"
#include "engine/io/results_check.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_layout.hpp"
#include "engine/io/results_validation.hpp"

namespace isac::io {

FileHandle open_results_for_reading(const std::string& path) {
  silence_hdf5_errors();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ResultsFileError(path, "does not exist");
  if (std::filesystem::is_directory(path, ec)) throw ResultsFileError(path, "is a directory");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw ResultsFileError(path, "is not an HDF5 file");
  check_hdf5_structure(path);
  PropertyListHandle fapl(H5Pcreate(H5P_FILE_ACCESS), path, "H5Pcreate(file access)");
  // A running sweep holds an exclusive lock; reading its finished rows is safe
  // because their metadata never changes after creation.
  check_hdf5(H5Pset_file_locking(fapl.get(), 0, 1), path, "H5Pset_file_locking");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
  if (id < 0) throw ResultsFileError(path, "cannot be opened (" + hdf5_error_detail() + ")");
  return FileHandle(id, path, "H5Fopen");
}

namespace {

const layout::ArrayField& array_field(const std::string& name) {
  for (const layout::ArrayField& f : layout::array_fields()) {
    if (name == f.name) return f;
  }
  throw std::invalid_argument("unknown per-job array '" + name + "'");
}

// Whether a stored shape row has non-negative entries whose product is `size`.
bool shape_fits(const std::vector<std::int64_t>& shape, std::int64_t size) {
  std::int64_t product = 1;
  for (const std::int64_t d : shape) {
    if (d < 0 || __builtin_mul_overflow(product, d, &product)) return false;
  }
  return product == size;
}

}  // namespace

ResultsReader::ResultsReader(const std::string& path, ReaderTrust trust) : path_(path) {
  silence_hdf5_errors();
  if (trust == ReaderTrust::isolated) check_results_isolated(path_);
  file_ = open_results_for_reading(path_);
  manifest_ = read_manifest(file_.get(), path_);
  check_layout();
}

void ResultsReader::check_layout() const {
  try {
    check_results_layout(file_.get(), manifest_, path_);
    check_done_flags(done(), path_);
    status();
    check_history_lengths(
        history_length(),
        read_all<std::int64_t>(file_.get(), layout::offset_path("history"), path_), path_);
  } catch (const Hdf5Error& e) {
    throw_damaged(path_, e);
  }
}

void ResultsReader::check_job(std::size_t index) const {
  if (index >= job_count()) {
    throw std::invalid_argument(path_ + ": job " + std::to_string(index) + " does not exist (" +
                                std::to_string(job_count()) + " jobs)");
  }
}

std::vector<std::uint8_t> ResultsReader::done() const try {
  // Read again on each call: a running sweep keeps setting flags.
  std::vector<std::uint8_t> flags = read_all<std::uint8_t>(file_.get(), layout::kDone, path_);
  check_done_flags(flags, path_);
  return flags;
} catch (const Hdf5Error& e) {
  throw_damaged(path_, e);
}

std::vector<double> ResultsReader::scalar(const std::string& name) const try {
  const auto& fields = layout::scalar_fields();
  if (std::none_of(fields.begin(), fields.end(),
                   [&](const layout::ScalarField& f) { return name == f.name; })) {
    throw std::invalid_argument("unknown per-job scalar '" + name + "'");
  }
  const std::string dataset = layout::result_path(name.c_str());
  std::vector<double> values = read_all<double>(file_.get(), dataset, path_);
  check_no_nan(values, dataset, path_);
  return values;
} catch (const Hdf5Error& e) {
  throw_damaged(path_, e);
}

std::vector<algorithms::JobStatus> ResultsReader::status() const try {
  const auto raw = read_all<std::int32_t>(file_.get(), layout::kStatus, path_);
  check_statuses(raw, path_);
  std::vector<algorithms::JobStatus> status(raw.size());
  std::transform(raw.begin(), raw.end(), status.begin(),
                 [](std::int32_t s) { return static_cast<algorithms::JobStatus>(s); });
  return status;
} catch (const Hdf5Error& e) {
  throw_damaged(path_, e);
}

std::vector<std::int32_t> ResultsReader::history_length() const try {
  return read_all<std::int32_t>(file_.get(), layout::kHistoryLength, path_);
} catch (const Hdf5Error& e) {
  throw_damaged(path_, e);
}

std::vector<double> ResultsReader::wall_time() const try {
  return read_all<double>(file_.get(), layout::kWallTime, path_);
} catch (const Hdf5Error& e) {
  throw_damaged(path_, e);
}

JobArray ResultsReader::array(const std::string& name, std::size_t job) const try {
  check_job(job);
  const layout::ArrayField& field = array_field(name);
  const hid_t id = file_.get();
  const std::string data_path = layout::result_path(field.name);
  const std::string offset_path = layout::offset_path(field.name);
  const std::string shape_path = layout::shape_path(field.name);

  std::int64_t bounds[2] = {0, 0};
  read_rows(open_dataset(id, offset_path, path_), native_type<std::int64_t>(), job, 2, bounds,
            offset_path, path_);
  JobArray out;
  out.shape.resize(static_cast<std::size_t>(field.rank));
  read_rows(open_dataset(id, shape_path, path_), native_type<std::int64_t>(), job, 1,
            out.shape.data(), shape_path, path_);
  if (bounds[1] < bounds[0])
    throw_damaged(path_, offset_path + " decreases at job " + std::to_string(job));
  if (!field.up_to_capacity && !shape_fits(out.shape, bounds[1] - bounds[0])) {
    throw_damaged(path_,
                  shape_path + " at job " + std::to_string(job) + " does not match " + offset_path);
  }
  out.values.resize(static_cast<std::size_t>(bounds[1] - bounds[0]));
  read_rows(open_dataset(id, data_path, path_), native_type<double>(),
            static_cast<hsize_t>(bounds[0]), out.values.size(), out.values.data(), data_path,
            path_);
  check_no_nan(out.values, data_path, path_);
  if (field.up_to_capacity) {
    std::int32_t length = 0;
    read_rows(open_dataset(id, layout::kHistoryLength, path_), native_type<std::int32_t>(), job, 1,
              &length, layout::kHistoryLength, path_);
    const auto valid =
        std::min<std::size_t>(static_cast<std::size_t>(std::max(length, 0)), out.values.size());
    out.values.resize(valid);
    out.shape = {static_cast<std::int64_t>(valid)};
  }
  return out;
} catch (const Hdf5Error& e) {
  throw_damaged(path_, e);
}

FlatArray ResultsReader::array_all(const std::string& name) const try {
  const layout::ArrayField& field = array_field(name);
  FlatArray out;
  out.values = read_all<double>(file_.get(), layout::result_path(field.name), path_);
  check_no_nan(out.values, layout::result_path(field.name), path_);
  out.offsets = read_all<std::int64_t>(file_.get(), layout::offset_path(field.name), path_);
  if (out.offsets.size() != job_count() + 1 ||
      (!out.offsets.empty() &&
       out.offsets.back() != static_cast<std::int64_t>(out.values.size()))) {
    throw ResultsFileError(path_, "is damaged: " + layout::offset_path(field.name) +
                                      " does not match " + layout::result_path(field.name));
  }
  return out;
} catch (const Hdf5Error& e) {
  throw_damaged(path_, e);
}

algorithms::JobResult ResultsReader::job(std::size_t index) const try {
  check_job(index);
  const hid_t id = file_.get();
  algorithms::JobResult r;
  for (const layout::ScalarField& f : layout::scalar_fields()) {
    const std::string p = layout::result_path(f.name);
    double v = 0;
    read_rows(open_dataset(id, p, path_), native_type<double>(), index, 1, &v, p, path_);
    check_no_nan({v}, p, path_);
    f.set(r, v);
  }
  std::int32_t status = 0;
  read_rows(open_dataset(id, layout::kStatus, path_), native_type<std::int32_t>(), index, 1,
            &status, layout::kStatus, path_);
  check_statuses({status}, path_);
  r.status = static_cast<algorithms::JobStatus>(status);
  read_rows(open_dataset(id, layout::kWallTime, path_), native_type<double>(), index, 1,
            &r.wall_time_s, layout::kWallTime, path_);
  for (const layout::ArrayField& f : layout::array_fields()) {
    f.ref(r) = array(f.name, index).values;
  }
  return r;
} catch (const Hdf5Error& e) {
  throw_damaged(path_, e);
}

}  // namespace isac::io
