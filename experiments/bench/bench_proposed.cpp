// Throughput of the `proposed` algorithm (BCD: FP beamforming + DDPG
// trajectory step) and the cost of one job of each learned algorithm.
//
//   build/bench_proposed [--jobs N] [--seed S] [--crb G] [--episodes E] [--hidden H]
//                        [--bcd K] [--slots N] [--bf K] [--closed-form] [--out DIR]
//                        [--skip-jobs] [--skip-a2c] [--skip-sweep] [--skip-batch]
//
// 1. Per job, one thread, `--jobs` realizations: seconds of CPU time in
//    beamforming, DDPG updates, environment steps (with the actions that
//    drive them) and scoring, and the objective gain over the BFWOT start
//    (history[0] of the BCD is the BFWOT objective); the same for `a2c`
//    (trajectory step not split) and `twobf` (BFWOT is the BCD's start).
// 2. The sweep: `--jobs` proposed jobs through the scheduler into an HDF5
//    file on 1 and 2 threads (jobs per hour, and the writer's share).
// 3. Batching across jobs: the trajectory steps of two jobs as two
//    single-agent learners on two threads, against one lock-step learner of
//    two agents on two threads.
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "engine/algorithms/fixed.hpp"
#include "engine/algorithms/learned_bcd.hpp"
#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/solution_metrics.hpp"
#include "engine/io/results_file.hpp"
#include "engine/sweep/scheduler.hpp"
#include "engine/trajectory/straight_line.hpp"

using namespace isac;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct TimedSink : sweep::ResultSink {
  explicit TimedSink(io::ResultsFile& f) : file(f) {}
  void write(std::span<const sweep::CompletedJob> batch) override {
    const auto t = Clock::now();
    file.write(batch);
    seconds += since(t);
  }
  io::ResultsFile& file;
  double seconds = 0;
};

struct Options {
  int jobs = 4;
  unsigned long seed = 2026;
  bool a2c = true;
  model::ScenarioParams p;
  std::string dir = "/tmp";
  bool jobs_table = true, sweep = true, batch = true;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&] {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_proposed: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::atoi(argv[++i]);
    };
    if (a == "--jobs")
      o.jobs = next();
    else if (a == "--seed")
      o.seed = static_cast<unsigned long>(next());
    else if (a == "--crb" && i + 1 < argc)
      o.p.crb_threshold = std::atof(argv[++i]);
    else if (a == "--skip-a2c")
      o.a2c = false;
    else if (a == "--episodes")
      o.p.algorithm.rl_episodes = next();
    else if (a == "--hidden")
      o.p.algorithm.rl_hidden = next();
    else if (a == "--bcd")
      o.p.algorithm.bcd_max_iterations = next();
    else if (a == "--slots") {
      o.p.slots = next();
      o.p.horizon = o.p.slots;
    } else if (a == "--out" && i + 1 < argc)
      o.dir = argv[++i];
    else if (a == "--closed-form")
      o.p.algorithm.bf_comm_step = model::CommStep::closed_form;
    else if (a == "--bf")
      o.p.algorithm.bf_max_iterations = next();
    else if (a == "--skip-jobs")
      o.jobs_table = false;
    else if (a == "--skip-sweep")
      o.sweep = false;
    else if (a == "--skip-batch")
      o.batch = false;
    else {
      std::fprintf(stderr, "bench_proposed: unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  if (o.jobs <= 0) {
    std::fprintf(stderr, "bench_proposed: --jobs must be positive\n");
    std::exit(2);
  }
  return o;
}

void per_job(const Options& o) {
  std::printf("\n1. one job at a time, one thread (%d realizations; wall seconds per job)\n",
              o.jobs);
  std::printf("%-9s %8s %8s %8s %8s %8s %8s %10s %8s\n", "algorithm", "total", "beams", "updates",
              "env", "score", "rounds", "gain %", "accepted");
  for (const auto learner :
       {algorithms::TrajectoryLearner::ddpg, algorithms::TrajectoryLearner::a2c}) {
    if (learner == algorithms::TrajectoryLearner::a2c && !o.a2c) continue;
    algorithms::BcdTrace t;
    double beams = 0, updates = 0, env = 0, score = 0, trajectory = 0;
    double total = 0, gain = 0, rounds = 0;
    int improved = 0;
    for (int r = 0; r < o.jobs; ++r) {
      const scenario::Realization real = scenario::make_realization(o.p, o.seed, r);
      const auto c0 = Clock::now();
      const algorithms::JobResult res = algorithms::run_learned_bcd(o.p, real, learner, &t);
      total += since(c0);
      beams += t.seconds(&algorithms::RoundTrace::beamforming_s);
      score += t.seconds(&algorithms::RoundTrace::scoring_s);
      trajectory += t.seconds(&algorithms::RoundTrace::trajectory_s);
      updates += t.phase_seconds("updates");
      env += t.phase_seconds("environment");
      gain += (res.sum_rate - res.history.front()) / res.history.front();
      rounds += static_cast<double>(res.history.size()) - 1;
      improved += res.sum_rate > res.history.front();
    }
    const double n = o.jobs;
    const bool ddpg = learner == algorithms::TrajectoryLearner::ddpg;
    std::printf("%-9s %8.2f %8.2f %8s %8s %8.2f %8.2f %10.3f %5d/%d\n", ddpg ? "proposed" : "a2c",
                total / n, beams / n, ddpg ? std::to_string(updates / n).substr(0, 5).c_str() : "-",
                ddpg ? std::to_string(env / n).substr(0, 5).c_str() : "-", score / n, rounds / n,
                100 * gain / n, improved, o.jobs);
    if (!ddpg)
      std::printf("%-9s trajectory step (A2C, not split): %.2f s per job\n", "", trajectory / n);
  }
  for (const char* name : {"twobf"}) {
    double total = 0, rate = 0;
    for (int r = 0; r < o.jobs; ++r) {
      const scenario::Realization real = scenario::make_realization(o.p, o.seed, r);
      const auto c0 = Clock::now();
      rate += algorithms::run_algorithm(name, o.p, real).sum_rate;
      total += since(c0);
    }
    std::printf("%-9s %8.2f   (mean sum rate %.2f bit/Hz)\n", name, total / o.jobs, rate / o.jobs);
  }
}

