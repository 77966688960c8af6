#pragma once
// A text output (CSV, SDPA) that appears whole or not at all: it is written
// to a unique temporary file beside `path` and renamed over `path` only once
// every byte is out, so a failure (a damaged input found midway, a full disk)
// leaves no truncated file and an existing `path` as it was.
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace isac::io {

// Bad output path (empty, a directory, a missing directory, not writable):
// bad input, one line naming the path.
class OutputFileError : public std::invalid_argument {
 public:
  OutputFileError(const std::string& path, const std::string& problem)
      : std::invalid_argument((path.empty() ? std::string("''") : path) + ": " + problem) {}
};

// Throws OutputFileError before writing if `path` cannot be an output, or if
// it names the same file as `input` (when `input` is not empty): writing
// there would destroy what is being read.
void write_output_file(const std::string& path, const std::function<void(std::ostream&)>& write,
                       const std::string& input = "");
// The same with several inputs, none of which `path` may name.
void write_output_file(const std::string& path, const std::function<void(std::ostream&)>& write,
                       const std::vector<std::string>& inputs);

}  // namespace isac::io
