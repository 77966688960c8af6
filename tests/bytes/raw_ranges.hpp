#pragma once
// Where a results file keeps the rows of its datasets (raw data), as opposed
// to HDF5's own structures: a flipped byte of a row is a wrong number, one
// of a structure can send libhdf5 anywhere, so the strided sweep keeps every
// structure byte and samples the rows.
#include <cstdint>
#include <string>
#include <vector>

namespace isac::bytes {

struct ByteRange {
  std::uint64_t begin;
  std::uint64_t end;
};

// The raw-data extents of every dataset of the (valid) file at `path`:
// contiguous storage and every allocated chunk, sorted.
std::vector<ByteRange> raw_data_ranges(const std::string& path);

}  // namespace isac::bytes
