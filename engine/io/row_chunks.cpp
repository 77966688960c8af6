#include "engine/io/row_chunks.hpp"

#include <algorithm>

namespace isac::io {

namespace {

// About 256 KiB per chunk: large enough that a batch of rows is one or two
// chunks, small enough that reading one job's arrays stays cheap.
constexpr std::uint64_t kChunkBytes = 256 * 1024;

}  // namespace

std::uint64_t chunk_rows(std::uint64_t rows, std::uint64_t row_bytes) {
  return std::clamp<std::uint64_t>(kChunkBytes / std::max<std::uint64_t>(row_bytes, 1), 1,
                                   std::max<std::uint64_t>(rows, 1));
}

std::uint64_t allocated_bytes(std::uint64_t rows, std::uint64_t row_bytes) {
  const std::uint64_t chunk = chunk_rows(rows, row_bytes);
  return (std::max<std::uint64_t>(rows, 1) + chunk - 1) / chunk * chunk *
         std::max<std::uint64_t>(row_bytes, 1);
}

}  // namespace isac::io
