#include "engine/io/hdf5_structure.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <string_view>
#include <utility>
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
// The size of every heap object, by (collection address, object index).
using HeapObjects = std::map<std::pair<std::uint64_t, std::uint64_t>, std::uint64_t>;

std::string collection_problem(const std::vector<unsigned char>& bytes, std::uint64_t at,
                               std::uint64_t file_size, HeapObjects& objects) {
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
    if (index > 0) objects[{at, index}] = object;
    p += need;
  }
  return "";
}

bool isac_superblock(const std::vector<unsigned char>& bytes) {
  static constexpr unsigned char kSignature[] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 96 && std::memcmp(bytes.data(), kSignature, 8) == 0 && bytes[8] == 0 &&
         bytes[13] == 8 && bytes[14] == 8;
}

// The problem of one attribute message (at `data`, `size` bytes) that holds
// a variable-length string: its stored length must be that of the heap
// object it names. HDF5 trusts it, and a damaged one makes H5Aread copy
// gigabytes. Anything not recognised is left to HDF5.
std::string attribute_problem(const std::vector<unsigned char>& bytes, std::uint64_t data,
                              std::uint64_t size, const HeapObjects& objects) {
  const unsigned version = bytes[data];
  if (version < 1 || version > 3 || size < 9) return "";
  const auto padded = [&](std::uint64_t n) { return version == 1 ? (n + 7) & ~7ull : n; };
  const std::uint64_t name_size = little_endian(&bytes[data + 2], 2);
  const std::uint64_t name_at = data + (version == 3 ? 9 : 8);
  const std::uint64_t type_at = name_at + padded(name_size);
  const std::uint64_t space_at = type_at + padded(little_endian(&bytes[data + 4], 2));
  const std::uint64_t value_at = space_at + padded(little_endian(&bytes[data + 6], 2));
  // Its parts must fit in it; HDF5 reads past them otherwise (gigabytes).
  if (value_at > data + size)
    return "its attribute message at byte " + std::to_string(data) + " overruns its own size";
  if (name_size == 0 || value_at + 16 > data + size) return "";
  const bool vlen_string = (bytes[type_at] & 0x0F) == 9 && (bytes[type_at + 1] & 0x0F) == 1;
  if (!vlen_string || bytes[space_at + 1] != 0) return "";  // a scalar string only
  const std::uint64_t length = little_endian(&bytes[value_at], 4);
  const std::uint64_t collection = little_endian(&bytes[value_at + 4], 8);
  const std::uint64_t index = little_endian(&bytes[value_at + 12], 4);
  if (length == 0) return "";
  const std::string name(reinterpret_cast<const char*>(&bytes[name_at]), name_size - 1);
  const auto object = objects.find({collection, index});
  if (object == objects.end()) {
    // HDF5 checks a collection's signature, not an object's index: one past
    // its table is read out of bounds.
    const auto known = objects.lower_bound({collection, 0});
    if (known == objects.end() || known->first.first != collection) return "";
    return "its attribute " + name + " names object " + std::to_string(index) +
           ", which its global heap collection does not hold";
  }
  if (object->second == length) return "";
  return "its attribute " + name + " claims " + std::to_string(length) + " bytes for a string of " +
         std::to_string(object->second);
}

// Walks the root group's object header (version 1, as isac writes it, with
// its continuation blocks), where every attribute of a results file is.
std::string root_attributes_problem(const std::vector<unsigned char>& bytes,
                                    const HeapObjects& objects) {
  if (!isac_superblock(bytes)) return "";
  const std::uint64_t root = little_endian(&bytes[64], 8);  // root symbol table entry's header
  if (root > bytes.size() - 16 || bytes[root] != 1) return "";
  constexpr std::uint64_t kMessageHeader = 8;  // type, size, flags, reserved
  constexpr std::uint16_t kAttribute = 0x0C, kContinuation = 0x10;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> blocks = {
      {root + 16, root + 16 + little_endian(&bytes[root + 8], 4)}};
  for (std::size_t b = 0; b < blocks.size() && b < 64; ++b) {
    const std::uint64_t end = std::min<std::uint64_t>(blocks[b].second, bytes.size());
    for (std::uint64_t p = blocks[b].first; p < end && end - p >= kMessageHeader;) {
      const std::uint64_t type = little_endian(&bytes[p], 2);
      const std::uint64_t size = little_endian(&bytes[p + 2], 2);
      const std::uint64_t data = p + kMessageHeader;
      if (size > end - data) break;
      if (type == kContinuation && size >= 16) {
        const std::uint64_t at = little_endian(&bytes[data], 8);
        const std::uint64_t length = little_endian(&bytes[data + 8], 8);
        if (at < bytes.size() && length <= bytes.size() - at) blocks.push_back({at, at + length});
      } else if (type == kAttribute && (bytes[p + 4] & 0x02) == 0) {  // not a shared message
        if (std::string problem = attribute_problem(bytes, data, size, objects); !problem.empty())
          return problem;
      }
      p = data + size;
    }
  }
  return "";
}

