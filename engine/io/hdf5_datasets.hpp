#pragma once
// Groups and datasets addressed by absolute path ("/results/sum_rate") from the
// file id. Row datasets are the per-job storage: their first dimension is the
// job (or flat element) index. `file` only names the file in error messages.
#include <cstddef>
#include <string>
#include <vector>

#include <hdf5.h>

#include "engine/io/hdf5_handle.hpp"
#include "engine/io/hdf5_types.hpp"

namespace isac::io {

GroupHandle create_group(hid_t file_id, const std::string& path, const std::string& file);

// `early`: all space allocated and zero-filled at creation. `on_write`: a chunk
// is allocated when first written (unwritten rows read as zeros); see
// allocate_rows().
// early: allocated and zero-filled now. on_write: allocated by the first
// write of each chunk (a shard's rows, written at creation). compressed:
// shuffled and deflated, for a table written once at creation and never
// again (a shard file's copies of the sweep's job tables, mostly repeats).
enum class Allocation { early, on_write, compressed };

// Creates a dataset of `dims` whose rows are chunked, whose first dimension is
// unlimited (so a plan can grow later), and whose space is allocated and
// zero-filled now (Allocation::early): afterwards writing rows changes raw
// data only, never HDF5 metadata, which is what lets a killed writer leave a
// readable file.
// `chunk_limit` > 0 caps the rows of a chunk: a shard file's rows are a
// small range of a long dataset, and a chunk of the usual size would be
// mostly padding there.
DatasetHandle create_row_dataset(hid_t file_id, const std::string& path, hid_t type,
                                 const std::vector<hsize_t>& dims, const std::string& file,
                                 Allocation allocation = Allocation::early,
                                 hsize_t chunk_limit = 0);

template <class T>
DatasetHandle create_row_dataset(hid_t file_id, const std::string& path,
                                 const std::vector<hsize_t>& dims, const std::string& file,
                                 Allocation allocation = Allocation::early) {
  return create_row_dataset(file_id, path, native_type<T>(), dims, file, allocation);
}

// Writes zeros to rows [first, first + count) of an `on_write` dataset, which
// allocates their chunks now: later writes to these rows then change raw data
// only, as with `early`, while the other rows never take space.
void allocate_rows(const DatasetHandle& dataset, hid_t memory_type, hsize_t first, hsize_t count,
                   const std::string& path, const std::string& file);

// Opens with the chunk cache disabled: rows then go straight to the file on
// H5Dwrite instead of waiting in a cache that a kill would lose.
DatasetHandle open_dataset(hid_t file_id, const std::string& path, const std::string& file);

std::vector<hsize_t> dataset_dims(const DatasetHandle& dataset, const std::string& path,
                                  const std::string& file);

// Rows [first, first + count) as one hyperslab; `data` holds count rows of the
// dataset's row width (product of dims[1:]).
void write_rows(const DatasetHandle& dataset, hid_t memory_type, hsize_t first, hsize_t count,
                const void* data, const std::string& path, const std::string& file);
void read_rows(const DatasetHandle& dataset, hid_t memory_type, hsize_t first, hsize_t count,
               void* data, const std::string& path, const std::string& file);

template <class T>
void write_rows(const DatasetHandle& dataset, hsize_t first, hsize_t count, const T* data,
                const std::string& path, const std::string& file) {
  write_rows(dataset, native_type<T>(), first, count, data, path, file);
}

// The element count of `dims`, refusing (Hdf5Error) a dataset that claims
// more bytes than the whole file holds: its shape was edited, and reading it
// would allocate memory for data that cannot be there.
std::size_t checked_element_count(hid_t file_id, const std::vector<hsize_t>& dims,
                                  std::size_t element_bytes, const std::string& path,
                                  const std::string& file);

template <class T>
std::vector<T> read_all(hid_t file_id, const std::string& path, const std::string& file) {
  const DatasetHandle dataset = open_dataset(file_id, path, file);
  const std::vector<hsize_t> dims = dataset_dims(dataset, path, file);
  const std::size_t size = checked_element_count(file_id, dims, sizeof(T), path, file);
  std::vector<T> values(size);
  if (!dims.empty() && size > 0) {
    read_rows(dataset, native_type<T>(), 0, dims[0], values.data(), path, file);
  } else if (dims.empty()) {
    check_hdf5(
        H5Dread(dataset.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        file, "reading " + path);
  }
  return values;
}

// A fully written row dataset in one call.
template <class T>
void write_row_table(hid_t file_id, const std::string& path, const std::vector<hsize_t>& dims,
                     const std::vector<T>& values, const std::string& file,
                     Allocation allocation = Allocation::early) {
  const DatasetHandle dataset = create_row_dataset<T>(file_id, path, dims, file, allocation);
  if (dims[0] > 0) write_rows(dataset, 0, dims[0], values.data(), path, file);
}

// Small string tables (algorithm names, keys, per-point JSON): contiguous,
// variable-length UTF-8.
void write_string_list(hid_t file_id, const std::string& path,
                       const std::vector<std::string>& values, const std::string& file);
std::vector<std::string> read_string_list(hid_t file_id, const std::string& path,
                                          const std::string& file);
void write_string_scalar(hid_t file_id, const std::string& path, const std::string& value,
                         const std::string& file);
std::string read_string_scalar(hid_t file_id, const std::string& path, const std::string& file);

// Whether the dataset's stored element type is a string (for /points/<key>).
bool is_string_dataset(hid_t file_id, const std::string& path, const std::string& file);

}  // namespace isac::io
