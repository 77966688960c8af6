// Cost and gain of `sca` (BCD: FP beamforming + the SCA trajectory step,
// docs/model.md §6) at the defaults, one job at a time on one thread.
//
//   build/bench_sca [--jobs N] [--seed S] [--first R] [--crb G] [--closed-form] [--rounds]
//                   [--bcd K] [--bcdtol T] [--bftol T]
//
// --bcd, --bcdtol and --bftol set bcd_max_iterations, bcd_tolerance and
// bf_tolerance (the job-file keys) for measuring their effect.
// Per job: wall seconds in beamforming (optimize_beams), in the trajectory
// step (merit, gradients and linearizations / conic subproblems) and in
// scoring; the job's CPU seconds (what the job costs whatever else the
// machine runs); the peer, a `bfwot` job of the same realization in the same
// run (wall seconds) and the ratio of the two wall times; BCD rounds; the
// objective gain over the BFWOT start (history[0] of the BCD, the `bfwot`
// job's objective); status and energy. --rounds prints every round's merit.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/sca.hpp"

using namespace isac;

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  int jobs = 4, first = 0;
  unsigned long seed = 2026;
  bool rounds = false;
  model::ScenarioParams p;
};

Options parse(int argc, char** argv) {
  Options o;
  o.p.crb_threshold = 5e-6;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&] {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_sca: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::string(argv[++i]);
    };
    if (a == "--jobs")
      o.jobs = std::stoi(next());
    else if (a == "--first")
      o.first = std::stoi(next());
    else if (a == "--seed")
      o.seed = std::stoul(next());
    else if (a == "--crb")
      o.p.crb_threshold = std::stod(next());
    else if (a == "--closed-form")
      o.p.algorithm.bf_comm_step = model::CommStep::closed_form;
    else if (a == "--bcd")
      o.p.algorithm.bcd_max_iterations = std::stoi(next());
    else if (a == "--bcdtol")
      o.p.algorithm.bcd_tolerance = std::stod(next());
    else if (a == "--bftol")
      o.p.algorithm.bf_tolerance = std::stod(next());
    else if (a == "--rounds")
      o.rounds = true;
    else {
      std::fprintf(stderr, "bench_sca: unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  if (o.jobs <= 0) {
    std::fprintf(stderr, "bench_sca: --jobs must be positive\n");
    std::exit(2);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::printf("sca, seed %lu, realizations %d..%d, crb_threshold %g, %s comm step\n", o.seed,
              o.first, o.first + o.jobs - 1, o.p.crb_threshold,
              o.p.algorithm.bf_comm_step == model::CommStep::conic ? "conic" : "closed-form");
  std::printf("%4s %8s %8s %8s %8s %8s %8s %8s %6s %7s %9s %9s %8s %10s %s\n", "real", "total",
              "beams", "merit", "subprob", "score", "cpu", "bfwot s", "ratio", "rounds", "bfwot",
              "sca", "gain %", "energy kJ", "status");
  double total = 0, beams = 0, merit = 0, sub = 0, score = 0, cpu = 0, peer = 0, gain = 0;
  for (int r = o.first; r < o.first + o.jobs; ++r) {
    const scenario::Realization real = scenario::make_realization(o.p, o.seed, r);
    const auto p0 = Clock::now();
    algorithms::run_algorithm("bfwot", o.p, real);
    const double peer_wall = std::chrono::duration<double>(Clock::now() - p0).count();
    algorithms::BcdTrace t;
    std::vector<algorithms::ScaRound> rounds;
    const std::clock_t cpu0 = std::clock();
    const auto c0 = Clock::now();
    const algorithms::JobResult res = algorithms::run_sca(o.p, real, &t, &rounds);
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
    if (o.rounds)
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
  const double n = o.jobs;
  std::printf("mean %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %6.1f %7s %9s %9s %8.2f\n", total / n,
              beams / n, merit / n, sub / n, score / n, cpu / n, peer / n, total / peer, "", "", "",
              100 * gain / n);
  return 0;
}
