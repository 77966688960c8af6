#include "engine/io/hdf5_datasets.hpp"

#include <algorithm>
#include <cstdlib>

#include "engine/io/hdf5_structure.hpp"
#include "engine/io/row_chunks.hpp"
#include "engine/io/utf8_text.hpp"

namespace isac::io {

namespace {

PropertyListHandle link_properties(const std::string& file) {
  PropertyListHandle lcpl(H5Pcreate(H5P_LINK_CREATE), file, "H5Pcreate(link)");
  check_hdf5(H5Pset_create_intermediate_group(lcpl.get(), 1), file,
             "H5Pset_create_intermediate_group");
  return lcpl;
}

DataspaceHandle row_selection(const DatasetHandle& dataset, hsize_t first, hsize_t count,
                              const std::string& path, const std::string& file) {
  DataspaceHandle space(H5Dget_space(dataset.get()), file, "H5Dget_space(" + path + ")");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  check_hdf5(rank, file, "H5Sget_simple_extent_ndims(" + path + ")");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check_hdf5(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), file,
             "H5Sget_simple_extent_dims(" + path + ")");
  if (rank == 0 || first + count > dims[0]) {
    throw Hdf5Error(file, "selecting rows " + std::to_string(first) + ".." +
                              std::to_string(first + count) + " of " + path);
  }
  std::vector<hsize_t> start(dims.size(), 0);
  std::vector<hsize_t> extent = dims;
  start[0] = first;
  extent[0] = count;
  check_hdf5(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, extent.data(),
                                 nullptr),
             file, "H5Sselect_hyperslab(" + path + ")");
  return space;
}

DataspaceHandle memory_space(hsize_t elements, const std::string& file) {
  return DataspaceHandle(H5Screate_simple(1, &elements, nullptr), file, "H5Screate_simple");
}

hsize_t element_count(const DataspaceHandle& space, const std::string& path,
                      const std::string& file) {
  const hssize_t n = H5Sget_select_npoints(space.get());
  check_hdf5(n < 0 ? -1 : 0, file, "H5Sget_select_npoints(" + path + ")");
  return static_cast<hsize_t>(n);
}

}  // namespace

GroupHandle create_group(hid_t file_id, const std::string& path, const std::string& file) {
  const PropertyListHandle lcpl = link_properties(file);
  return GroupHandle(H5Gcreate2(file_id, path.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), file,
                     "creating group " + path);
}

DatasetHandle create_row_dataset(hid_t file_id, const std::string& path, hid_t type,
                                 const std::vector<hsize_t>& dims, const std::string& file,
                                 Allocation allocation, hsize_t chunk_limit) {
  std::vector<hsize_t> max_dims = dims;
  max_dims[0] = H5S_UNLIMITED;
  const DataspaceHandle space(
      H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()), file,
      "H5Screate_simple(" + path + ")");

  hsize_t row_bytes = H5Tget_size(type);
  for (std::size_t d = 1; d < dims.size(); ++d) row_bytes *= std::max<hsize_t>(dims[d], 1);
  std::vector<hsize_t> chunk = dims;
  for (hsize_t& c : chunk) c = std::max<hsize_t>(c, 1);
  chunk[0] = chunk_rows(dims[0], row_bytes);
  if (chunk_limit > 0) chunk[0] = std::min(chunk[0], chunk_limit);

  const PropertyListHandle dcpl(H5Pcreate(H5P_DATASET_CREATE), file, "H5Pcreate(dataset)");
  check_hdf5(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), file,
             "H5Pset_chunk(" + path + ")");
  check_hdf5(H5Pset_alloc_time(dcpl.get(), allocation == Allocation::early ? H5D_ALLOC_TIME_EARLY
                                                                           : H5D_ALLOC_TIME_INCR),
             file, "H5Pset_alloc_time(" + path + ")");
  if (allocation == Allocation::compressed) {
    // Byte shuffling groups the equal high bytes of offsets and counts.
    check_hdf5(H5Pset_shuffle(dcpl.get()), file, "H5Pset_shuffle(" + path + ")");
    check_hdf5(H5Pset_deflate(dcpl.get(), 4), file, "H5Pset_deflate(" + path + ")");
  }
  check_hdf5(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_ALLOC), file,
             "H5Pset_fill_time(" + path + ")");
  const unsigned char zero[16] = {};
  check_hdf5(H5Pset_fill_value(dcpl.get(), type, zero), file, "H5Pset_fill_value(" + path + ")");
  // Timestamps would make two identical runs differ byte for byte.
  check_hdf5(H5Pset_obj_track_times(dcpl.get(), 0), file, "H5Pset_obj_track_times(" + path + ")");

  const PropertyListHandle lcpl = link_properties(file);
  return DatasetHandle(
      H5Dcreate2(file_id, path.c_str(), type, space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
      file, "creating dataset " + path);
}

