#pragma once
// Read access to a results file: the manifest, the per-job scalars and done
// mask, and any job's arrays. Opens read-only without taking HDF5's file lock,
// so a sweep that is still writing can be inspected; rows whose done flag is 0
// are not results yet.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/catalog/job_result.hpp"
#include "engine/io/hdf5_handle.hpp"
#include "engine/io/results_manifest.hpp"

namespace isac::io {

// One job's array: `values` reshapes to `shape` (row-major).
struct JobArray {
  std::vector<std::int64_t> shape;
  std::vector<double> values;
};

// Every job's array, flat: job i owns values[offsets[i]:offsets[i+1]].
struct FlatArray {
  std::vector<double> values;
  std::vector<std::int64_t> offsets;
};

// Opens a results file read-only without HDF5's file lock. Throws
// ResultsFileError if it is missing, a directory or not HDF5.
FileHandle open_results_for_reading(const std::string& path);

// How a reader trusts its file. `isolated`: the checks run first in a
// child process (results_check.hpp), so that a file on which libhdf5 itself
// crashes is refused, not fatal. `checked`: the caller has just had the same
// file pass that check (or is that child).
enum class ReaderTrust { isolated, checked };

class ResultsReader {
 public:
  // Throws ResultsFileError if the file is missing, not HDF5, not ours, or
  // damaged (results_validation.hpp: every dataset's shape is checked here).
  explicit ResultsReader(const std::string& path, ReaderTrust trust = ReaderTrust::isolated);

  const std::string& path() const { return path_; }
  const ResultsManifest& manifest() const { return manifest_; }
  std::size_t job_count() const { return manifest_.job_count(); }
  // For the readers of other parts of the file (provenance).
  hid_t hdf5_id() const { return file_.get(); }

  std::vector<std::uint8_t> done() const;
  // A per-job float64 column by name (layout::scalar_fields()); throws
  // std::invalid_argument for an unknown name.
  std::vector<double> scalar(const std::string& name) const;
  std::vector<algorithms::JobStatus> status() const;
  std::vector<std::int32_t> history_length() const;
  std::vector<double> wall_time() const;

  // An array (layout::array_fields(): energy_per_uav, trajectory, slot_rates,
  // slot_crbs, history) of one job; history is cut to its valid length.
  JobArray array(const std::string& name, std::size_t job) const;
  FlatArray array_all(const std::string& name) const;

  // Everything stored about one job, as the writer received it.
  algorithms::JobResult job(std::size_t index) const;

 private:
  void check_job(std::size_t index) const;
  void check_layout() const;

  std::string path_;
  FileHandle file_;
  ResultsManifest manifest_;
};

}  // namespace isac::io
