// How the UAV environment's reward ranks flights, against the objective
// after FP beamforming (docs/model.md §6.6).
//
//   build/bench_trajectory_reward [REALIZATIONS [GAMMA [SEED]]]
//     hand-steered flights (every UAV aims at a point a fraction of the way
//     from the line to its cluster centre at 15 m/s; the projection brings it
//     home): FP objective after optimize_beams (closed form), and the return
//     of the environment with the BFWOT beams held fixed and with the fixed
//     beams re-adapted at the positions flown.
//   build/bench_trajectory_reward learn REALIZATIONS SEED EPISODES HIDDEN SIGMA
//                                 [EVALUATIONS [REWARD_SCALE [IMITATION [GAMMA]]]]
//     one DDPG trajectory step from the straight line on the re-adapted
//     reward, scored after beamforming.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/beamforming.hpp"
#include "engine/scenario/realization.hpp"
#include "engine/trajectory/learned/trajectory_learner.hpp"
#include "engine/trajectory/learned/uav_env.hpp"
#include "engine/trajectory/learned/uav_env_projection.hpp"
#include "engine/trajectory/straight_line.hpp"

using namespace isac;

namespace {

struct Flight {
  model::Trajectory path;
  double ret = 0;
  int crb = 0, energy = 0, speed = 0, sep = 0;
  double corr = 0;
};

// Every UAV aims at its goal each slot (the projection brings it home).
Flight fly(trajectory::UavEnvironment& env, const std::vector<model::Vec3>& goal) {
  rl::Rng rng(0);
  rl::VectorX<float> obs(env.observation_size()), a(env.action_size());
  env.reset(rng, obs);
  Flight f;
  const auto& p = env.params();
  for (int k = 0; k < p.slots; ++k) {
    for (int u = 0; u < p.uavs; ++u) {
      const model::Vec3 from = env.trajectory().uav[u].back();
      model::Vec3 to = goal[u];
      const double dx = to.x - from.x, dy = to.y - from.y, d = std::hypot(dx, dy);
      const double step = 15.0 * p.slot_duration();
      if (d > step) to = {from.x + dx * step / d, from.y + dy * step / d, to.z};
      trajectory::waypoint_to_action(from, to, p, 1.0f, a.data() + 3 * u);
    }
    f.ret += env.step(a, obs).reward;
    const auto& rep = env.last_step();
    f.crb += rep.crb_violations;
    f.energy += rep.energy_violations;
    f.speed += rep.speed_violations;
    f.sep += rep.separation_violations;
    f.corr += rep.correction;
  }
  f.path = env.trajectory();
  return f;
}

// BFWOT's objective and beams (the straight line with FP beamforming).
std::pair<double, std::vector<model::SlotBeams>> bfwot(const model::ScenarioParams& p,
                                                       const scenario::Realization& r) {
  const model::Trajectory line = trajectory::straight_line(p);
  const auto ch = algorithms::trajectory_channels(p, r, line);
  auto bf = beamforming::optimize_beams(p, r.nodes, line, ch);
  const double rate = algorithms::score_solution(p, r, line, ch, bf.beams).sum_rate;
  return {rate, std::move(bf.beams)};
}

trajectory::UavEnvSettings readapted() {
  trajectory::UavEnvSettings s;
  s.fixed_beams_at_positions = true;
  return s;
}

}  // namespace

