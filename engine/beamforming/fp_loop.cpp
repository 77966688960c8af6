#include "engine/beamforming/fp_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/beamforming/comm_step_closed_form.hpp"
#include "engine/beamforming/comm_step_conic.hpp"
#include "engine/beamforming/energy_coupling.hpp"
#include "engine/beamforming/feasibility.hpp"
#include "engine/beamforming/rank_one.hpp"
#include "engine/beamforming/sensing_step.hpp"
#include "engine/beamforming/warm_solver.hpp"
#include "engine/model/fixed_beams.hpp"

namespace isac::beamforming {

conic::Settings default_conic_settings() {
  conic::Settings s;
  s.eps_abs = 1e-6;
  s.eps_rel = 1e-6;
  s.warm_start = true;
  s.max_iters = 20000;
  // The Newton refinement slows the FP's warm-started, loosely solved steps
  // down (docs/model.md §6.5, measured in docs/experiments-log.md,
  // "Beamforming (plain FP step, conic path)").
  s.refine_steps = 0;
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;

// Power (P_max units) below which an extracted beam's lambda2/lambda1 is
// not recorded: the solver's eps 1e-6 leaves eigenvalues of order 1e-6 in
// every covariance, so a beam the FP is switching off (trace 1e-5..1e-4)
// shows a ratio of 1e-2..1 that says nothing about the relaxation.
constexpr double kNegligiblePower = 1e-3;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class FpRun {
 public:
  FpRun(const model::ScenarioParams& p, const model::GroundNodes& nodes,
        const model::Trajectory& trajectory, const std::vector<model::SlotChannels>& channels,
        const FpOptions& options, BeamformingResult& result)
      : p_(p), nodes_(nodes), channels_(channels), options_(options), result_(result) {
    problems_.reserve(channels.size());
    for (const model::SlotChannels& ch : channels)
      problems_.push_back(make_slot_problem(p, nodes, ch));
    allowance_ = energy_allowance(p, trajectory.uav);
    settled_.assign(channels.size(), false);
    // With every UAV able to spend full power in every slot, (8d) cannot bind
    // and the slots are independent problems.
    independent_ = (allowance_.array() >= static_cast<double>(channels.size())).all();
    comm_solvers_.resize(channels.size());
    slot_ratio_.assign(channels.size(), 0.0);
    slot_gain_.assign(channels.size(), 1.0);
    for (const SlotProblem& sp : problems_)
      for (bool f : sp.frozen) result_.infeasible_pairs += f ? 1 : 0;
  }

  std::vector<ScaledBeams> start(const std::vector<model::SlotBeams>* given) const {
    std::vector<ScaledBeams> beams;
    beams.reserve(problems_.size());
    const model::FixedBeamSettings fixed{p_.p_max, p_.noise_power, p_.crb_threshold};
    for (std::size_t n = 0; n < problems_.size(); ++n) {
      beams.push_back(
          to_scaled(given ? (*given)[n] : model::fixed_beams(channels_[n], nodes_, p_.uavs, fixed),
                    p_.p_max));
      repair_slot(problems_[n], beams.back());
    }
    fit_user_energy(problems_, allowance_, beams);
    return beams;
  }

  // Sum rate of each slot by the engine's own model (bit/Hz).
  std::vector<double> slot_objectives(const std::vector<ScaledBeams>& beams) const {
    std::vector<double> out(beams.size(), 0.0);
    for (std::size_t n = 0; n < beams.size(); ++n) {
      const model::SlotMetrics m =
          model::evaluate_slot(channels_[n], to_physical(beams[n], p_.p_max), nodes_, p_.uavs,
                               p_.noise_power, p_.slot_duration());
      for (double r : m.rate) out[n] += r;
    }
    return out;
  }

  // One step over all slots with energy coupling, accepted slot by slot only
  // where it does not lower that slot's rate (and as a whole if mixing old
  // and new slots would break the energy budget).
  void step(int iteration, StepKind kind, std::vector<ScaledBeams>& beams,
            std::vector<double>& objectives) {
    std::vector<double> ratio(problems_.size(), 0.0);
    const PricedStep run = [&](const Eigen::VectorXd& price) {
      std::vector<ScaledBeams> out = beams;
      for (std::size_t n = 0; n < problems_.size(); ++n) {
        if (settled_[n]) continue;
        if (kind == StepKind::comm)
          comm_step(n, beams[n], price, out[n], ratio[n]);
        else
          sensing_step(n, beams[n], price, out[n]);
      }
      return out;
    };
    CoupledStep next = couple_energy(run, problems_, allowance_);
    if (options_.observer)
      for (std::size_t n = 0; n < problems_.size(); ++n)
        options_.observer(
            {iteration, kind, static_cast<int>(n), &problems_[n], &beams[n], &next.price});
    const std::vector<double> candidate = slot_objectives(next.beams);
    std::vector<ScaledBeams> mixed = beams;
    std::vector<double> mixed_objectives = objectives;
    for (std::size_t n = 0; n < problems_.size(); ++n)
      if (candidate[n] >= objectives[n]) {
        mixed[n] = next.beams[n];
        mixed_objectives[n] = candidate[n];
        if (kind == StepKind::comm) slot_ratio_[n] = ratio[n];
      }
    const Eigen::VectorXd use = energy_use(problems_, mixed);
    if (((use - allowance_).array() > 0).any() &&
        ((energy_use(problems_, beams) - allowance_).array() <= 0).all()) {
      // Mixing broke the budget: all or nothing.
      if (total(candidate) >= total(objectives)) {
        beams = std::move(next.beams);
        objectives = candidate;
      }
      return;
    }
    beams = std::move(mixed);
    objectives = std::move(mixed_objectives);
  }

  // A slot whose FP iteration gained less than `tolerance` (relative) is
  // converged; when the slots are independent it is not stepped again (its
  // next step would start from the same state and gain as little).
  void settle(const std::vector<double>& before, const std::vector<double>& after,
              double tolerance) {
    for (std::size_t n = 0; n < before.size(); ++n)
      slot_gain_[n] = std::abs(after[n] - before[n]) / std::max(std::abs(before[n]), 1e-300);
    if (!independent_) return;
    for (std::size_t n = 0; n < before.size(); ++n)
      if (!(after[n] - before[n] > tolerance * std::max(std::abs(before[n]), 1e-300)))
        settled_[n] = true;
  }

  double rank_ratio() const {
    return slot_ratio_.empty() ? 0.0 : *std::max_element(slot_ratio_.begin(), slot_ratio_.end());
  }

  static double total(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s;
  }

 private:
  // Inexact FP: a slot far from its fixed point gains more from a cheap step
  // than from an exact one, so its comm step is solved to a tolerance that
  // follows its last relative gain, down to options_.conic's own as it
  // converges (the steps that decide the end point are accurate ones).
  conic::Settings step_settings(std::size_t n) const {
    conic::Settings s = options_.conic;
    if (options_.inexact_factor > 0) {
      const double eps = std::clamp(options_.inexact_factor * slot_gain_[n], s.eps_abs,
                                    std::max(s.eps_abs, options_.loosest_eps));
      s.eps_abs = s.eps_rel = eps;
    }
    return s;
  }

  void comm_step(std::size_t n, const ScaledBeams& now, const Eigen::VectorXd& price,
                 ScaledBeams& out, double& ratio) {
    const SlotProblem& sp = problems_[n];
    Clock::time_point t0 = Clock::now();
    const CommWeights cw = comm_weights(sp, now, price);
    if (p_.algorithm.bf_comm_step == model::CommStep::closed_form) {
      out.user = comm_step_closed_form(sp, cw);
      ratio = 0;
      relax(now, out);
      fit_user_power(sp, out);
      result_.timing.closed_form_s += since(t0);
      return;
    }
    const CommProgram program = comm_program(sp, cw);
    if (program.users.empty()) return;
    t0 = Clock::now();
    const conic::Summary& s = comm_solvers_[n].solve(program.problem, step_settings(n), symbolic_);
    result_.timing.conic_s += since(t0);
    ++result_.conic_solves;
    result_.conic_iterations += s.iterations;
    if (s.status != conic::Status::solved && s.status != conic::Status::inaccurate) return;
    t0 = Clock::now();
    const std::vector<model::CMatrix> g =
        comm_covariances(sp, program, comm_solvers_[n].solution().x);
    ratio = 0;
    for (int v : program.users) {
      const RankOne r = rank_one(g[v]);
      out.user.col(v) = r.vector;
      if (r.vector.squaredNorm() > kNegligiblePower) ratio = std::max(ratio, r.ratio);
    }
    relax(now, out);
    fit_user_power(sp, out);
    result_.timing.closed_form_s += since(t0);
  }

  // The relaxed FP step (docs/model.md §6.5): the user beams move a fraction
  // of the way to the step's solution. The plain step switches weak users
  // off within a few iterations and the FP settles at a poorer fixed point.
  // Power stays within (8c): the squared norm is convex, so the blend spends
  // at most what the larger of its two ends does.
  void relax(const ScaledBeams& now, ScaledBeams& out) const {
    const double a = p_.algorithm.bf_relaxation;
    if (a < 1) out.user = now.user + a * (out.user - now.user);
  }

  void sensing_step(std::size_t n, const ScaledBeams& now, const Eigen::VectorXd& price,
                    ScaledBeams& out) {
    const Clock::time_point t0 = Clock::now();
    const SlotProblem& sp = problems_[n];
    out.target = sensing_step_closed_form(sp, sensing_weights(sp, now, price), now.target);
    fit_user_power(sp, out);
    result_.timing.closed_form_s += since(t0);
  }

  const model::ScenarioParams& p_;
  const model::GroundNodes& nodes_;
  const std::vector<model::SlotChannels>& channels_;
  const FpOptions& options_;
  BeamformingResult& result_;
  std::vector<SlotProblem> problems_;
  Eigen::VectorXd allowance_;
  std::vector<WarmSolver> comm_solvers_;
  SymbolicCache symbolic_;
  std::vector<double> slot_ratio_;
  std::vector<double> slot_gain_;
  std::vector<bool> settled_;
  bool independent_ = false;
};

}  // namespace

BeamformingResult run_fp(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         const model::Trajectory& trajectory,
                         const std::vector<model::SlotChannels>& channels,
                         const std::vector<model::SlotBeams>* start, const FpOptions& options) {
  const Clock::time_point t0 = Clock::now();
  BeamformingResult result;
  FpRun run(p, nodes, trajectory, channels, options, result);
  std::vector<ScaledBeams> beams = run.start(start);
  std::vector<double> objectives = run.slot_objectives(beams);
  result.history.push_back(FpRun::total(objectives));
  for (int it = 0; it < p.algorithm.bf_max_iterations; ++it) {
    const std::vector<double> previous = objectives;
    run.step(it, StepKind::comm, beams, objectives);
    run.step(it, StepKind::sensing, beams, objectives);
    run.settle(previous, objectives, p.algorithm.bf_tolerance);
    const double before = result.history.back();
    const double after = FpRun::total(objectives);
    result.history.push_back(after);
    ++result.fp_iterations;
    if (!(after - before > p.algorithm.bf_tolerance * std::max(std::abs(before), 1e-300))) break;
  }
  result.rank_ratio = run.rank_ratio();
  result.beams.reserve(beams.size());
  for (const ScaledBeams& b : beams) result.beams.push_back(to_physical(b, p.p_max));
  result.timing.total_s = since(t0);
  return result;
}

BeamformingResult optimize_beams(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                                 const model::Trajectory& trajectory,
                                 const std::vector<model::SlotChannels>& channels,
                                 const std::vector<model::SlotBeams>* start) {
  FpOptions options;
  options.conic = default_conic_settings();
  return run_fp(p, nodes, trajectory, channels, start, options);
}

}  // namespace isac::beamforming
