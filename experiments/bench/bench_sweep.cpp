// Sweep throughput of the `fixed` algorithm at the defaults (N = 50):
// jobs/s on 1 and 2 threads, with results discarded (compute only) and with
// results streamed into an HDF5 file, and the peak resident memory.
//
//   build/bench_sweep [--jobs N] [--out DIR]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "engine/io/results_file.hpp"
#include "engine/sweep/scheduler.hpp"

using namespace isac;

namespace {

struct NullSink : sweep::ResultSink {
  void write(std::span<const sweep::CompletedJob>) override {}
};

struct FileSink : sweep::ResultSink {
  explicit FileSink(io::ResultsFile& f) : file(f) {}
  void write(std::span<const sweep::CompletedJob> batch) override { file.write(batch); }
  io::ResultsFile& file;
};

params::SweepPlan plan_of(std::size_t jobs) {
  params::SweepPlan plan;
  plan.job_file_text = "realizations = " + std::to_string(jobs) + "\n";
  plan.seed = 1;
  plan.realizations = static_cast<int>(jobs);
  plan.algorithms = {"fixed"};
  plan.points.resize(1);
  plan.points[0].json = "{}";
  return plan;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t jobs = 20000;
  std::string dir = "/tmp";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--jobs")) jobs = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--out")) dir = argv[i + 1];
  }
  const params::SweepPlan plan = plan_of(jobs);
  std::printf("fixed algorithm, defaults (U=3, M=3, V=(3,4,5), K=(2,3,4), N=50), %zu jobs\n", jobs);
  std::printf("%-28s %8s %10s %12s\n", "mode", "threads", "jobs/s", "peak RSS MB");
  double compute1 = 0;
  for (int threads : {1, 2}) {
    NullSink sink;
    sweep::SchedulerOptions opt;
    opt.threads = threads;
    const auto st = sweep::run_sweep(plan, {}, sink, opt, nullptr);
    const double rate = st.completed / st.seconds;
    if (threads == 1) compute1 = rate;
    std::printf("%-28s %8d %10.0f %12.1f   (x%.2f of 1 thread)\n", "compute only", threads, rate,
                peak_rss_mb(), rate / compute1);
  }
  for (int threads : {1, 2}) {
    const std::string path = dir + "/bench_sweep_" + std::to_string(threads) + ".h5";
    io::ResultsFile file = io::ResultsFile::create(path, plan, "bench", true);
    FileSink sink(file);
    sweep::SchedulerOptions opt;
    opt.threads = threads;
    const auto st = sweep::run_sweep(plan, {}, sink, opt, nullptr);
    file.close();
    const double rate = st.completed / st.seconds;
    std::printf("%-28s %8d %10.0f %12.1f   (x%.2f of compute-only 1 thread)\n",
                "compute + HDF5 writer", threads, rate, peak_rss_mb(), rate / compute1);
    std::filesystem::remove(path);
  }
  return 0;
}
