// The engine's bad-input exceptions raised as the Python classes of
// isac/_errors.py, so that `import isac` can name them without loading this
// module; each carries the one-line message the command line prints after
// "isac: error: ".
#include "engine/io/eval_json.hpp"
#include "engine/io/results_error.hpp"
#include "engine/sweep/job_file.hpp"
#include "python/src/bindings.hpp"
#include "solvers/conic/sdpa_format.hpp"

namespace isac::python {

namespace py = pybind11;

namespace {

void raise(const char* name, const std::exception& e) {
  const py::object type = py::module_::import("isac._errors").attr(name);
  PyErr_SetString(type.ptr(), e.what());
}

}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sweep::JobFileError& e) {
      raise("JobFileError", e);
    } catch (const io::ResultsFileError& e) {
      raise("ResultsFileError", e);
    } catch (const io::EvalInputError& e) {
      raise("EvalInputError", e);
    } catch (const conic::SdpaError& e) {
      raise("SdpaError", e);
    } catch (const std::invalid_argument& e) {
      raise("InputError", e);
    }
  });
}

}  // namespace isac::python
