#pragma once
// The SDPA sparse format (.dat-s): the problem
//   (P) min c'x  s.t.  sum_i F_i x_i - F_0 = X psd
//   (D) max tr(F_0 Y)  s.t.  tr(F_i Y) = c_i, Y psd
// over a block-diagonal space; a negative block size is a diagonal (LP) block.
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/conic/problem.hpp"

namespace isac::conic {

// A malformed file: what() is one line "FILE:LINE: reason".
class SdpaError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct SdpaEntry {
  int matrix = 0;  // 0 for F_0, i for F_i
  int block = 0;   // 0-based
  int row = 0;     // 0-based, row <= col
  int col = 0;
  double value = 0.0;
};

struct SdpaProblem {
  int m = 0;                // number of constraint matrices F_1..F_m
  std::vector<int> blocks;  // block sizes, negative for diagonal blocks
  Eigen::VectorXd c;        // size m
  std::vector<SdpaEntry> entries;
};

SdpaProblem read_sdpa(const std::string& path);
SdpaProblem parse_sdpa(std::istream& in, const std::string& name);
// Full precision (round-trips exactly). Throws SdpaError when `path` cannot be written.
void write_sdpa(const SdpaProblem& problem, const std::string& path);
void write_sdpa(const SdpaProblem& problem, std::ostream& out);

// The cone program min c'x s.t. Ax + s = b, s in K with s = vec(sum F_i x_i - F_0):
// the diagonal blocks become nonnegative rows (first, in file order), the
// others PSD blocks. Its primal objective is that of (P), its dual that of (D).
// With detect_hermitian, a block of order 2n in which every F_i is the real
// embedding [[A, -B], [B, A]] of a Hermitian A + iB becomes an n x n Hermitian
// PSD block (the same feasible set for x, a quarter of the projection work).
ConicProblem to_conic(const SdpaProblem& sdpa, bool detect_hermitian = true);

// The solution of to_conic(sdpa, detect_hermitian) in SDPA's blocks: one
// matrix per block, for a diagonal block the n x 1 column of its diagonal,
// for the others the symmetric n x n matrix. sdpa_dual gives (D)'s Y from
// the cone program's dual y: tr(F_i Y) = -(A'y)_i and tr(F_0 Y) = -b'y, also
// for the blocks solved as Hermitian ones. sdpa_slack gives sum F_i x_i -
// F_0 for (P)'s x. Both throw std::invalid_argument when the vector's size
// does not fit the problem.
std::vector<Eigen::MatrixXd> sdpa_dual(const SdpaProblem& sdpa, const Eigen::VectorXd& y,
                                       bool detect_hermitian = true);
std::vector<Eigen::MatrixXd> sdpa_slack(const SdpaProblem& sdpa, const Eigen::VectorXd& x);

// Blocks (0-based) whose every matrix has the real-embedding structure.
std::vector<bool> hermitian_blocks(const SdpaProblem& sdpa);
// The inverse of to_conic for problems with only nonnegative and PSD rows
// (std::invalid_argument otherwise): each nonnegative row becomes a 1x1
// diagonal entry of one LP block.
SdpaProblem to_sdpa(const ConicProblem& problem);

}  // namespace isac::conic
