#include "engine/io/results_validation.hpp"

#include <algorithm>
#include <cmath>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_layout.hpp"

namespace isac::io {

namespace {

// Whether every link on an absolute path exists (H5Lexists on "/a/b" fails,
// rather than answering false, when "/a" is missing).
bool link_exists(hid_t file_id, const std::string& path) {
  for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(file_id, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
  }
}

std::string dims_text(const std::vector<hsize_t>& dims) {
  std::string text = "(";
  for (std::size_t d = 0; d < dims.size(); ++d) {
    text += (d ? ", " : "") + std::to_string(dims[d]);
  }
  return text + (dims.size() == 1 ? ",)" : ")");
}

// The dataset at `name`, which must be a dataset of element class `type_class`
// and of exactly `dims`.
void require_dataset(hid_t file_id, const std::string& name, H5T_class_t type_class,
                     const std::vector<hsize_t>& dims, const std::string& path) {
  if (!link_exists(file_id, name)) throw_damaged(path, name + " is missing");
  H5O_info_t info{};
  if (H5Oget_info_by_name2(file_id, name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
      info.type != H5O_TYPE_DATASET) {
    throw_damaged(path, name + " is not a dataset");
  }
  const DatasetHandle dataset = open_dataset(file_id, name, path);
  const DatatypeHandle type(H5Dget_type(dataset.get()), path, "H5Dget_type(" + name + ")");
  if (H5Tget_class(type.get()) != type_class) {
    throw_damaged(path, name + " holds " + (type_class == H5T_FLOAT ? "non-float" : "non-integer") +
                            " values");
  }
  const std::vector<hsize_t> stored = dataset_dims(dataset, name, path);
  if (stored != dims) {
    throw_damaged(path, name + " has shape " + dims_text(stored) + ", expected " + dims_text(dims));
  }
}

void check_offsets(const std::vector<std::int64_t>& offsets, const std::string& name,
                   const std::string& path) {
  if (offsets.empty() || offsets.front() != 0) throw_damaged(path, name + " does not start at 0");
  for (std::size_t i = 1; i < offsets.size(); ++i) {
    if (offsets[i] < offsets[i - 1]) {
      throw_damaged(path, name + " decreases at job " + std::to_string(i - 1));
    }
  }
}

}  // namespace

void throw_damaged(const std::string& path, const std::string& problem) {
  throw ResultsFileError(path, "is damaged: " + problem);
}

void throw_damaged(const std::string& path, const Hdf5Error& error) {
  // Hdf5Error already names the file; say it once.
  std::string what = error.what();
  if (what.rfind(path + ": ", 0) == 0) what.erase(0, path.size() + 2);
  throw_damaged(path, what);
}

void check_results_layout(hid_t file_id, const ResultsManifest& m, const std::string& path) {
  const hsize_t jobs = m.job_count();
  for (const layout::ScalarField& f : layout::scalar_fields()) {
    require_dataset(file_id, layout::result_path(f.name), H5T_FLOAT, {jobs}, path);
  }
  require_dataset(file_id, layout::kStatus, H5T_INTEGER, {jobs}, path);
  require_dataset(file_id, layout::kHistoryLength, H5T_INTEGER, {jobs}, path);
  require_dataset(file_id, layout::kDone, H5T_INTEGER, {jobs}, path);
  require_dataset(file_id, layout::kWallTime, H5T_FLOAT, {jobs}, path);
  for (const layout::ArrayField& f : layout::array_fields()) {
    const std::string offsets_name = layout::offset_path(f.name);
    require_dataset(file_id, offsets_name, H5T_INTEGER, {jobs + 1}, path);
    require_dataset(file_id, layout::shape_path(f.name), H5T_INTEGER,
                    {jobs, static_cast<hsize_t>(f.rank)}, path);
    const auto offsets = read_all<std::int64_t>(file_id, offsets_name, path);
    check_offsets(offsets, offsets_name, path);
    require_dataset(file_id, layout::result_path(f.name), H5T_FLOAT,
                    {static_cast<hsize_t>(offsets.back())}, path);
  }
}

void check_done_flags(const std::vector<std::uint8_t>& done, const std::string& path) {
  for (std::size_t i = 0; i < done.size(); ++i) {
    if (done[i] > 1) {
      throw_damaged(path, std::string(layout::kDone) + " holds " + std::to_string(done[i]) +
                              " at job " + std::to_string(i) + " (flags are 0 or 1)");
    }
  }
}

void check_statuses(const std::vector<std::int32_t>& status, const std::string& path) {
  const auto low = static_cast<std::int32_t>(algorithms::JobStatus::ok);
  const auto high = static_cast<std::int32_t>(algorithms::JobStatus::failed);
  for (std::size_t i = 0; i < status.size(); ++i) {
    if (status[i] < low || status[i] > high) {
      throw_damaged(path, std::string(layout::kStatus) + " holds unknown status " +
                              std::to_string(status[i]) + " at job " + std::to_string(i));
    }
  }
}

void check_history_lengths(const std::vector<std::int32_t>& length,
                           const std::vector<std::int64_t>& history_offsets,
                           const std::string& path) {
  for (std::size_t i = 0; i < length.size() && i + 1 < history_offsets.size(); ++i) {
    if (length[i] < 0 || length[i] > history_offsets[i + 1] - history_offsets[i]) {
      throw_damaged(path, std::string(layout::kHistoryLength) + " holds " +
                              std::to_string(length[i]) + " at job " + std::to_string(i) +
                              ", outside its capacity");
    }
  }
}

void check_no_nan(const std::vector<double>& values, const std::string& dataset,
                  const std::string& path, std::size_t first) {
  const auto nan =
      std::find_if(values.begin(), values.end(), [](double v) { return std::isnan(v); });
  if (nan != values.end()) {
    throw_damaged(path, dataset + " holds NaN at element " +
                            std::to_string(first + static_cast<std::size_t>(nan - values.begin())));
  }
}

}  // namespace isac::io
