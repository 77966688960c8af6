// Throughput of the `proposed` algorithm (BCD: FP beamforming + DDPG
// trajectory step) in a sweep, with the job file's settings (its first
// point). The cost of one job and its phases: bench_cost.
//
//   build/bench_proposed JOB.toml [--jobs N] [--out DIR] [--skip-sweep] [--skip-batch]
//
// 1. The sweep: realizations 0..N-1 of `proposed` (N: --jobs, by default
//    the job file's realizations) through the scheduler into an HDF5 file
//    in DIR (default /tmp) on 1 and 2 threads: jobs per hour, and the
//    writer's share.
// 2. Batching across jobs: the trajectory steps of realizations 0 and 1 as
//    two single-agent learners on two threads, against one lock-step
//    learner of two agents on two threads.
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/algorithms/fixed.hpp"
#include "engine/algorithms/solution_metrics.hpp"
#include "engine/io/results_file.hpp"
#include "engine/sweep/scheduler.hpp"
#include "engine/trajectory/learned/trajectory_learner.hpp"
#include "engine/trajectory/learned/uav_env.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "experiments/bench/job_range.hpp"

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
  params::SweepPlan plan;  // the first point's `proposed` jobs, realizations 0..jobs-1
  std::string dir = "/tmp";
  bool sweep = true, batch = true;
  const model::ScenarioParams& p() const { return plan.points.front().params; }
};

Options parse(int argc, char** argv) {
  Options o;
  const bench::JobRange range = bench::read_job_range(
      argc, argv, "bench_proposed", [&](const std::string& option, const auto& value) {
        if (option == "--out")
          o.dir = value();
        else if (option == "--skip-sweep")
          o.sweep = false;
        else if (option == "--skip-batch")
          o.batch = false;
        else
          return false;
        return true;
      });
  o.plan = range.plan;
  o.plan.points.resize(1);
  o.plan.algorithms = {"proposed"};
  o.plan.realizations = range.first + range.jobs;
  return o;
}

void sweep_throughput(const Options& o) {
  const params::SweepPlan& plan = o.plan;
  std::printf("\n1. sweep of %d proposed jobs through the scheduler into HDF5\n",
              plan.realizations);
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
  std::printf("\n2. trajectory step of two jobs (DDPG, wall seconds)\n");
  std::vector<scenario::Realization> real;
  std::vector<trajectory::UavEnvironment> envs;
  const model::Trajectory line = trajectory::straight_line(o.p());
  for (int r = 0; r < 2; ++r) {
    real.push_back(scenario::make_realization(o.p(), o.plan.seed, r));
    const auto ch = algorithms::trajectory_channels(o.p(), real[r], line);
    envs.emplace_back(o.p(), real[r].nodes, real[r].slots,
                      algorithms::fixed_slot_beams(o.p(), real[r], ch));
  }
  const trajectory::LearnerSettings s = trajectory::learner_settings(o.p());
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
  const model::ScenarioParams& p = o.p();
  const auto& a = p.algorithm;
  std::printf(
      "proposed: U=%d, N=%d, rl_episodes=%d, rl_hidden=%d, bcd_max_iterations=%d, "
      "bf_max_iterations=%d (%s), replay %d, batch %d\n",
      p.uavs, p.slots, a.rl_episodes, a.rl_hidden, a.bcd_max_iterations, a.bf_max_iterations,
      a.bf_comm_step == model::CommStep::conic ? "conic" : "closed form", p.replay_size,
      p.batch_size);
  if (o.sweep) sweep_throughput(o);
  if (o.batch) batching(o);
  return 0;
}
