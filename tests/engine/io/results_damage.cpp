#include "tests/engine/io/results_damage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <hdf5.h>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/hdf5_handle.hpp"

namespace isac::io::test {

namespace {

FileHandle open_writable(const std::string& file) {
  silence_hdf5_errors();
  return FileHandle(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), file, "H5Fopen");
}

herr_t collect(hid_t, const char* name, const H5O_info_t* info, void* out) {
  if (info->type == H5O_TYPE_DATASET) {
    static_cast<std::vector<std::string>*>(out)->push_back(std::string("/") + name);
  }
  return 0;
}

}  // namespace

std::vector<std::string> results_dataset_names(const std::string& file) {
  silence_hdf5_errors();
  const FileHandle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), file, "H5Fopen");
  std::vector<std::string> names;
  check_hdf5(H5Ovisit2(f.get(), H5_INDEX_NAME, H5_ITER_INC, collect, &names, H5O_INFO_BASIC), file,
             "H5Ovisit");
  std::sort(names.begin(), names.end());
  return names;
}

void set_value(const std::string& file, const std::string& dataset, std::uint64_t index,
               double value) {
  const FileHandle f = open_writable(file);
  const DatasetHandle d = open_dataset(f.get(), dataset, file);
  const DatatypeHandle type(H5Dget_type(d.get()), file, "H5Dget_type");
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class != H5T_FLOAT && type_class != H5T_INTEGER) return;  // strings stay
  const DataspaceHandle space(H5Dget_space(d.get()), file, "H5Dget_space");
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n <= 0 || index >= static_cast<std::uint64_t>(n)) return;
  const int rank = H5Sget_simple_extent_ndims(space.get());
  // The index-th element in row-major order, whatever the rank.
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank)), coords(dims.size());
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  std::uint64_t rest = index;
  for (std::size_t k = dims.size(); k-- > 0;) {
    coords[k] = rest % dims[k];
    rest /= dims[k];
  }
  check_hdf5(H5Sselect_elements(space.get(), H5S_SELECT_SET, 1, coords.data()), file,
             "H5Sselect_elements");
  const hsize_t one = 1;
  const DataspaceHandle memory(H5Screate_simple(1, &one, nullptr), file, "H5Screate_simple");
  if (type_class == H5T_FLOAT) {
    check_hdf5(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, &value),
               file, "H5Dwrite");
  } else {
    const double limit = 9.2e18;
    const auto integer = static_cast<std::int64_t>(
        std::isnan(value) ? 0.0 : std::clamp(std::round(value), -limit, limit));
    check_hdf5(
        H5Dwrite(d.get(), H5T_NATIVE_INT64, memory.get(), space.get(), H5P_DEFAULT, &integer), file,
        "H5Dwrite");
  }
}

void resize_rows(const std::string& file, const std::string& dataset, std::uint64_t rows) {
  const FileHandle f = open_writable(file);
  const DatasetHandle d = open_dataset(f.get(), dataset, file);
  std::vector<hsize_t> dims = dataset_dims(d, dataset, file);
  if (dims.empty()) return;
  dims[0] = rows;
  // Contiguous datasets (strings) cannot change shape; that is not damage.
  H5Dset_extent(d.get(), dims.data());
}

void delete_dataset(const std::string& file, const std::string& dataset) {
  const FileHandle f = open_writable(file);
  check_hdf5(H5Ldelete(f.get(), dataset.c_str(), H5P_DEFAULT), file, "H5Ldelete");
}

}  // namespace isac::io::test
