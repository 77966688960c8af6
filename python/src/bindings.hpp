#pragma once
// The parts of the extension module isac._core, one file each.
#include <pybind11/pybind11.h>

namespace isac::python {

void bind_errors(pybind11::module_& m);
void bind_run(pybind11::module_& m);
void bind_eval(pybind11::module_& m);
void bind_sdpa(pybind11::module_& m);
void bind_beamforming(pybind11::module_& m);

}  // namespace isac::python
