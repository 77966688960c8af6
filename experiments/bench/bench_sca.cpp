// Cost and gain of `sca` (BCD: FP beamforming + the SCA trajectory step,
// docs/model.md §6.7), one job at a time on one thread, with the job file's
// settings (its first point).
//
//   build/bench_sca JOB.toml [--first R] [--jobs N] [--rounds]
//
// Per job: wall seconds in beamforming (optimize_beams), in the trajectory
// step (merit, gradients and linearizations / conic subproblems) and in
// scoring; the job's CPU seconds (what the job costs whatever else the
// machine runs); the peer, a `bfwot` job of the same realization in the same
// run (wall seconds) and the ratio of the two wall times; BCD rounds; the
// objective gain over the BFWOT start (history[0] of the BCD, the `bfwot`
// job's objective); status and energy. --rounds prints every round's merit.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/sca.hpp"
#include "experiments/bench/job_range.hpp"

using namespace isac;

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  bool print_rounds = false;
  const bench::JobRange range =
      bench::read_job_range(argc, argv, "bench_sca", [&](const std::string& option, const auto&) {
        if (option != "--rounds") return false;
        print_rounds = true;
        return true;
      });
  const model::ScenarioParams& p = range.plan.points.front().params;
  std::printf("sca, %s: seed %llu, realizations %d..%d, crb_threshold %g, %s comm step\n", argv[1],
              static_cast<unsigned long long>(range.plan.seed), range.first,
              range.first + range.jobs - 1, p.crb_threshold,
              p.algorithm.bf_comm_step == model::CommStep::conic ? "conic" : "closed-form");
  std::printf("%4s %8s %8s %8s %8s %8s %8s %8s %6s %7s %9s %9s %8s %10s %s\n", "real", "total",
              "beams", "merit", "subprob", "score", "cpu", "bfwot s", "ratio", "rounds", "bfwot",
              "sca", "gain %", "energy kJ", "status");
  double total = 0, beams = 0, merit = 0, sub = 0, score = 0, cpu = 0, peer = 0, gain = 0;
  for (int r = range.first; r < range.first + range.jobs; ++r) {
    const scenario::Realization real = scenario::make_realization(p, range.plan.seed, r);
    const auto p0 = Clock::now();
    algorithms::run_algorithm("bfwot", p, real);
    const double peer_wall = std::chrono::duration<double>(Clock::now() - p0).count();
    algorithms::BcdTrace t;
    std::vector<algorithms::ScaRound> rounds;
    const std::clock_t cpu0 = std::clock();
    const auto c0 = Clock::now();
    const algorithms::JobResult res = algorithms::run_sca(p, real, &t, &rounds);
    const double round_beams = t.seconds(&algorithms::RoundTrace::beamforming_s);
    const double round_score = t.seconds(&algorithms::RoundTrace::scoring_s);
    const double wall = std::chrono::duration<double>(Clock::now() - c0).count();
    const double job_cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    double energy = 0;
    for (double e : res.energy_per_uav) energy = std::max(energy, e);
    const double g = (res.sum_rate - res.history.front()) / res.history.front();
    std::printf(
        "%4d %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %6.1f %7zu %9.2f %9.2f %8.2f %10.2f %s\n", r,
        wall, round_beams, t.phase_seconds("merit"), t.phase_seconds("projection"), round_score,
        job_cpu, peer_wall, wall / peer_wall, res.history.size() - 1, res.history.front(),
        res.sum_rate, 100 * g, energy / 1e3, algorithms::to_string(res.status));
    if (print_rounds)
      for (std::size_t k = 0; k < rounds.size(); ++k) {
        const algorithms::ScaRound& round = rounds[k];
        const double objective = k + 1 < res.history.size() ? res.history[k + 1] : res.sum_rate;
        if (round.detour) {
          std::printf("     round %zu: detour, fractions", k + 1);
          for (double f : round.detour_fractions) std::printf(" %.2f", f);
        } else {
          std::printf("     round %zu: merit %.2f -> %.2f (%d subproblems, %d kept)", k + 1,
                      round.merit_start, round.merit_end, round.subproblems, round.kept);
        }
        std::printf(", %d FP iterations, objective kept %.2f\n", t.rounds[k + 1].fp_iterations,
                    objective);
      }
    total += wall;
    beams += round_beams;
    merit += t.phase_seconds("merit");
    sub += t.phase_seconds("projection");
    score += round_score;
    cpu += job_cpu;
    peer += peer_wall;
    gain += g;
  }
  const double n = range.jobs;
  std::printf("mean %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %6.1f %7s %9s %9s %8.2f\n", total / n,
              beams / n, merit / n, sub / n, score / n, cpu / n, peer / n, total / peer, "", "", "",
              100 * gain / n);
  return 0;
}
