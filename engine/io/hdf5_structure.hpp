#pragma once
// Checks of the HDF5 structures that HDF5 1.10 trusts, made on the raw bytes
// before HDF5 opens the file. The superblock: see superblock_problem in the
// .cpp. The global heap collections, before HDF5 reads any of them.
// Every variable-length string of a results file (attributes, the job text,
// the string tables) lives in one; HDF5 1.10 trusts their object sizes, so a
// single damaged byte there makes it loop forever, allocate gigabytes, or
// read out of bounds while reading a string. The format is simple (HDF5
// file format spec, "Global Heap"): "GCOL", version 1, three reserved
// bytes, the collection size, then objects of a 16-byte header (index,
// reference count, reserved, size) and data padded to 8 bytes.
#include <cstdint>
#include <string>

namespace isac::io {

// How much of a file is searched: a results file writes all its strings at
// creation (manifest and provenance), before any dataset's rows, so its
// collections sit at the start; only a sweep whose strings (the JSON of
// tens of thousands of points) pass this bound has collections unchecked.
inline constexpr std::uint64_t kGlobalHeapScanBytes = 64ull << 20;

// Throws ResultsFileError("<path>: is damaged: ...") if the superblock has
// an address isac never sets, a collection in the first
// kGlobalHeapScanBytes of the file does not fit the file or its objects do
// not tile it, or a string attribute of the root group (where isac puts
// them all) stores a length other than its heap object's. Offsets are those of HDF5 file addresses
// with no user block (what isac writes).
void check_hdf5_structure(const std::string& path);

// The stored length of each of the `count` variable-length strings at
// `offset` of the file (a contiguous string dataset's elements: length, heap
// collection address, object index) must fit in its heap collection: HDF5
// zero-fills a buffer of that length before it reads the string, gigabytes
// for one damaged byte. Throws ResultsFileError naming `dataset` otherwise.
void check_string_lengths(const std::string& path, std::uint64_t offset, std::uint64_t count,
                          const std::string& dataset);

}  // namespace isac::io
