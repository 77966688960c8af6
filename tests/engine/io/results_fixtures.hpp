#pragma once
// Hand-built plans and results for the io tests: three parameter points of
// different shapes, so per-job arrays really differ in size between jobs.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/catalog/job_result.hpp"
#include "engine/io/results_file.hpp"
#include "engine/params/sweep_plan.hpp"

namespace isac::io::test {

// A fresh directory under the system temp dir, removed with its contents.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// FNV-1a 64, as SweepPlan::job_file_hash is defined.
std::uint64_t fnv1a(const std::string& text);

// Points (U, N, targets per UAV): (2, 4, [1, 2]), (3, 5, [2, 1, 1]), (1, 3, [3]);
// swept keys "uavs" (numeric) and "targets_per_uav" (TOML arrays).
params::SweepPlan make_plan(int realizations = 3, const std::string& job_text = "seed = 7\n");

// A result of the shapes plan.shapes(index) asks for, every value a distinct
// function of the index (so a row landing in the wrong place is detected).
algorithms::JobResult make_result(const params::SweepPlan& plan, std::size_t index);

// The job indices begin, begin + 1, ..., end - 1.
std::vector<std::size_t> range(std::size_t begin, std::size_t end);

std::vector<JobRecord> make_records(const params::SweepPlan& plan,
                                    const std::vector<std::size_t>& indices);

void require_same_result(const algorithms::JobResult& a, const algorithms::JobResult& b);

// Every dataset of the two files, byte for byte, except those under /timing
// and /provenance (which differ between runs of the same sweep).
// Returns the number of datasets compared.
std::size_t require_same_datasets(const std::string& a, const std::string& b);

}  // namespace isac::io::test
