// isac._core.solve_sdpa: `isac sdp` in-process, on a file, on SDPA text or
// on SDPA's sparse entries as arrays, with the solution.
#include <cmath>
#include <sstream>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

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

// Diagonal blocks as 1-D arrays, the way SDPA writes them.
py::list blocks(const conic::SdpaProblem& problem, const std::vector<Eigen::MatrixXd>& values) {
  py::list out;
  for (std::size_t b = 0; b < values.size(); ++b) {
    if (problem.blocks[b] < 0)
      out.append(py::cast(Eigen::VectorXd(values[b].col(0))));
    else
      out.append(py::cast(values[b]));
  }
  return out;
}

py::dict solve(const conic::SdpaProblem& problem, double eps, int max_iters, bool reduce) {
  conic::Settings settings;
  settings.eps_abs = eps;
  settings.eps_rel = eps;
  settings.max_iters = max_iters;
  conic::SdpaSolve run;
  {
    const py::gil_scoped_release release;
    run = conic::solve_sdpa(problem, settings, reduce, {}, true);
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
  out["phase"] = conic::to_string(s.phase);
  out["interior_point_iterations"] = s.interior_point_iterations;
  out["x"] = run.solution.x;
  out["Y"] = blocks(problem, run.solution.dual);
  out["Z"] = blocks(problem, run.solution.slack);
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

using Ints = py::array_t<long, py::array::c_style | py::array::forcecast>;
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

[[noreturn]] void bad(const std::string& reason) {
  throw std::invalid_argument("solve_sdp: " + reason);
}

// SDPA's sparse entries as arrays (indices 0-based, row <= col), checked as
// read_sdpa checks a file, since a bad index would be a write out of bounds.
conic::SdpaProblem problem_from_arrays(const Doubles& c, const Ints& sizes, const Ints& matrix,
                                       const Ints& block, const Ints& row, const Ints& col,
                                       const Doubles& value) {
  if (c.ndim() != 1 || c.size() < 1) bad("c must be a vector of at least one number");
  if (sizes.ndim() != 1 || sizes.size() < 1) bad("blocks must list at least one block size");
  const py::ssize_t count = value.size();
  for (const auto* a : {&matrix, &block, &row, &col})
    if (a->ndim() != 1 || a->size() != count) bad("the entry arrays differ in length");
  conic::SdpaProblem p;
  p.m = static_cast<int>(c.size());
  p.c = Eigen::Map<const Eigen::VectorXd>(c.data(), c.size());
  if (!p.c.allFinite()) bad("c is not finite");
  for (py::ssize_t k = 0; k < sizes.size(); ++k) {
    const long size = sizes.at(k);
    if (size == 0 || std::abs(size) > 100000) bad("block size must be a nonzero integer");
    p.blocks.push_back(static_cast<int>(size));
  }
  p.entries.reserve(static_cast<std::size_t>(count));
  for (py::ssize_t k = 0; k < count; ++k) {
    const long i = matrix.at(k), b = block.at(k), r = row.at(k), j = col.at(k);
    const double v = value.at(k);
    if (i < 0 || i > p.m) bad("matrix index " + std::to_string(i) + " outside 0..m");
    if (b < 0 || b >= static_cast<long>(p.blocks.size()))
      bad("block index " + std::to_string(b) + " outside the blocks");
    const long n = std::abs(p.blocks[b]);
    if (r < 0 || r > j || j >= n) bad("entry outside the upper triangle of its block");
    if (p.blocks[b] < 0 && r != j) bad("off-diagonal entry in a diagonal block");
    if (!std::isfinite(v)) bad("an entry is not finite");
    p.entries.push_back(
        {static_cast<int>(i), static_cast<int>(b), static_cast<int>(r), static_cast<int>(j), v});
  }
  return p;
}

py::dict solve_arrays(const Doubles& c, const Ints& sizes, const Ints& matrix, const Ints& block,
                      const Ints& row, const Ints& col, const Doubles& value, double eps,
                      int max_iters, bool reduce) {
  check_settings(eps, max_iters);
  return solve(problem_from_arrays(c, sizes, matrix, block, row, col, value), eps, max_iters,
               reduce);
}

}  // namespace

void bind_sdpa(py::module_& m) {
  m.def("solve_sdpa_file", &solve_file, py::arg("path"), py::arg("eps"), py::arg("max_iters"),
        py::arg("reduce"));
  m.def("solve_sdpa_text", &solve_text, py::arg("text"), py::arg("name"), py::arg("eps"),
        py::arg("max_iters"), py::arg("reduce"));
  m.def("solve_sdpa_arrays", &solve_arrays, py::arg("c"), py::arg("blocks"), py::arg("matrix"),
        py::arg("block"), py::arg("row"), py::arg("col"), py::arg("value"), py::arg("eps"),
        py::arg("max_iters"), py::arg("reduce"));
}

}  // namespace isac::python
