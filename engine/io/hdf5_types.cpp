#include "engine/io/hdf5_types.hpp"

namespace isac::io {

DatatypeHandle utf8_string_type(const std::string& file) {
  DatatypeHandle type(H5Tcopy(H5T_C_S1), file, "H5Tcopy(string)");
  check_hdf5(H5Tset_size(type.get(), H5T_VARIABLE), file, "H5Tset_size(variable)");
  check_hdf5(H5Tset_cset(type.get(), H5T_CSET_UTF8), file, "H5Tset_cset(utf8)");
  return type;
}

}  // namespace isac::io
