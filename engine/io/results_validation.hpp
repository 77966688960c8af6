#pragma once
// The checks a results file passes before anything reads its rows: every
// dataset the layout names is present, has the element class and the shape
// the manifest's job count implies, and the offset tables of the per-job
// arrays start at 0, never decrease and end at their data's length. Without
// them, a file shortened or edited by hand (h5py) would make summary and
// export read past their buffers; with them it is refused as "damaged".
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <hdf5.h>

#include "engine/catalog/job_result.hpp"
#include "engine/io/hdf5_error.hpp"
#include "engine/io/results_manifest.hpp"

namespace isac::io {

// Throws ResultsFileError("<path>: is damaged: <dataset> ...") on the first
// dataset that is missing, of the wrong class, or of the wrong shape.
void check_results_layout(hid_t file_id, const ResultsManifest& manifest, const std::string& path);

// Value checks of the per-job flags, shared by the reader and the writer:
// done flags are 0 or 1, statuses are known, history lengths fit their
// capacity (offsets of the history array).
void check_done_flags(const std::vector<std::uint8_t>& done, const std::string& path);
void check_statuses(const std::vector<std::int32_t>& status, const std::string& path);
void check_history_lengths(const std::vector<std::int32_t>& length,
                           const std::vector<std::int64_t>& history_offsets,
                           const std::string& path);

// The writer refuses NaN, so a NaN in a file was put there by hand.
// `values` are the dataset's elements from `first` on.
void check_no_nan(const std::vector<double>& values, const std::string& dataset,
                  const std::string& path, std::size_t first = 0);

// "<path>: is damaged: <problem>", the message of every check above; also
// used to report an HDF5 failure on a file that is ours.
[[noreturn]] void throw_damaged(const std::string& path, const std::string& problem);
[[noreturn]] void throw_damaged(const std::string& path, const Hdf5Error& error);

}  // namespace isac::io
