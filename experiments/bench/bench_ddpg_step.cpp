// One DDPG trajectory step from the straight line (the first round of
// `proposed`, docs/model.md §6.6), scored as the BCD scores it: the learned
// flight's objective after FP beamforming against the BFWOT objective. The
// scenario and the job-file keys (rl_episodes, rl_agents, rl_hidden,
// bcd_patience, ...) come from the job file's first point; the options set
// the learner's internal settings (trajectory::LearnerSettings), which are
// not job-file keys.
//
//   build/bench_ddpg_step JOB.toml [--first R] [--jobs N]
//                         [--sigma S] [--gamma G] [--ou THETA] [--alt-noise F]
//                         [--evaluations K] [--correction C] [--bcd] [--sca-return]
//
// Per realization: CPU seconds of the step, its greedy return, the objective
// gain over BFWOT and the flight's largest lateral offset from the line.
// --bcd runs the whole descent of `proposed` (docs/model.md §6.4) with
// these learner settings instead: seconds of the job, BCD rounds, gain, and
// every round's objective (the algorithm's own descent, run_bcd with
// learned_trajectory_step; --correction applies to the single step only).
// --sca-return flies `sca`'s solution through the environment: how the
// reward ranks it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "engine/algorithms/bcd.hpp"
#include "engine/algorithms/learned_bcd.hpp"
#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/beamforming.hpp"
#include "engine/model/geometry.hpp"
#include "engine/trajectory/learned/trajectory_learner.hpp"
#include "engine/trajectory/learned/uav_env_projection.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "experiments/bench/job_range.hpp"

using namespace isac;

