#pragma once
// Small valid results files for the results fuzzers, made once per process:
// a whole file of a two-shape sweep and the same sweep's two shard files.
// Each input works on fresh copies.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/io/results_file.hpp"
#include "engine/params/sweep_plan.hpp"

namespace isac::fuzz {

struct ResultsBase {
  std::filesystem::path dir;
  params::SweepPlan plan;
  std::string whole;                // a finished file of `plan`
  std::vector<std::string> shards;  // its two finished shard files
};

// A finished file of jobs [begin, end) of `plan`, each run for real.
void write_results(const std::string& path, const params::SweepPlan& plan, std::size_t begin,
                   std::size_t end, const io::FileOrigin& origin);

// Made in a scratch directory removed when the process exits.
const ResultsBase& results_base(const char* name);

// Copies `from` to `to` with `data` applied as raw byte edits of 5 bytes
// each (a 32-bit offset taken modulo the file's size, a byte XORed in), at
// most `most` of them: damage below what HDF5 validates, as a disk, a
// transfer or a careless editor leaves it.
void copy_with_flips(const std::string& from, const std::string& to, const std::uint8_t* data,
                     std::size_t size, std::size_t most);

}  // namespace isac::fuzz
