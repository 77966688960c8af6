#pragma once
// Owning wrappers for HDF5 identifiers: each closes its id exactly once, is
// move-only, and is built only from a checked id, so no raw hid_t outlives the
// object that owns it.
#include <string>
#include <utility>

#include <hdf5.h>

#include "engine/io/hdf5_error.hpp"

namespace isac::io {

template <herr_t (*Close)(hid_t)>
class Hdf5Handle {
 public:
  Hdf5Handle() = default;
  // Takes ownership of id; a negative id (a failed H5*create/open) throws
  // Hdf5Error naming the file and the call.
  Hdf5Handle(hid_t id, const std::string& file, const std::string& what) : id_(id) {
    if (id_ < 0) throw Hdf5Error(file, what);
  }
  ~Hdf5Handle() { reset(); }

  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;
  Hdf5Handle(Hdf5Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Hdf5Handle& operator=(Hdf5Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

  // Closes now and reports a failure, which the destructor cannot do; used
  // where a failed close means data did not reach the file.
  void close(const std::string& file, const std::string& what) {
    if (id_ < 0) return;
    const herr_t status = Close(std::exchange(id_, H5I_INVALID_HID));
    check_hdf5(status, file, what);
  }

 private:
  void reset() noexcept {
    if (id_ >= 0) Close(std::exchange(id_, H5I_INVALID_HID));
  }

  hid_t id_ = H5I_INVALID_HID;
};

using FileHandle = Hdf5Handle<H5Fclose>;
using GroupHandle = Hdf5Handle<H5Gclose>;
using DatasetHandle = Hdf5Handle<H5Dclose>;
using DataspaceHandle = Hdf5Handle<H5Sclose>;
using DatatypeHandle = Hdf5Handle<H5Tclose>;
using PropertyListHandle = Hdf5Handle<H5Pclose>;
using AttributeHandle = Hdf5Handle<H5Aclose>;

}  // namespace isac::io
