#pragma once
// How many bytes a results file will take before it is made, and whether its
// directory has them: every dataset is allocated in full at creation, so a
// sweep too large for the disk is refused up front instead of failing midway.
#include <cstdint>
#include <string>

#include "engine/params/sweep_plan.hpp"

namespace isac::io {

// An upper estimate of the size of the file made for `plan`: every row
// dataset rounded up to whole chunks, the manifest, and HDF5's per-dataset
// and per-chunk metadata. Cheap for any plan size: shapes depend on the point
// and the algorithm only, not on the realization.
std::uint64_t results_file_bytes(const params::SweepPlan& plan);

// Throws ResultsFileError naming `path`, the bytes needed and the bytes free
// when the file system holding `path` cannot take `bytes` and still keep 5%
// of its size (at most 10 GB) free; the message ends with `remedy`.
void require_free_space(const std::string& path, std::uint64_t bytes, const std::string& remedy);

// "89.1 GB", "312 kB": decimal units, three significant digits.
std::string format_bytes(std::uint64_t bytes);

}  // namespace isac::io
