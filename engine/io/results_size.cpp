#include "engine/io/results_size.hpp"

#include <sys/statvfs.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "engine/io/results_error.hpp"
#include "engine/io/results_layout.hpp"
#include "engine/io/row_chunks.hpp"

namespace isac::io {

namespace {

// HDF5's object header and chunk index per dataset, and its B-tree entry per
// chunk: generous round figures, the estimate only has to be an upper bound.
constexpr std::uint64_t kDatasetOverhead = 4096;
constexpr std::uint64_t kChunkOverhead = 64;

std::uint64_t row_dataset_bytes(std::uint64_t rows, std::uint64_t row_bytes) {
  const std::uint64_t chunk = chunk_rows(rows, row_bytes);
  const std::uint64_t chunks = (rows + chunk - 1) / chunk;
  return allocated_bytes(rows, row_bytes) + kDatasetOverhead + chunks * kChunkOverhead;
}

}  // namespace

std::uint64_t results_file_bytes(const params::SweepPlan& plan) {
  const std::uint64_t jobs = plan.job_count();
  std::uint64_t bytes = 64 * 1024 + plan.job_file_text.size();
  for (const params::ParameterPoint& point : plan.points) bytes += point.json.size() + 16;
  bytes += plan.swept_keys.size() * (plan.points.size() * 16 + kDatasetOverhead);
  // The job table: point (int64), realization and algorithm (int32).
  bytes += row_dataset_bytes(jobs, 8) + 2 * row_dataset_bytes(jobs, 4);
  // Scalars and wall time (float64), status and history length (int32), done.
  bytes += (layout::scalar_fields().size() + 1) * row_dataset_bytes(jobs, 8);
  bytes += 2 * row_dataset_bytes(jobs, 4) + row_dataset_bytes(jobs, 1);
  const std::size_t per_point = plan.algorithms.size();
  for (const layout::ArrayField& f : layout::array_fields()) {
    std::uint64_t elements = 0;
    // Job index point * per_point * realizations + realization * per_point +
    // algorithm (sweep_plan.hpp): the first realization of each pair.
    for (std::size_t point = 0; point < plan.points.size(); ++point) {
      for (std::size_t a = 0; a < per_point; ++a) {
        const params::JobShapes s = plan.shapes((point * plan.realizations) * per_point + a);
        elements += static_cast<std::uint64_t>(layout::element_count(f.shape(s))) *
                    static_cast<std::uint64_t>(plan.realizations);
      }
    }
    bytes += row_dataset_bytes(elements, 8);
    bytes += row_dataset_bytes(jobs + 1, 8);                                   // offsets
    bytes += row_dataset_bytes(jobs, 8 * static_cast<std::uint64_t>(f.rank));  // shapes
  }
  return bytes;
}

void require_free_space(const std::string& path, std::uint64_t bytes, const std::string& remedy) {
  std::filesystem::path directory = std::filesystem::path(path).parent_path();
  if (directory.empty()) directory = ".";
  struct statvfs fs {};
  if (statvfs(directory.c_str(), &fs) != 0) return;  // unknown: let creation report it
  const std::uint64_t available = static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
  // A results file may not take the last of a disk that others share: it
  // leaves 5% of the file system, at most 10 GB, free.
  const std::uint64_t total = static_cast<std::uint64_t>(fs.f_blocks) * fs.f_frsize;
  const std::uint64_t reserve = std::min<std::uint64_t>(total / 20, 10'000'000'000ull);
  if (bytes > available || available - bytes < reserve) {
    throw ResultsFileError(path, "needs about " + format_bytes(bytes) + " but " +
                                     directory.string() + " has " + format_bytes(available) +
                                     " free, of which " + format_bytes(reserve) + " stays free; " +
                                     remedy);
  }
}

std::string format_bytes(std::uint64_t bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  double value = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (value >= 1000 && unit + 1 < std::size(units)) {
    value /= 1000;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.3g %s", value, units[unit]);
  return text;
}

}  // namespace isac::io
