// isac._core.solve_sdpa: `isac sdp` in-process, on a file or on SDPA text.
#include <cmath>
#include <sstream>
#include <string>

#include "python/src/bindings.hpp"
#include "solvers/conic/sdpa_format.hpp"
#include "solvers/conic/sdpa_solve.hpp"

namespace isac::python {

namespace py = pybind11;

namespace {

// The optimal value of (P) = (D) in the SDPA convention, as `isac sdp` reports it.
double sdpa_objective(const conic::Summary& s) {
  if (s.status == conic::Status::infeasible) return INFINITY;
  if (s.status == conic::Status::unbounded) return -INFINITY;
  return 0.5 * (s.primal_objective + s.dual_objective);
}

// Before the problem is read, as `isac sdp` checks its flags first.
void check_settings(double eps, int max_iters) {
  if (!(eps > 0.0) || !std::isfinite(eps))
    throw std::invalid_argument("--eps must be a positive number");
  if (max_iters < 1) throw std::invalid_argument("--max-iters must be >= 1");
}

py::dict solve(const conic::SdpaProblem& problem, double eps, int max_iters, bool reduce) {
  conic::Settings settings;
  settings.eps_abs = eps;
  settings.eps_rel = eps;
  settings.max_iters = max_iters;
  conic::SdpaSolve run;
  {
    const py::gil_scoped_release release;
    run = conic::solve_sdpa(problem, settings, reduce);
  }
  const conic::Summary& s = run.summary;
  py::dict out;
  out["status"] = conic::to_string(s.status);
  out["objective"] = sdpa_objective(s);
  out["primal_objective"] = s.primal_objective;
  out["dual_objective"] = s.dual_objective;
  out["iterations"] = s.iterations;
  out["setup_ms"] = s.setup_ms;
  out["solve_ms"] = s.solve_ms;
  out["primal_residual"] = s.primal_residual;
  out["dual_residual"] = s.dual_residual;
  out["gap"] = s.gap;
  out["reduced_constraints"] = run.reduced_constraints;
  out["combined_certificates"] = run.combined_certificates;
  return out;
}

py::dict solve_file(const std::string& path, double eps, int max_iters, bool reduce) {
  check_settings(eps, max_iters);
  return solve(conic::read_sdpa(path), eps, max_iters, reduce);
}

py::dict solve_text(const std::string& text, const std::string& name, double eps, int max_iters,
                    bool reduce) {
  check_settings(eps, max_iters);
  std::istringstream in(text);
  return solve(conic::parse_sdpa(in, name), eps, max_iters, reduce);
}

}  // namespace

void bind_sdpa(py::module_& m) {
  m.def("solve_sdpa_file", &solve_file, py::arg("path"), py::arg("eps"), py::arg("max_iters"),
        py::arg("reduce"));
  m.def("solve_sdpa_text", &solve_text, py::arg("text"), py::arg("name"), py::arg("eps"),
        py::arg("max_iters"), py::arg("reduce"));
}

}  // namespace isac::python
