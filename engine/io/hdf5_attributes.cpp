#include "engine/io/hdf5_attributes.hpp"

#include "engine/io/hdf5_handle.hpp"
#include "engine/io/hdf5_types.hpp"
#include "engine/io/utf8_text.hpp"

namespace isac::io {

namespace {

void write_scalar(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type,
                  const void* value, const std::string& file) {
  const std::string what = "attribute '" + name + "'";
  DataspaceHandle space(H5Screate(H5S_SCALAR), file, "H5Screate for " + what);
  AttributeHandle attribute(
      H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), file,
      "creating " + what);
  check_hdf5(H5Awrite(attribute.get(), memory_type, value), file, "writing " + what);
}

template <class T>
T read_scalar(hid_t object, const std::string& name, const std::string& file) {
  AttributeHandle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), file,
                            "opening attribute '" + name + "'");
  T value{};
  check_hdf5(H5Aread(attribute.get(), native_type<T>(), &value), file,
             "reading attribute '" + name + "'");
  return value;
}

}  // namespace

void write_attribute(hid_t object, const std::string& name, const std::string& value,
                     const std::string& file) {
  const DatatypeHandle type = utf8_string_type(file);
  const char* text = value.c_str();
  write_scalar(object, name, type.get(), type.get(), &text, file);
}

void write_attribute(hid_t object, const std::string& name, std::uint64_t value,
                     const std::string& file) {
  write_scalar(object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value, file);
}

void write_attribute(hid_t object, const std::string& name, std::int64_t value,
                     const std::string& file) {
  write_scalar(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, file);
}

void write_attribute(hid_t object, const std::string& name, double value, const std::string& file) {
  write_scalar(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, file);
}

bool has_attribute(hid_t object, const std::string& name, const std::string& file) {
  const htri_t exists = H5Aexists(object, name.c_str());
  check_hdf5(exists < 0 ? -1 : 0, file, "H5Aexists('" + name + "')");
  return exists > 0;
}

std::string read_string_attribute(hid_t object, const std::string& name, const std::string& file) {
  AttributeHandle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), file,
                            "opening attribute '" + name + "'");
  const DatatypeHandle stored(H5Aget_type(attribute.get()), file, "H5Aget_type('" + name + "')");
  if (H5Tget_class(stored.get()) != H5T_STRING || H5Tis_variable_str(stored.get()) <= 0) {
    throw Hdf5Error(file, "reading attribute '" + name + "' as a variable-length string");
  }
  const DatatypeHandle type = utf8_string_type(file);
  char* text = nullptr;
  check_hdf5(H5Aread(attribute.get(), type.get(), &text), file, "reading attribute '" + name + "'");
  std::string value = text != nullptr ? text : "";
  H5free_memory(text);
  return require_utf8(value, "attribute '" + name + "'", file);
}

std::uint64_t read_uint64_attribute(hid_t object, const std::string& name,
                                    const std::string& file) {
  return read_scalar<std::uint64_t>(object, name, file);
}

std::int64_t read_int64_attribute(hid_t object, const std::string& name, const std::string& file) {
  return read_scalar<std::int64_t>(object, name, file);
}

double read_double_attribute(hid_t object, const std::string& name, const std::string& file) {
  return read_scalar<double>(object, name, file);
}

}  // namespace isac::io