void allocate_rows(const DatasetHandle& dataset, hid_t memory_type, hsize_t first, hsize_t count,
                   const std::string& path, const std::string& file) {
  const std::vector<hsize_t> dims = dataset_dims(dataset, path, file);
  hsize_t row_bytes = H5Tget_size(memory_type);
  for (std::size_t d = 1; d < dims.size(); ++d) row_bytes *= dims[d];
  // Blocks of about 4 MiB bound the memory whatever the shard's size.
  const hsize_t block = std::max<hsize_t>(1, (hsize_t{4} << 20) / std::max<hsize_t>(row_bytes, 1));
  const std::vector<unsigned char> zeros(static_cast<std::size_t>(block * row_bytes), 0);
  for (hsize_t at = first; at < first + count; at += block) {
    write_rows(dataset, memory_type, at, std::min(block, first + count - at), zeros.data(), path,
               file);
  }
}

DatasetHandle open_dataset(hid_t file_id, const std::string& path, const std::string& file) {
  const PropertyListHandle dapl(H5Pcreate(H5P_DATASET_ACCESS), file, "H5Pcreate(dataset access)");
  check_hdf5(H5Pset_chunk_cache(dapl.get(), 0, 0, H5D_CHUNK_CACHE_W0_DEFAULT), file,
             "H5Pset_chunk_cache(" + path + ")");
  return DatasetHandle(H5Dopen2(file_id, path.c_str(), dapl.get()), file,
                       "opening dataset " + path);
}

std::vector<hsize_t> dataset_dims(const DatasetHandle& dataset, const std::string& path,
                                  const std::string& file) {
  const DataspaceHandle space(H5Dget_space(dataset.get()), file, "H5Dget_space(" + path + ")");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  check_hdf5(rank, file, "H5Sget_simple_extent_ndims(" + path + ")");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check_hdf5(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), file,
             "H5Sget_simple_extent_dims(" + path + ")");
  return dims;
}

std::size_t checked_element_count(hid_t file_id, const std::vector<hsize_t>& dims,
                                  std::size_t element_bytes, const std::string& path,
                                  const std::string& file) {
  hsize_t file_bytes = 0;
  check_hdf5(H5Fget_filesize(file_id, &file_bytes), file, "H5Fget_filesize");
  hsize_t count = 1;
  for (const hsize_t d : dims) {
    if (__builtin_mul_overflow(count, d, &count)) count = ~hsize_t{0};
  }
  // Row datasets are allocated in full at creation, so their bytes are in
  // the file; 1 MiB of slack covers the smallest files' rounding.
  if (count > 0 && count > (file_bytes + (hsize_t{1} << 20)) / element_bytes) {
    throw Hdf5Error(file, "reading " + path + ": its shape claims more data than the file holds");
  }
  return static_cast<std::size_t>(count);
}

void write_rows(const DatasetHandle& dataset, hid_t memory_type, hsize_t first, hsize_t count,
                const void* data, const std::string& path, const std::string& file) {
  if (count == 0) return;
  const DataspaceHandle file_space = row_selection(dataset, first, count, path, file);
  const DataspaceHandle memory = memory_space(element_count(file_space, path, file), file);
  if (element_count(memory, path, file) == 0) return;
  check_hdf5(
      H5Dwrite(dataset.get(), memory_type, memory.get(), file_space.get(), H5P_DEFAULT, data), file,
      "writing rows of " + path);
}

void read_rows(const DatasetHandle& dataset, hid_t memory_type, hsize_t first, hsize_t count,
               void* data, const std::string& path, const std::string& file) {
  if (count == 0) return;
  const DataspaceHandle file_space = row_selection(dataset, first, count, path, file);
  const DataspaceHandle memory = memory_space(element_count(file_space, path, file), file);
  if (element_count(memory, path, file) == 0) return;
  check_hdf5(H5Dread(dataset.get(), memory_type, memory.get(), file_space.get(), H5P_DEFAULT, data),
             file, "reading rows of " + path);
}

void write_string_list(hid_t file_id, const std::string& path,
                       const std::vector<std::string>& values, const std::string& file) {
  const DatatypeHandle type = utf8_string_type(file);
  const hsize_t n = values.size();
  const DataspaceHandle space(H5Screate_simple(1, &n, nullptr), file,
                              "H5Screate_simple(" + path + ")");
  const PropertyListHandle lcpl = link_properties(file);
  const DatasetHandle dataset(H5Dcreate2(file_id, path.c_str(), type.get(), space.get(), lcpl.get(),
                                         H5P_DEFAULT, H5P_DEFAULT),
                              file, "creating dataset " + path);
  if (n == 0) return;
  std::vector<const char*> texts;
  texts.reserve(values.size());
  for (const std::string& v : values) texts.push_back(v.c_str());
  check_hdf5(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()), file,
             "writing " + path);
}