// The problem of a version 0 superblock with 8-byte addresses (what isac
// writes; other files are left to HDF5), or "". HDF5 reads only some of its
// addresses when opening read-only, and the rest when it writes the file
// back (a resume), too late to refuse: those must be "undefined" (all ones)
// as isac leaves them, the base address 0.
std::string superblock_problem(const std::vector<unsigned char>& bytes) {
  if (!isac_superblock(bytes)) return "";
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
  // Signature, version 1 and zero reserved bytes: 8 bytes that no string
  // holds (they stop at a NUL) and numbers in the first rows hardly do.
  static constexpr char kStart[] = {'G', 'C', 'O', 'L', 1, 0, 0, 0};
  const std::string_view start(kStart, sizeof kStart);
  HeapObjects objects;
  for (std::size_t at = text.find(start); at != std::string_view::npos;
       at = text.find(start, at + 1)) {
    const std::string problem = collection_problem(bytes, at, file_size, objects);
    if (!problem.empty())
      throw_damaged(
          path, "the HDF5 global heap collection at byte " + std::to_string(at) + " " + problem);
    // Its objects are data, not collections: skip past them.
    at += static_cast<std::size_t>(little_endian(&bytes[at + 8], 8)) - 1;
  }
  if (const std::string problem = root_attributes_problem(bytes, objects); !problem.empty())
    throw_damaged(path, problem);
}

void check_string_lengths(const std::string& path, std::uint64_t offset, std::uint64_t count,
                          const std::string& dataset) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // the opener reports what cannot be read
  in.seekg(0, std::ios::end);
  const auto file_size = static_cast<std::uint64_t>(std::max<std::streamoff>(in.tellg(), 0));
  const auto read_at = [&](std::uint64_t at, std::vector<unsigned char>& out) {
    in.clear();
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size()));
    return static_cast<std::size_t>(in.gcount()) == out.size();
  };
  HeapObjects objects;
  std::map<std::uint64_t, bool> sound;  // collections read so far, by address
  std::set<std::uint64_t> unchecked;
  std::vector<unsigned char> element(16);
  for (std::uint64_t k = 0; k < count; ++k) {
    if (!read_at(offset + 16 * k, element)) return;  // HDF5 reports it
    const std::uint64_t length = little_endian(element.data(), 4);
    if (length == 0) continue;
    const std::uint64_t address = little_endian(element.data() + 4, 8);
    const std::uint64_t index = little_endian(element.data() + 12, 4);
    if (!sound.count(address)) {
      // The whole collection, walked as check_hdf5_structure does; not one
      // (a damaged address) counts as unsound: HDF5 would refuse it by its
      // signature, but only after zero-filling `length` bytes.
      std::vector<unsigned char> header(kHeaderBytes);
      bool ok = read_at(address, header) && std::memcmp(header.data(), "GCOL", 4) == 0;
      const std::uint64_t size = ok ? little_endian(header.data() + 8, 8) : 0;
      if (ok && size > kGlobalHeapScanBytes && size <= file_size - address) {
        unchecked.insert(address);  // too large to read here; HDF5 alone judges it
        sound[address] = true;
        continue;
      }
      std::vector<unsigned char> whole(ok && size <= std::min(file_size, kGlobalHeapScanBytes)
                                           ? static_cast<std::size_t>(size)
                                           : 0);
      HeapObjects found;
      ok = !whole.empty() && read_at(address, whole) &&
           collection_problem(whole, 0, file_size - address, found).empty();
      for (const auto& [key, bytes] : found) objects[{address, key.second}] = bytes;
      sound[address] = ok;
    }
    if (unchecked.count(address)) continue;
    const auto object = objects.find({address, index});
    if (!sound[address] || object == objects.end() || object->second != length)
      throw_damaged(path, dataset + " holds a reference to a string (" + std::to_string(length) +
                              " bytes, object " + std::to_string(index) + " at byte " +
                              std::to_string(address) + ") that its global heap does not hold");
  }
}

}  // namespace isac::io
