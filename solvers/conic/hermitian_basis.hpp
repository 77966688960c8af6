#pragma once
// The eigenbasis V of a Hermitian PSD block, as the Newton refinement uses
// it: packed rows into the eigenbasis (V^H X V) and back (V X V^H). Plain
// real arithmetic on split real and imaginary parts: at the orders of the
// beamforming blocks Eigen's complex matrix product spends most of its time
// packing and blocking for matrices a hundred times larger.
#include <vector>

#include <Eigen/Core>

namespace isac::conic {

class SmallHermitianEigen;

class HermitianBasis {
 public:
  // The eigenvectors of a decomposition, or the columns of a unitary matrix.
  void assign(const SmallHermitianEigen& eig);
  void assign(const Eigen::MatrixXcd& vectors);

  int order() const { return n_; }

  // V^H X V (into) or V X V^H of the Hermitian matrix X in packed rows (the
  // layout of ConeSpec::hpsd); out may alias in.
  void change(const Eigen::Ref<const Eigen::VectorXd>& in, Eigen::Ref<Eigen::VectorXd> out,
              bool into) const;

 private:
  // V from entry(i, k), a std::complex<double>.
  template <class Entry>
  void set(int n, const Entry& entry);

  int n_ = 0;
  // V and V^H, column-major, split into real and imaginary parts.
  std::vector<double> v_re_, v_im_, vh_re_, vh_im_;
  // The unpacked matrix and the half-way product (no allocation per call; an
  // instance serves one solver at a time).
  mutable std::vector<double> x_re_, x_im_, w_re_, w_im_;
};

}  // namespace isac::conic
