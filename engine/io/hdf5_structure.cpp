#include "engine/io/hdf5_structure.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <string_view>
#include <vector>

#include "engine/io/results_error.hpp"
#include "engine/io/results_validation.hpp"

namespace isac::io {

namespace {

constexpr std::uint64_t kHeaderBytes = 16;  // collection header, and object header
constexpr std::uint64_t kMinCollection = 4096;

std::uint64_t little_endian(const unsigned char* p, int bytes) {
  std::uint64_t value = 0;
  for (int i = bytes; i-- > 0;) value = (value << 8) | p[i];
  return value;
}

// The problem of the collection starting at `at` (whose first 8 bytes are
// "GCOL", 1, 0, 0, 0), or "" if it is sound. Mirrors how HDF5 walks it, so
// that every step HDF5 takes stays inside the collection and moves forward.
std::string collection_problem(const std::vector<unsigned char>& bytes, std::uint64_t at,
                               std::uint64_t file_size) {
  if (at + kHeaderBytes > bytes.size()) return "is cut off";
  const std::uint64_t size = little_endian(&bytes[at + 8], 8);
  if (size < kMinCollection || size > file_size - at) return "has an impossible size";
  const std::uint64_t end = std::min<std::uint64_t>(at + size, bytes.size());
  for (std::uint64_t p = at + kHeaderBytes; p + kHeaderBytes <= end;) {
    const std::uint64_t index = little_endian(&bytes[p], 2);
    const std::uint64_t object = little_endian(&bytes[p + 8], 8);
    // Object 0 is the free space, its size counting its header.
    const std::uint64_t need =
        index > 0 ? kHeaderBytes + ((object + 7) & ~std::uint64_t{7}) : object;
    if (index > 0 && object > size) return "has an object larger than itself";
    if (need < kHeaderBytes || need > end - p) return "has objects that do not fit it";
    p += need;
  }
  return "";
}

// The problem of a version 0 superblock with 8-byte addresses (what isac
// writes; other files are left to HDF5), or "". HDF5 reads only some of its
// addresses when opening read-only, and the rest when it writes the file
// back (a resume), too late to refuse: those must be "undefined" (all ones)
// as isac leaves them, the base address 0.
std::string superblock_problem(const std::vector<unsigned char>& bytes) {
  static constexpr unsigned char kSignature[] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 96 || std::memcmp(bytes.data(), kSignature, 8) != 0) return "";
  if (bytes[8] != 0 || bytes[13] != 8 || bytes[14] != 8) return "";
  constexpr std::uint64_t kUndefined = ~std::uint64_t{0};
  if (little_endian(&bytes[24], 8) != 0) return "base address is not 0";
  if (little_endian(&bytes[32], 8) != kUndefined) return "free-space address is set";
  if (little_endian(&bytes[48], 8) != kUndefined) return "driver information address is set";
  return "";
}

}  // namespace

void check_hdf5_structure(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // the opener reports what cannot be read
  in.seekg(0, std::ios::end);
  const auto file_size = static_cast<std::uint64_t>(std::max<std::streamoff>(in.tellg(), 0));
  in.seekg(0);
  std::vector<unsigned char> bytes(std::min(file_size, kGlobalHeapScanBytes));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  if (const std::string problem = superblock_problem(bytes); !problem.empty())
    throw_damaged(path, "its HDF5 superblock's " + problem);
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  // Signature, version 1 and zero reserved bytes: 8 bytes that data of ours
  // does not hold by chance.
  static constexpr char kStart[] = {'G', 'C', 'O', 'L', 1, 0, 0, 0};
  const std::string_view start(kStart, sizeof kStart);
  for (std::size_t at = text.find(start); at != std::string_view::npos;
       at = text.find(start, at + 1)) {
    const std::string problem = collection_problem(bytes, at, file_size);
    if (!problem.empty())
      throw_damaged(
          path, "the HDF5 global heap collection at byte " + std::to_string(at) + " " + problem);
    // Its objects (the strings) may quote the signature: skip past them.
    at += static_cast<std::size_t>(little_endian(&bytes[at + 8], 8)) - 1;
  }
}

}  // namespace isac::io