namespace {

// Process CPU time: the job runs on one thread, and wall time on a loaded
// machine would charge it for other processes.
double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

struct Options {
  int jobs = 0, first = 0;
  bool bcd = false, sca_return = false;
  std::uint64_t seed = 0;
  double correction = trajectory::UavEnvSettings{}.correction_penalty;
  model::ScenarioParams p;
  trajectory::LearnerSettings s;
};

Options parse(int argc, char** argv) {
  Options o;
  // Read after the job file: the learner's settings start from its keys.
  std::vector<std::function<void()>> learner;
  const auto real = [](const auto& value) { return std::stod(value()); };
  const bench::JobRange range = bench::read_job_range(
      argc, argv, "bench_ddpg_step", [&](const std::string& a, const auto& value) {
        if (a == "--sigma")
          learner.push_back([&o, v = real(value)] { o.s.noise_sigma = v; });
        else if (a == "--gamma")
          learner.push_back([&o, v = real(value)] { o.s.gamma = v; });
        else if (a == "--ou")
          learner.push_back([&o, v = real(value)] { o.s.noise_theta = v; });
        else if (a == "--alt-noise")
          learner.push_back([&o, v = real(value)] { o.s.altitude_noise = v; });
        else if (a == "--evaluations")
          learner.push_back([&o, v = std::stoi(value())] { o.s.evaluations = v; });
        else if (a == "--correction")
          o.correction = real(value);
        else if (a == "--sca-return")
          o.sca_return = true;
        else if (a == "--bcd")
          o.bcd = true;
        else
          return false;
        return true;
      });
  o.jobs = range.jobs;
  o.first = range.first;
  o.seed = range.plan.seed;
  o.p = range.plan.points.front().params;
  o.s = trajectory::learner_settings(o.p);
  for (const auto& set : learner) set();
  return o;
}

double objective(const model::ScenarioParams& p, const scenario::Realization& r,
                 const model::Trajectory& path) {
  const auto channels = algorithms::trajectory_channels(p, r, path);
  const auto bf = beamforming::optimize_beams(p, r.nodes, path, channels);
  return algorithms::score_solution(p, r, path, channels, bf.beams).sum_rate;
}

// The largest horizontal distance of any waypoint from the line o_0 -> o_f
// (waypoints as x, y, z triples).
double lateral_offset(const model::ScenarioParams& p, const std::vector<double>& xyz) {
  const double dx = p.end.x - p.start.x, dy = p.end.y - p.start.y;
  const double len = std::hypot(dx, dy);
  double worst = 0;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    worst =
        std::max(worst, std::abs((xyz[i] - p.start.x) * dy - (xyz[i + 1] - p.start.y) * dx) / len);
  return worst;
}

double lateral_offset(const model::ScenarioParams& p, const model::Trajectory& t) {
  std::vector<double> xyz;
  for (const auto& path : t.uav)
    for (const auto& o : path) xyz.insert(xyz.end(), {o.x, o.y, o.z});
  return lateral_offset(p, xyz);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::printf(
      "DDPG step, seed %llu, realizations %d..%d, crb %.3g, episodes %d, sigma %.2f, "
      "gamma %.2f, ou %.2f, hidden %d\n",
      static_cast<unsigned long long>(o.seed), o.first, o.first + o.jobs - 1, o.p.crb_threshold,
      o.s.episodes, o.s.noise_sigma, o.s.gamma, o.s.noise_theta, o.s.hidden);
  std::printf("%5s %8s %10s %10s %10s %8s %10s\n", "real", "step s", "return", "bfwot", "learned",
              "gain %", "offset m");
  const model::Trajectory line = trajectory::straight_line(o.p);
  double gain_sum = 0, gain_sq = 0, time_sum = 0;
  for (int k = 0; k < o.jobs; ++k) {
    const scenario::Realization r = scenario::make_realization(o.p, o.seed, o.first + k);
    const double base = objective(o.p, r, line);
    trajectory::UavEnvSettings reward;
    reward.fixed_beams_at_positions = true;
    reward.correction_penalty = o.correction;
    const trajectory::UavEnvironment env(o.p, r.nodes, r.slots, {}, reward);
    const double c0 = cpu_seconds();
    if (o.sca_return) {
      // The environment's return of the sca flight: how the reward ranks it.
      const algorithms::JobResult res = algorithms::run_algorithm("sca", o.p, r);
      model::Trajectory t;
      t.uav.assign(o.p.uavs, {});
      const int points = o.p.slots + 1;
      for (int u = 0; u < o.p.uavs; ++u)
        for (int n = 0; n < points; ++n) {
          const double* x = &res.trajectory[3 * (u * points + n)];
          t.uav[u].push_back({x[0], x[1], x[2]});
        }
      trajectory::UavEnvironment e(env);
      rl::Rng rng(0);
      rl::VectorX<float> obs(e.observation_size()), act(e.action_size());
      e.reset(rng, obs);
      double ret = 0, rate = 0, corr = 0, dev = 0;
      int crb = 0, energy = 0, speed = 0, sep = 0;
      for (int n = 1; n <= o.p.slots; ++n) {
        for (int u = 0; u < o.p.uavs; ++u)
          trajectory::waypoint_to_action(e.trajectory().uav[u].back(), t.uav[u][n], o.p, 1.0f,
                                         act.data() + 3 * u);
        ret += e.step(act, obs).reward;
        const auto& rep = e.last_step();
        rate += rep.sum_rate;
        corr += rep.correction;
        crb += rep.crb_violations;
        energy += rep.energy_violations;
        speed += rep.speed_violations;
        sep += rep.separation_violations;
        for (int u = 0; u < o.p.uavs; ++u)
          dev = std::max(dev, model::distance(e.trajectory().uav[u].back(), t.uav[u][n]));
      }
      std::printf(
          "      rate %.2f, crb %d, energy %d, speed %d, separation %d, correction %.2f, "
          "largest deviation %.1f m\n",
          rate, crb, energy, speed, sep, corr, dev);
      std::printf("%5d sca return %.2f, objective %.2f (%+.2f %%)\n", o.first + k, ret,
                  res.sum_rate, 100 * (res.sum_rate - base) / base);
      continue;
    }
    if (o.bcd) {
      // The descent of `proposed` itself, with these learner settings.
      algorithms::BcdTrace trace;
      const algorithms::JobResult res = algorithms::run_bcd(
          o.p, r, algorithms::BcdRules::from(o.p), algorithms::bcd_beam_step(o.p, r),
          algorithms::learned_trajectory_step(o.p, r, algorithms::TrajectoryLearner::ddpg, o.s),
          &trace);
      const double seconds = cpu_seconds() - c0;
      const double gain = 100 * (res.sum_rate - res.history.front()) / res.history.front();
      gain_sum += gain;
      gain_sq += gain * gain;
      time_sum += seconds;
      std::printf(
          "%5d %8.2f %10zu %10.2f %10.2f %8.2f %10.1f  %s %.2f kJ  beams %.2f s, "
          "updates %.2f s, env %.2f s\n",
          o.first + k, seconds, res.history.size() - 1, res.history.front(), res.sum_rate, gain,
          lateral_offset(o.p, res.trajectory), algorithms::to_string(res.status),
          *std::max_element(res.energy_per_uav.begin(), res.energy_per_uav.end()) / 1000,
          trace.seconds(&algorithms::RoundTrace::beamforming_s), trace.phase_seconds("updates"),
          trace.phase_seconds("environment"));
      std::printf("      rounds:");
      for (double h : res.history) std::printf(" %.1f", h);
      std::printf("\n");
      std::fflush(stdout);
      continue;
    }
    const trajectory::LearnedTrajectory learned =
        trajectory::learn_trajectory_ddpg(env, 1000u + static_cast<unsigned>(k), &line, o.s);
    const double seconds = cpu_seconds() - c0;
    const double rate = objective(o.p, r, learned.trajectory);
    const double gain = 100 * (rate - base) / base;
    gain_sum += gain;
    gain_sq += gain * gain;
    time_sum += seconds;
    std::printf("%5d %8.2f %10.2f %10.2f %10.2f %8.2f %10.1f\n", o.first + k, seconds,
                learned.flight_score, base, rate, gain, lateral_offset(o.p, learned.trajectory));
    std::fflush(stdout);
  }
  const double n = o.jobs, mean = gain_sum / n;
  const double sd = n > 1 ? std::sqrt(std::max(0.0, (gain_sq - n * mean * mean) / (n - 1))) : 0;
  std::printf("mean %8.2f s, gain %.2f %% (sd %.2f)\n", time_sum / n, mean, sd);
  return 0;
}