namespace {

// Variable-length strings are read into memory allocated through this,
// bounded by the file's size: a damaged length in a string's heap reference
// would otherwise make HDF5 allocate and copy gigabytes for one string.
struct VlenBound {
  hsize_t bytes = 0;
};

void* bounded_alloc(std::size_t size, void* info) {
  return size <= static_cast<const VlenBound*>(info)->bytes ? std::malloc(size) : nullptr;
}

void plain_free(void* memory, void*) {
  std::free(memory);
}

// See check_string_lengths; a dataset not stored contiguously is left to
// the allocation bound.
void check_stored_lengths(const DatasetHandle& dataset, std::uint64_t count,
                          const std::string& path, const std::string& file) {
  const haddr_t offset = H5Dget_offset(dataset.get());
  if (offset != HADDR_UNDEF) check_string_lengths(file, offset, count, path);
}

PropertyListHandle bounded_vlen_transfer(hid_t file_id, VlenBound& bound, const std::string& file) {
  check_hdf5(H5Fget_filesize(file_id, &bound.bytes), file, "H5Fget_filesize");
  ++bound.bytes;  // the terminating NUL
  PropertyListHandle dxpl(H5Pcreate(H5P_DATASET_XFER), file, "H5Pcreate(dataset transfer)");
  check_hdf5(H5Pset_vlen_mem_manager(dxpl.get(), bounded_alloc, &bound, plain_free, nullptr), file,
             "H5Pset_vlen_mem_manager");
  return dxpl;
}

}  // namespace

std::vector<std::string> read_string_list(hid_t file_id, const std::string& path,
                                          const std::string& file) {
  const DatasetHandle dataset = open_dataset(file_id, path, file);
  const std::vector<hsize_t> dims = dataset_dims(dataset, path, file);
  if (dims.size() != 1) throw Hdf5Error(file, "reading " + path + " as a list of strings");
  if (!is_string_dataset(file_id, path, file)) {
    throw Hdf5Error(file, "reading " + path + " as strings");
  }
  // A variable-length string costs at least its 16-byte heap reference.
  std::vector<char*> texts(checked_element_count(file_id, dims, 16, path, file), nullptr);
  if (texts.empty()) return {};
  const DatatypeHandle type = utf8_string_type(file);
  const DataspaceHandle space(H5Dget_space(dataset.get()), file, "H5Dget_space(" + path + ")");
  check_stored_lengths(dataset, texts.size(), path, file);
  VlenBound bound;
  const PropertyListHandle dxpl = bounded_vlen_transfer(file_id, bound, file);
  check_hdf5(H5Dread(dataset.get(), type.get(), H5S_ALL, H5S_ALL, dxpl.get(), texts.data()), file,
             "reading " + path);
  std::vector<std::string> values;
  values.reserve(texts.size());
  for (const char* t : texts) values.emplace_back(t != nullptr ? t : "");
  H5Dvlen_reclaim(type.get(), space.get(), dxpl.get(), texts.data());
  for (const std::string& v : values) require_utf8(v, path, file);
  return values;
}

void write_string_scalar(hid_t file_id, const std::string& path, const std::string& value,
                         const std::string& file) {
  const DatatypeHandle type = utf8_string_type(file);
  const DataspaceHandle space(H5Screate(H5S_SCALAR), file, "H5Screate(" + path + ")");
  const PropertyListHandle lcpl = link_properties(file);
  const DatasetHandle dataset(H5Dcreate2(file_id, path.c_str(), type.get(), space.get(), lcpl.get(),
                                         H5P_DEFAULT, H5P_DEFAULT),
                              file, "creating dataset " + path);
  const char* text = value.c_str();
  check_hdf5(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), file,
             "writing " + path);
}

std::string read_string_scalar(hid_t file_id, const std::string& path, const std::string& file) {
  const DatasetHandle dataset = open_dataset(file_id, path, file);
  if (!dataset_dims(dataset, path, file).empty() || !is_string_dataset(file_id, path, file)) {
    throw Hdf5Error(file, "reading " + path + " as one string");
  }
  const DatatypeHandle type = utf8_string_type(file);
  check_stored_lengths(dataset, 1, path, file);
  char* text = nullptr;
  VlenBound bound;
  const PropertyListHandle dxpl = bounded_vlen_transfer(file_id, bound, file);
  check_hdf5(H5Dread(dataset.get(), type.get(), H5S_ALL, H5S_ALL, dxpl.get(), &text), file,
             "reading " + path);
  std::string value = text != nullptr ? text : "";
  plain_free(text, nullptr);
  return require_utf8(value, path, file);
}

bool is_string_dataset(hid_t file_id, const std::string& path, const std::string& file) {
  const DatasetHandle dataset = open_dataset(file_id, path, file);
  const DatatypeHandle type(H5Dget_type(dataset.get()), file, "H5Dget_type(" + path + ")");
  return H5Tget_class(type.get()) == H5T_STRING && H5Tis_variable_str(type.get()) > 0;
}

}  // namespace isac::io
