// The cost of one job of each algorithm of a job file, on one thread, and
// where it goes: the job file is read as `isac run` reads it and every job
// runs the registered algorithm itself (sca, proposed and a2c through
// run_sca / run_learned_bcd, which record the same descent with its trace).
//
//   build/bench_cost JOB.toml [--first R] [--jobs N]
//
// Per point and algorithm, over realizations R..R+N-1 (default: the job
// file's all): CPU seconds per job (this thread's clock), the split into
// beamforming, the trajectory step's named phases (DDPG "updates" and
// "environment", sca's "merit" and "projection"; "other step" is the rest of
// the step: tracking the beams, building the environment, A2C) and scoring,
// BCD rounds, the mean sum rate with the gain over `bfwot` when the job
// file has it, and the sweep cost model's expected seconds for the point
// (catalog::expected_cost, what `isac validate` and the ETA use) with the
// measured CPU over it. Compare two settings by two job files in the same run:
// docs/performance.md.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/algorithms/learned_bcd.hpp"
#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/sca.hpp"
#include "engine/catalog/algorithm_catalog.hpp"
#include "experiments/bench/job_range.hpp"

using namespace isac;

namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Totals {
  int jobs = 0;
  double cpu = 0, beams = 0, updates = 0, env = 0, merit = 0, projection = 0, other = 0, score = 0,
         rounds = 0, rate = 0, gain = 0;
};

// One job; the descent's trace where the algorithm has one.
algorithms::JobResult run_traced(const std::string& name, const model::ScenarioParams& p,
                                 const scenario::Realization& r, algorithms::BcdTrace& trace) {
  trace.rounds.clear();
  if (name == "sca") return algorithms::run_sca(p, r, &trace);
  if (name == "proposed")
    return algorithms::run_learned_bcd(p, r, algorithms::TrajectoryLearner::ddpg, &trace);
  if (name == "a2c")
    return algorithms::run_learned_bcd(p, r, algorithms::TrajectoryLearner::a2c, &trace);
  return algorithms::run_algorithm(name, p, r);
}

}  // namespace

int main(int argc, char** argv) {
  const bench::JobRange range = bench::read_job_range(argc, argv, "bench_cost");
  const params::SweepPlan& plan = range.plan;
  const int first = range.first, jobs = range.jobs;
  std::printf("%s: seed %llu, realizations %d..%d, one thread; seconds of CPU per job\n", argv[1],
              static_cast<unsigned long long>(plan.seed), first, first + jobs - 1);
  // The whole job file's CPU against the cost model's, per algorithm.
  std::map<std::string, std::pair<double, double>> sweep_cpu_model;
  for (std::size_t pt = 0; pt < plan.points.size(); ++pt) {
    const model::ScenarioParams& p = plan.points[pt].params;
    std::printf("\npoint %zu", pt);
    const nlohmann::json point = nlohmann::json::parse(plan.points[pt].json);
    for (const std::string& key : plan.swept_keys)
      if (point.contains(key)) std::printf(" %s = %s", key.c_str(), point[key].dump().c_str());
    std::printf("\n");
    std::printf("%-9s %7s %7s %7s %7s %7s %7s %7s %7s %6s %9s %8s %7s %6s\n", "algorithm", "cpu",
                "beams", "updates", "env", "merit", "project", "other", "score", "rounds", "rate",
                "gain %", "model", "cpu/m");
    std::map<int, double> bfwot_rate;  // by realization
    // bfwot first, so that every other algorithm's gain over it is known.
    std::vector<std::string> order = plan.algorithms;
    std::stable_partition(order.begin(), order.end(),
                          [](const std::string& a) { return a == "bfwot"; });
    for (const std::string& name : order) {
      Totals t;
      algorithms::BcdTrace trace;
      for (int k = first; k < first + jobs; ++k) {
        const scenario::Realization r = scenario::make_realization(p, plan.seed, k);
        const double c0 = thread_cpu_seconds();
        const algorithms::JobResult res = run_traced(name, p, r, trace);
        const double cpu = thread_cpu_seconds() - c0;
        ++t.jobs;
        t.cpu += cpu;
        t.rate += res.sum_rate;
        if (name == "bfwot") bfwot_rate[k] = res.sum_rate;
        if (bfwot_rate.count(k)) t.gain += res.sum_rate / bfwot_rate[k] - 1;
        if (trace.rounds.empty()) continue;
        using R = algorithms::RoundTrace;
        const double updates = trace.phase_seconds("updates"),
                     env = trace.phase_seconds("environment"), merit = trace.phase_seconds("merit"),
                     projection = trace.phase_seconds("projection");
        t.beams += trace.seconds(&R::beamforming_s);
        t.score += trace.seconds(&R::scoring_s);
        t.updates += updates;
        t.env += env;
        t.merit += merit;
        t.projection += projection;
        t.other += trace.seconds(&R::trajectory_s) - updates - env - merit - projection;
        t.rounds += static_cast<double>(trace.rounds.size()) - 1;
      }
      const double n = t.jobs;
      if (name == "bfwot") t.beams = t.cpu;  // its job is one beamforming and its scoring
      std::printf("%-9s %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %6.2f %9.2f", name.c_str(),
                  t.cpu / n, t.beams / n, t.updates / n, t.env / n, t.merit / n, t.projection / n,
                  t.other / n, t.score / n, t.rounds / n, t.rate / n);
      if (!bfwot_rate.empty() && name != "bfwot")
        std::printf(" %+8.2f", 100 * t.gain / n);
      else
        std::printf(" %8s", "");
      const double model = catalog::expected_cost(name, p);
      std::printf(" %7.3f %6.2f\n", model, t.cpu / n / model);
      sweep_cpu_model[name].first += t.cpu;
      sweep_cpu_model[name].second += n * model;
      std::fflush(stdout);
    }
  }
  std::printf("\nall points: CPU seconds against the cost model's\n%-9s %9s %9s %6s\n", "algorithm",
              "cpu", "model", "cpu/m");
  double cpu = 0, model = 0;
  for (const std::string& name : plan.algorithms) {
    const auto [c, m] = sweep_cpu_model[name];
    std::printf("%-9s %9.2f %9.2f %6.2f\n", name.c_str(), c, m, c / m);
    cpu += c;
    model += m;
  }
  std::printf("%-9s %9.2f %9.2f %6.2f\n", "all", cpu, model, cpu / model);
  return 0;
}
