#pragma once
// A results file that cannot be used as asked: it exists and --force was not
// given, it is not an isac results file, or it was made from another job file.
// Bad input, so derived from std::invalid_argument (exit code 2); what() is one
// line starting with the file name.
#include <stdexcept>
#include <string>

namespace isac::io {

class ResultsFileError : public std::invalid_argument {
 public:
  ResultsFileError(const std::string& path, const std::string& problem)
      : std::invalid_argument(path + ": " + problem) {}
};

}  // namespace isac::io
