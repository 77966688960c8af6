#pragma once
// `isac export --csv`: one row per done job with its algorithm, realization,
// swept values and per-job scalars (RFC 4180 quoting, %.17g numbers).
#include <ostream>
#include <string>
#include <vector>

#include "engine/io/results_reader.hpp"
#include "engine/io/results_stack.hpp"

namespace isac::io {

// Quotes a field when it holds a comma, quote, CR or LF, or starts or ends
// with a space; inner quotes are doubled.
std::string csv_field(const std::string& text);

// Enough digits that parsing the text gives back the same double.
std::string csv_number(double value);

// Writes the header and one line per done job; returns the number of jobs.
std::size_t write_results_csv(const ResultsReader& reader, std::ostream& out);

// Several files in one table (results_stack.hpp): a first column with the
// file's path, then the stacked keys instead of each file's swept keys.
std::size_t write_stacked_csv(const std::vector<const ResultsReader*>& readers,
                              const KeyColumns& keys, std::ostream& out);

}  // namespace isac::io
