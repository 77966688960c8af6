#include "tests/bytes/raw_ranges.hpp"

#include <algorithm>
#include <stdexcept>

#include <hdf5.h>

#include "engine/io/hdf5_handle.hpp"

namespace isac::bytes {

namespace {

herr_t add_dataset(hid_t parent, const char* name, const H5O_info_t* info, void* data) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  auto& ranges = *static_cast<std::vector<ByteRange>*>(data);
  const io::DatasetHandle dataset(H5Dopen2(parent, name, H5P_DEFAULT), name, "H5Dopen2");
  const io::PropertyListHandle dcpl(H5Dget_create_plist(dataset.get()), name, "dcpl");
  if (H5Pget_layout(dcpl.get()) == H5D_CONTIGUOUS) {
    const haddr_t at = H5Dget_offset(dataset.get());
    if (at != HADDR_UNDEF) ranges.push_back({at, at + H5Dget_storage_size(dataset.get())});
    return 0;
  }
  if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED) return 0;  // compact: in the object header
  const io::DataspaceHandle space(H5Dget_space(dataset.get()), name, "H5Dget_space");
  hsize_t chunks = 0;
  if (H5Dget_num_chunks(dataset.get(), space.get(), &chunks) < 0) return -1;
  for (hsize_t i = 0; i < chunks; ++i) {
    hsize_t offset[H5S_MAX_RANK];
    unsigned mask = 0;
    haddr_t at = 0;
    hsize_t size = 0;
    if (H5Dget_chunk_info(dataset.get(), space.get(), i, offset, &mask, &at, &size) < 0) return -1;
    ranges.push_back({at, at + size});
  }
  return 0;
}

}  // namespace

std::vector<ByteRange> raw_data_ranges(const std::string& path) {
  const io::FileHandle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "H5Fopen");
  std::vector<ByteRange> ranges;
  if (H5Ovisit2(file.get(), H5_INDEX_NAME, H5_ITER_NATIVE, add_dataset, &ranges, H5O_INFO_BASIC) <
      0) {
    throw std::runtime_error(path + ": cannot list its datasets' storage");
  }
  std::sort(ranges.begin(), ranges.end(),
            [](const ByteRange& a, const ByteRange& b) { return a.begin < b.begin; });
  return ranges;
}

}  // namespace isac::bytes
