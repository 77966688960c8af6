#pragma once
// One conic solver kept across the FP iterations of one slot: the first call
// sets it up (sharing the symbolic analysis of an earlier problem with the
// same sparsity, e.g. another slot's), later calls with the same sparsity only
// update A, b, c and solve warm from the previous solution.
#include <memory>
#include <vector>

#include "solvers/conic/solver.hpp"

namespace isac::beamforming {

// Symbolic analyses by sparsity pattern, shared by the solvers of all slots.
class SymbolicCache {
 public:
  std::shared_ptr<const conic::LdlSymbolic> find(const conic::SparseMatrix& a) const;
  void add(const conic::SparseMatrix& a, std::shared_ptr<const conic::LdlSymbolic> symbolic);

 private:
  struct Entry {
    conic::SparseMatrix pattern;
    std::shared_ptr<const conic::LdlSymbolic> symbolic;
  };
  std::vector<Entry> entries_;
};

bool same_pattern(const conic::SparseMatrix& a, const conic::SparseMatrix& b);

class WarmSolver {
 public:
  // Solves `problem`; with settings.warm_start, warm when the previous
  // problem had the same sparsity and the same cone; otherwise a cold setup
  // that still shares the symbolic analysis. Returns the summary; solution() has the point.
  const conic::Summary& solve(const conic::ConicProblem& problem, const conic::Settings& settings,
                              SymbolicCache& cache);
  const conic::ConicSolution& solution() const { return solver_.solution(); }

 private:
  conic::Solver solver_;
  bool ready_ = false;
};

}  // namespace isac::beamforming
