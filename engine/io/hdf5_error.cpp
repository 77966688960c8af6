#include "engine/io/hdf5_error.hpp"

namespace isac::io {

namespace {

std::string message(const std::string& file, const std::string& what) {
  std::string detail = hdf5_error_detail();
  std::string text = file;
  text.append(": ").append(what).append(" failed");
  // Appending piecewise also sidesteps GCC 12's false -Wrestrict on string +.
  if (!detail.empty()) text.append(" (").append(detail).append(")");
  return text;
}

// HDF5 messages can span lines ("...\n\tsystem error message = ..."); ours
// are one line each, so every run of whitespace becomes one space.
std::string one_line(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool space = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (!space) {
      out += c;
    } else if (!out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// HDF5's report of a failed system call lists the time, the buffer address,
// the byte counts and more; the call and the system's reason are what a user
// can act on ("file write failed: File too large").
std::string system_reason(const std::string& detail) {
  const std::string marker = "error message = '";
  const std::size_t at = detail.find(marker);
  const std::size_t colon = detail.find(':');
  if (at == std::string::npos || colon == std::string::npos || colon > at) return detail;
  const std::size_t begin = at + marker.size();
  const std::size_t end = detail.find('\'', begin);
  if (end == std::string::npos) return detail;
  return detail.substr(0, colon) + ": " + detail.substr(begin, end - begin);
}

herr_t keep_first(unsigned depth, const H5E_error2_t* error, void* out) {
  // Walking upward, frame 0 is where the error was detected (e.g. "unable to
  // lock file"); the frames above it only restate it ("unable to open file").
  if (depth == 0 && error->desc != nullptr) *static_cast<std::string*>(out) = error->desc;
  return 0;
}

}  // namespace

Hdf5Error::Hdf5Error(const std::string& file, const std::string& what)
    : std::runtime_error(message(file, what)) {}

void silence_hdf5_errors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

std::string hdf5_error_detail() {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_first, &detail);
  return system_reason(one_line(detail));
}

void check_hdf5(herr_t status, const std::string& file, const std::string& what) {
  if (status < 0) throw Hdf5Error(file, what);
}

}  // namespace isac::io
