#pragma once
// The HDF5 memory type of each C++ element type we store. The ids returned
// are the library's predefined types, which are never closed.
#include <cstdint>
#include <string>

#include <hdf5.h>

#include "engine/io/hdf5_handle.hpp"

namespace isac::io {

template <class T>
hid_t native_type();
template <>
inline hid_t native_type<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
inline hid_t native_type<std::int32_t>() {
  return H5T_NATIVE_INT32;
}
template <>
inline hid_t native_type<std::int64_t>() {
  return H5T_NATIVE_INT64;
}
template <>
inline hid_t native_type<std::uint8_t>() {
  return H5T_NATIVE_UINT8;
}
template <>
inline hid_t native_type<std::uint64_t>() {
  return H5T_NATIVE_UINT64;
}

// Variable-length UTF-8 string: what h5py writes for str and reads back with
// .asstr(), and the only string type we store.
DatatypeHandle utf8_string_type(const std::string& file);

}  // namespace isac::io
