#pragma once
// The rows of a contiguous range of jobs, read with one hyperslab per dataset
// (ResultsReader::job reads one job at a time): what merging shards and
// copying results needs. Records come back as ResultsFile::write takes them,
// so a copy goes through the writer's own checks.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <hdf5.h>

#include "engine/io/results_file.hpp"

namespace isac::io {

// done[first .. first + count).
std::vector<std::uint8_t> read_done_rows(hid_t file_id, const std::string& path, std::size_t first,
                                         std::size_t count);

// The jobs in [first, first + count) whose `done` entry (done[k] for job
// first + k) is 1, with history cut to its valid length.
std::vector<JobRecord> read_job_records(hid_t file_id, const std::string& path, std::size_t first,
                                        const std::vector<std::uint8_t>& done);

}  // namespace isac::io
