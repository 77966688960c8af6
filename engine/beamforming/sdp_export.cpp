#include "engine/beamforming/sdp_export.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "engine/beamforming/comm_step_conic.hpp"
#include "engine/beamforming/sensing_step_conic.hpp"

namespace isac::beamforming {

namespace {

const double kSqrt2 = std::sqrt(2.0);

// Rows of the real embedding E of order 2n (svec: lower triangle column by
// column, off-diagonal entries times sqrt 2) as combinations of the n^2
// Hermitian rows: E(i, j) with both indices in one half is Re H(p, q); in
// the lower-left half it is Im H(p, q) = B(p, q).
std::vector<Eigen::Triplet<double>> embedding_map(int n, int row0, int col0) {
  auto start = [&](int j) { return j * (2 * n - j); };
  auto base = [&](int i, int j) { return start(j) + 2 * (i - j) - 1; };
  std::vector<Eigen::Triplet<double>> t;
  int row = row0;
  for (int j = 0; j < 2 * n; ++j)
    for (int i = j; i < 2 * n; ++i, ++row) {
      const double off = i == j ? 1.0 : kSqrt2;
      const int p = i % n, q = j % n;
      if ((i < n) == (j < n)) {  // Re H(p, q), p >= q within a diagonal half
        const int a = std::max(p, q), b = std::min(p, q);
        if (a == b)
          t.emplace_back(row, col0 + start(b), off);
        else
          t.emplace_back(row, col0 + base(a, b), off / kSqrt2);
      } else if (p != q) {  // lower-left half: B(p, q) = Im H(p, q)
        if (p > q)
          t.emplace_back(row, col0 + base(p, q) + 1, off / kSqrt2);
        else
          t.emplace_back(row, col0 + base(q, p) + 1, -off / kSqrt2);
      }
    }
  return t;
}

}  // namespace

conic::ConicProblem embed_hermitian_blocks(const conic::ConicProblem& problem) {
  const conic::ConeSpec& cone = problem.cone;
  const int kept = problem.constraints() - [&] {
    int rows = 0;
    for (int n : cone.hpsd) rows += n * n;
    return rows;
  }();
  conic::ConeSpec embedded = cone;
  embedded.hpsd.clear();
  for (int n : cone.hpsd) embedded.psd.push_back(2 * n);
  const int rows = embedded.dim();  // throws when the real blocks' rows exceed int
  // s_new = T s_old: the identity on the rows kept, the embedding map on each
  // Hermitian block.
  std::vector<Eigen::Triplet<double>> t;
  for (int r = 0; r < kept; ++r) t.emplace_back(r, r, 1.0);
  int new_row = kept, old_row = kept;
  for (int n : cone.hpsd) {
    const std::vector<Eigen::Triplet<double>> block = embedding_map(n, new_row, old_row);
    t.insert(t.end(), block.begin(), block.end());
    new_row += static_cast<int>(conic::psd_rows(2 * n));
    old_row += n * n;
  }
  conic::SparseMatrix map(rows, problem.constraints());
  map.setFromTriplets(t.begin(), t.end());
  conic::ConicProblem out;
  out.a = map * problem.a;
  out.a.makeCompressed();
  out.b = map * problem.b;
  out.c = problem.c;
  out.cone = embedded;
  return out;
}

conic::SdpaProblem step_sdpa(const conic::ConicProblem& problem) {
  return conic::to_sdpa(embed_hermitian_blocks(problem));
}

conic::ConicProblem step_program(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                                 const model::Trajectory& trajectory,
                                 const std::vector<model::SlotChannels>& channels, int slot,
                                 int iteration, StepKind step) {
  if (slot < 0 || slot >= static_cast<int>(channels.size()))
    throw std::invalid_argument("slot " + std::to_string(slot) + " is not in 0.." +
                                std::to_string(channels.size() - 1));
  std::optional<conic::ConicProblem> found;
  FpOptions options;
  options.conic = default_conic_settings();
  options.observer = [&](const StepTrace& t) {
    if (t.iteration != iteration || t.step != step || t.slot != slot) return;
    if (step == StepKind::comm)
      found = comm_program(*t.problem, comm_weights(*t.problem, *t.beams, *t.price)).problem;
    else
      found = sensing_program(*t.problem, sensing_weights(*t.problem, *t.beams, *t.price)).problem;
  };
  model::ScenarioParams run = p;
  run.algorithm.bf_max_iterations = iteration + 1;
  const BeamformingResult r = run_fp(run, nodes, trajectory, channels, nullptr, options);
  if (!found)
    throw std::invalid_argument("the FP loop stopped after " + std::to_string(r.fp_iterations) +
                                " iterations, before iteration " + std::to_string(iteration));
  if (found->variables() == 0)
    throw std::invalid_argument("slot " + std::to_string(slot) +
                                " has no program: every UAV's CRBs are infeasible there");
  return *found;
}

}  // namespace isac::beamforming
