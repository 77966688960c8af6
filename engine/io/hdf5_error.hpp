#pragma once
// Failures of the HDF5 library, reported as exceptions that name the file.
//
// Hdf5Error is an internal failure (disk full, I/O error, a bug in our use of
// the API): exit code 1. A file that is not what we expect is bad input and is
// reported with results::ResultsFileError instead (see results_error.hpp).
#include <stdexcept>
#include <string>

#include <hdf5.h>

namespace isac::io {

class Hdf5Error : public std::runtime_error {
 public:
  Hdf5Error(const std::string& file, const std::string& what);
};

// HDF5 prints its error stack to stderr by default; we report through
// exceptions instead. Idempotent and cheap, so every entry point calls it.
void silence_hdf5_errors();

// The innermost message on HDF5's error stack ("" when the stack is empty),
// used to say why a call failed.
std::string hdf5_error_detail();

// Throws Hdf5Error("<file>: <what> failed (<detail>)") when status < 0.
void check_hdf5(herr_t status, const std::string& file, const std::string& what);

}  // namespace isac::io
