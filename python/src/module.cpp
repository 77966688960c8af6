// isac._core: the engine's in-process entry points for the isac package; the
// Python side (isac/*.py) wraps them and reads results files with h5py.
#include "engine/io/hdf5_error.hpp"
#include "python/src/bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "isac engine entry points (use the isac package, not this module)";
  // Failures reach Python as exceptions with one-line messages; HDF5's own
  // error stack printing would only repeat them on stderr.
  isac::io::silence_hdf5_errors();
  m.attr("version") = ISAC_VERSION;
  isac::python::bind_errors(m);
  isac::python::bind_run(m);
  isac::python::bind_eval(m);
  isac::python::bind_sdpa(m);
  isac::python::bind_beamforming(m);
}
