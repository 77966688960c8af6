#pragma once
// The chunking of a row dataset as arithmetic, without HDF5: the writer
// (hdf5_datasets.cpp) chunks by it, and results_size.cpp estimates a file's
// size by it in `isac validate`, which links no HDF5.
#include <cstdint>

namespace isac::io {

// Rows per chunk of a row dataset, and the bytes its chunks take on disk
// (whole chunks are allocated, so the last one may pass the last row).
std::uint64_t chunk_rows(std::uint64_t rows, std::uint64_t row_bytes);
std::uint64_t allocated_bytes(std::uint64_t rows, std::uint64_t row_bytes);

}  // namespace isac::io