int learn(int argc, char** argv) {
  const int reals = std::atoi(argv[2]);
  const std::uint64_t seed = std::strtoull(argv[3], nullptr, 10);
  trajectory::LearnerSettings ls;
  ls.episodes = std::atoi(argv[4]);
  ls.hidden = std::atoi(argv[5]);
  ls.noise_sigma = std::atof(argv[6]);
  ls.evaluations = argc > 7 ? std::atoi(argv[7]) : 8;
  ls.reward_scale = argc > 8 ? std::atof(argv[8]) : 1.0;
  ls.imitation_steps = argc > 9 ? std::atoi(argv[9]) : 200;
  ls.gamma = argc > 10 ? std::atof(argv[10]) : 0.99;
  model::ScenarioParams p;
  p.crb_threshold = 5e-6;
  p.algorithm.bf_comm_step = model::CommStep::closed_form;
  double mean = 0;
  for (int ri = 0; ri < reals; ++ri) {
    const scenario::Realization r = scenario::make_realization(p, seed, ri);
    const model::Trajectory line = trajectory::straight_line(p);
    const double base = bfwot(p, r).first;
    trajectory::UavEnvironment env(p, r.nodes, r.slots, {}, readapted());
    trajectory::LearnerTiming t;
    const trajectory::TrajectoryTask task{&env, 1000u + ri, &line};
    const auto t0 = std::chrono::steady_clock::now();
    const auto out = trajectory::learn_trajectories_ddpg({&task, 1}, ls, 1, &t);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto ch = algorithms::trajectory_channels(p, r, out[0].trajectory);
    const auto bf = beamforming::optimize_beams(p, r.nodes, out[0].trajectory, ch);
    const auto s = algorithms::score_solution(p, r, out[0].trajectory, ch, bf.beams);
    double dev = 0;
    for (int u = 0; u < p.uavs; ++u)
      for (int n = 0; n <= p.slots; ++n)
        dev = std::max(dev, std::abs(out[0].trajectory.uav[u][n].y - line.uav[u][n].y));
    std::printf(
        "r%d: return %.1f FP %.1f vs %.1f (%+.1f%%) status %d maxdev %.0f m  %.1fs (upd %.1f env "
        "%.1f)\n",
        ri, out[0].flight_score, s.sum_rate, base, 100 * (s.sum_rate / base - 1), int(s.status),
        dev, secs, t.update_s, t.env_s);
    mean += std::max(0.0, s.sum_rate / base - 1) / reals;
    std::fflush(stdout);
  }
  std::printf("mean gain (rejections as 0): %+.1f%%\n", 100 * mean);
  return 0;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "learn") return learn(argc, argv);
  const int reals = argc > 1 ? std::atoi(argv[1]) : 2;
  const double crb = argc > 2 ? std::atof(argv[2]) : 5e-6;
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 2026;
  model::ScenarioParams p;
  p.crb_threshold = crb;
  p.algorithm.bf_comm_step = model::CommStep::closed_form;
  for (int ri = 0; ri < reals; ++ri) {
    const scenario::Realization r = scenario::make_realization(p, seed, ri);
    const auto [base, beams] = bfwot(p, r);
    std::printf("realization %d: bfwot %.2f\n", ri, base);
    trajectory::UavEnvironment fixed_env(p, r.nodes, r.slots, beams);
    trajectory::UavEnvironment mrt_env(p, r.nodes, r.slots, {}, readapted());
    for (double frac : {0.0, 0.3, 0.5, 0.7, 0.85, 1.0}) {
      std::vector<model::Vec3> goal(p.uavs);
      for (int u = 0; u < p.uavs; ++u) {
        const auto& c = p.cluster_centres[u];
        goal[u] = {c.x, p.start.y + frac * (c.y - p.start.y), p.altitude_min};
      }
      const Flight a = fly(fixed_env, goal);
      const Flight b = fly(mrt_env, goal);
      const auto ch = algorithms::trajectory_channels(p, r, a.path);
      const auto bf = beamforming::optimize_beams(p, r.nodes, a.path, ch);
      const auto s = algorithms::score_solution(p, r, a.path, ch, bf.beams);
      double emax = 0;
      for (double e : s.energy_per_uav) emax = std::max(emax, e);
      std::printf(
          "  frac %.2f: FP %.2f (%+.1f%%) status %d max energy %.0f J | held-beam return %.2f | "
          "re-adapted return %.2f [violations: crb %d energy %d speed %d separation %d; "
          "correction %.1f]\n",
          frac, s.sum_rate, 100 * (s.sum_rate / base - 1), int(s.status), emax, a.ret, b.ret, b.crb,
          b.energy, b.speed, b.sep, b.corr);
    }
  }
}
