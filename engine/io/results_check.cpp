#include "engine/io/results_check.hpp"

#include <filesystem>
#include <system_error>

#include <hdf5.h>

#include "engine/io/hdf5_handle.hpp"
#include "engine/io/isolated_check.hpp"
#include "engine/io/results_provenance.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/io/results_validation.hpp"

namespace isac::io {

namespace {

// A dataset's chunk index (a v1 B-tree in isac's files) is read only when
// its rows are; walking it here, without reading a row, makes a damaged
// index fail in the check rather than in the reader that follows.
herr_t walk_object(hid_t parent, const char* name, const H5O_info_t* info, void*) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  const hid_t dataset = H5Dopen2(parent, name, H5P_DEFAULT);
  if (dataset < 0) return -1;
  const DatasetHandle owned(dataset, "", "H5Dopen2");
  const hid_t dcpl = H5Dget_create_plist(dataset);
  if (dcpl < 0) return -1;
  const PropertyListHandle owned_dcpl(dcpl, "", "H5Dget_create_plist");
  if (H5Pget_layout(dcpl) != H5D_CHUNKED) return 0;
  const hid_t space = H5Dget_space(dataset);
  if (space < 0) return -1;
  const DataspaceHandle owned_space(space, "", "H5Dget_space");
  hsize_t chunks = 0;
  return H5Dget_num_chunks(dataset, space, &chunks) < 0 ? -1 : 0;
}

void walk_every_object(hid_t file_id, const std::string& path) {
  if (H5Ovisit2(file_id, H5_INDEX_NAME, H5_ITER_NATIVE, walk_object, nullptr, H5O_INFO_BASIC) < 0) {
    throw_damaged(path, Hdf5Error(path, "H5Ovisit (every object header and chunk index)"));
  }
}

}  // namespace

void check_results_in_process(const std::string& path) {
  const ResultsReader reader(path, ReaderTrust::checked);
  read_provenance(reader.hdf5_id(), reader.job_count(), path);
  walk_every_object(reader.hdf5_id(), path);
}

void check_results_isolated(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  // A missing file or a directory is refused by the reader with its own
  // message; the child then has nothing to read.
  run_isolated(path, limits_for_file(ec ? 0 : size), [&] { check_results_in_process(path); });
}

}  // namespace isac::io
