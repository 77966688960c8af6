#pragma once
// Reading a whole input file with a size limit: `isac eval` and `isac sdp`
// read their input into memory, and without a bound a path like /dev/zero
// (or a pipe that never ends) would take all of it.
#include <cstddef>
#include <istream>
#include <string>

namespace isac::io {

// Everything `in` holds, if at most `limit` bytes; otherwise throws
// std::invalid_argument "<where>: larger than <limit>, the most <command>
// reads" without reading more than limit + 1 bytes.
std::string read_at_most(std::istream& in, std::size_t limit, const std::string& where,
                         const std::string& command);

}  // namespace isac::io
