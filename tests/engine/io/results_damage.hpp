#pragma once
// Edits that damage a results file the way a user with h5py can: set one
// value of a dataset, shorten or lengthen it, delete it. Shared by the
// damaged-file tests and the results-file fuzz target (fuzz/), which applies
// random sequences of them to a valid file.
#include <cstdint>
#include <string>
#include <vector>

namespace isac::io::test {

// Every dataset a results file holds (manifest and results), as absolute paths.
std::vector<std::string> results_dataset_names(const std::string& file);

// data[index] = value, converted to the dataset's element type (integers are
// rounded and clamped to int64). An index past the end is ignored.
void set_value(const std::string& file, const std::string& dataset, std::uint64_t index,
               double value);
// Changes the first dimension (every row dataset is chunked and unlimited).
void resize_rows(const std::string& file, const std::string& dataset, std::uint64_t rows);
void delete_dataset(const std::string& file, const std::string& dataset);

}  // namespace isac::io::test
