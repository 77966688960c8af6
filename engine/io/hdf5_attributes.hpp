#pragma once
// Scalar attributes (strings, 64-bit integers and doubles) on a file, group or dataset.
// `file` only names the file in error messages.
#include <cstdint>
#include <string>

#include <hdf5.h>

namespace isac::io {

void write_attribute(hid_t object, const std::string& name, const std::string& value,
                     const std::string& file);
void write_attribute(hid_t object, const std::string& name, std::uint64_t value,
                     const std::string& file);
void write_attribute(hid_t object, const std::string& name, std::int64_t value,
                     const std::string& file);
void write_attribute(hid_t object, const std::string& name, double value, const std::string& file);

bool has_attribute(hid_t object, const std::string& name, const std::string& file);
std::string read_string_attribute(hid_t object, const std::string& name, const std::string& file);
std::uint64_t read_uint64_attribute(hid_t object, const std::string& name, const std::string& file);
std::int64_t read_int64_attribute(hid_t object, const std::string& name, const std::string& file);
double read_double_attribute(hid_t object, const std::string& name, const std::string& file);

}  // namespace isac::io
