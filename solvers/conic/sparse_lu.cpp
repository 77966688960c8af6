#include "solvers/conic/sparse_lu.hpp"

#include <algorithm>

#include <klu.h>

namespace isac::conic {

struct SparseLu::Handles {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;

  Handles() {
    klu_defaults(&common);
    common.halt_if_singular = 1;
  }
  ~Handles() {
    drop_numeric();
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
  Handles(const Handles&) = delete;
  Handles& operator=(const Handles&) = delete;
  void drop_numeric() {
    if (numeric) klu_free_numeric(&numeric, &common);
  }
};

SparseLu::SparseLu() : handles_(std::make_unique<Handles>()) {}
SparseLu::~SparseLu() = default;

bool SparseLu::factor(const SparseMatrix& matrix) {
  Handles& h = *handles_;
  const auto n = static_cast<int>(matrix.cols());
  if (!matrix.isCompressed() || matrix.rows() != n) return false;
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  const int nonzeros = outer[n];
  const bool same = h.symbolic && static_cast<int>(outer_.size()) == n + 1 &&
                    std::equal(outer, outer + n + 1, outer_.begin()) &&
                    static_cast<int>(inner_.size()) == nonzeros &&
                    std::equal(inner, inner + nonzeros, inner_.begin());
  h.drop_numeric();
  if (!same) {
    outer_.assign(outer, outer + n + 1);
    inner_.assign(inner, inner + nonzeros);
    if (h.symbolic) klu_free_symbolic(&h.symbolic, &h.common);
    h.symbolic = klu_analyze(n, outer_.data(), inner_.data(), &h.common);
    if (!h.symbolic) return false;
  }
  // KLU's interface is not const-correct; it does not write the matrix.
  h.numeric = klu_factor(outer_.data(), inner_.data(), const_cast<double*>(matrix.valuePtr()),
                         h.symbolic, &h.common);
  return h.numeric != nullptr && h.common.status == KLU_OK;
}

bool SparseLu::solve(Eigen::VectorXd& rhs) {
  Handles& h = *handles_;
  if (!h.numeric) return false;
  const auto n = static_cast<int>(rhs.size());
  return klu_solve(h.symbolic, h.numeric, n, 1, rhs.data(), &h.common) == 1 && rhs.allFinite();
}

}  // namespace isac::conic
