#include "engine/io/results_rows.hpp"

#include <algorithm>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_layout.hpp"
#include "engine/io/results_validation.hpp"

namespace isac::io {

namespace {

template <class T>
std::vector<T> read_range(hid_t file_id, const std::string& name, std::size_t first,
                          std::size_t count, const std::string& path) {
  std::vector<T> values(count);
  read_rows(open_dataset(file_id, name, path), native_type<T>(), first, count, values.data(), name,
            path);
  return values;
}

}  // namespace

std::vector<std::uint8_t> read_done_rows(hid_t file_id, const std::string& path, std::size_t first,
                                         std::size_t count) {
  return read_range<std::uint8_t>(file_id, layout::kDone, first, count, path);
}

std::vector<JobRecord> read_job_records(hid_t file_id, const std::string& path, std::size_t first,
                                        const std::vector<std::uint8_t>& done) {
  const std::size_t count = done.size();
  std::vector<JobRecord> records(count);
  for (std::size_t k = 0; k < count; ++k) records[k].first = first + k;
  for (const layout::ScalarField& f : layout::scalar_fields()) {
    const auto column =
        read_range<double>(file_id, layout::result_path(f.name), first, count, path);
    for (std::size_t k = 0; k < count; ++k) f.set(records[k].second, column[k]);
  }
  const auto status = read_range<std::int32_t>(file_id, layout::kStatus, first, count, path);
  const auto length = read_range<std::int32_t>(file_id, layout::kHistoryLength, first, count, path);
  const auto wall = read_range<double>(file_id, layout::kWallTime, first, count, path);
  check_no_nan(wall, layout::kWallTime, path, first);
  for (std::size_t k = 0; k < count; ++k) {
    records[k].second.status = static_cast<algorithms::JobStatus>(status[k]);
    records[k].second.wall_time_s = wall[k];
  }
  for (const layout::ArrayField& f : layout::array_fields()) {
    const std::string offset_name = layout::offset_path(f.name);
    const auto offsets = read_range<std::int64_t>(file_id, offset_name, first, count + 1, path);
    if (!std::is_sorted(offsets.begin(), offsets.end()) || offsets.front() < 0) {
      throw ResultsFileError(path, "is damaged: " + offset_name + " decreases");
    }
    const auto values = read_range<double>(
        file_id, layout::result_path(f.name), static_cast<std::size_t>(offsets[0]),
        static_cast<std::size_t>(offsets[count] - offsets[0]), path);
    // The writer would refuse a NaN as a bug of ours; it is damage to the input.
    check_no_nan(values, layout::result_path(f.name), path, static_cast<std::size_t>(offsets[0]));
    for (std::size_t k = 0; k < count; ++k) {
      auto begin = values.begin() + (offsets[k] - offsets[0]);
      auto end = values.begin() + (offsets[k + 1] - offsets[0]);
      if (f.up_to_capacity) {
        end = begin + std::clamp<std::int64_t>(length[k], 0, end - begin);
      }
      f.ref(records[k].second).assign(begin, end);
    }
  }
  std::vector<JobRecord> kept;
  kept.reserve(count);
  for (std::size_t k = 0; k < count; ++k)
    if (done[k] == 1) kept.push_back(std::move(records[k]));
  return kept;
}

}  // namespace isac::io
