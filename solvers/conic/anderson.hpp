#pragma once
// Anderson acceleration of a fixed-point map x -> T(x): with the last few
// differences S of iterates and Y of residuals g = x - T(x), the next point is
// T(x) - (S - Y) gamma, where gamma solves (Y'Y) gamma = Y'g (type II, a least
// squares fit) or (S'Y) gamma = S'g (type I, a secant condition).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

namespace isac::conic {

class AndersonAccelerator {
 public:
  AndersonAccelerator(int dim, int memory, double regularization, int type = 2);

  // Records (x, T(x)) and writes the accelerated next point to `next`.
  // Returns false (and next = T(x)) while the history is empty or the
  // least-squares system is singular.
  bool step(const Eigen::VectorXd& x, const Eigen::VectorXd& fx, Eigen::VectorXd& next);
  void reset();
  // Forgets the previous point but keeps the recorded differences: a warm
  // re-solve of a slightly changed problem starts with the secant information
  // of the previous map, which still describes the new one well.
  void restart_sequence() { has_previous_ = false; }

 private:
  int memory_;
  int type_;
  double regularization_;
  int count_ = 0;  // differences recorded since the last reset
  bool has_previous_ = false;
  Eigen::VectorXd prev_f_;
  Eigen::VectorXd prev_g_;
  Eigen::VectorXd g_;
  Eigen::MatrixXd delta_f_;
  Eigen::MatrixXd delta_g_;
  Eigen::MatrixXd delta_x_;
  Eigen::MatrixXd gram_;  // (type II: Y, type I: S)' Y, kept current column by column
  // Scratch of step(), kept so that an iteration allocates nothing once the
  // memory is full (malloc and free showed in the beamforming profile).
  Eigen::MatrixXd system_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd gamma_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  const Eigen::MatrixXd& left() const { return type_ == 1 ? delta_x_ : delta_g_; }
};

}  // namespace isac::conic