void sweep_throughput(const Options& o) {
  params::SweepPlan plan;
  plan.job_file_text = "realizations = " + std::to_string(o.jobs) + "\n";
  plan.seed = 2026;
  plan.realizations = o.jobs;
  plan.algorithms = {"proposed"};
  plan.points.resize(1);
  plan.points[0].params = o.p;
  plan.points[0].json = "{}";
  std::printf("\n2. sweep of %d proposed jobs through the scheduler into HDF5\n", o.jobs);
  std::printf("%8s %10s %10s %10s %12s\n", "threads", "wall s", "CPU s", "jobs/hour", "writer s");
  double rate1 = 0;
  for (int threads : {1, 2}) {
    const std::string path = o.dir + "/bench_proposed_" + std::to_string(threads) + ".h5";
    io::ResultsFile file = io::ResultsFile::create(path, plan, "bench", true);
    TimedSink sink(file);
    sweep::SchedulerOptions opt;
    opt.threads = threads;
    const double c0 = cpu_seconds();
    const auto st = sweep::run_sweep(plan, {}, sink, opt, nullptr);
    const double cpu = cpu_seconds() - c0;
    file.close();
    std::filesystem::remove(path);
    const double rate = 3600.0 * st.completed / st.seconds;
    if (threads == 1) rate1 = rate;
    std::printf("%8d %10.1f %10.1f %10.0f %12.4f   (x%.2f of 1 thread)\n", threads, st.seconds, cpu,
                rate, sink.seconds, rate / rate1);
  }
}

void batching(const Options& o) {
  std::printf("\n3. trajectory step of two jobs (DDPG, wall seconds)\n");
  std::vector<scenario::Realization> real;
  std::vector<trajectory::UavEnvironment> envs;
  const model::Trajectory line = trajectory::straight_line(o.p);
  for (int r = 0; r < 2; ++r) {
    real.push_back(scenario::make_realization(o.p, o.seed, r));
    const auto ch = algorithms::trajectory_channels(o.p, real[r], line);
    envs.emplace_back(o.p, real[r].nodes, real[r].slots,
                      algorithms::fixed_slot_beams(o.p, real[r], ch));
  }
  const trajectory::LearnerSettings s = trajectory::learner_settings(o.p);
  const trajectory::TrajectoryTask tasks[] = {{&envs[0], 1, &line}, {&envs[1], 2, &line}};
  auto t = Clock::now();
#pragma omp parallel for num_threads(2) schedule(static)
  for (int b = 0; b < 2; ++b) trajectory::learn_trajectories_ddpg({&tasks[b], 1}, s, 1);
  const double separate = since(t);
  t = Clock::now();
  trajectory::learn_trajectories_ddpg(tasks, s, 2);
  const double batched = since(t);
  t = Clock::now();
  trajectory::learn_trajectories_ddpg(tasks, s, 1);
  const double batched1 = since(t);
  std::printf("two single-agent learners, one per thread:   %.2f s\n", separate);
  std::printf("one lock-step learner of two agents, 2 thr.: %.2f s\n", batched);
  std::printf("one lock-step learner of two agents, 1 thr.: %.2f s\n", batched1);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const auto& a = o.p.algorithm;
  std::printf(
      "proposed: U=%d, N=%d, rl_episodes=%d, rl_hidden=%d, bcd_max_iterations=%d, "
      "bf_max_iterations=%d (%s), replay %d, batch %d\n",
      o.p.uavs, o.p.slots, a.rl_episodes, a.rl_hidden, a.bcd_max_iterations, a.bf_max_iterations,
      a.bf_comm_step == model::CommStep::conic ? "conic" : "closed form", o.p.replay_size,
      o.p.batch_size);
  if (o.jobs_table) per_job(o);
  if (o.sweep) sweep_throughput(o);
  if (o.batch) batching(o);
  return 0;
}
