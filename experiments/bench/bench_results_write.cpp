// Write throughput of the results file: jobs per second for a plan of
// default-shape jobs (U = 3, N = 50, K = 9), and the writer's memory, against
// a peer that writes the same bytes to a plain binary file with fwrite + fflush
// per batch. Usage: bench_results_write [jobs=100000] [batch=256] [dir=/tmp]
//   [algorithm=fixed]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "engine/io/results_file.hpp"
#include "engine/params/sweep_plan.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// VmRSS / VmHWM of this process in MiB.
double status_mib(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field + ":", 0) == 0) return std::atof(line.c_str() + field.size() + 1) / 1024;
  }
  return 0;
}

isac::params::SweepPlan make_plan(std::size_t jobs, const std::string& algorithm) {
  isac::params::SweepPlan plan;
  plan.job_file_path = "bench.toml";
  plan.job_file_text = "# bench_results_write\n";
  plan.seed = 1;
  plan.realizations = 100;
  plan.algorithms = {algorithm};
  plan.swept_keys = {"p_max"};
  const std::size_t points = (jobs + 99) / 100;
  for (std::size_t p = 0; p < points; ++p) {
    isac::params::ParameterPoint point;
    point.params.p_max = 0.1 + 0.001 * static_cast<double>(p);
    point.swept_values = {std::to_string(point.params.p_max)};
    point.json = "{\"p_max\": " + point.swept_values[0] + "}";
    plan.points.push_back(point);
  }
  return plan;
}

isac::algorithms::JobResult make_result(const isac::params::JobShapes& s) {
  isac::algorithms::JobResult r;
  r.sum_rate = 123.4;
  r.mean_spectral_efficiency = 2.468;
  r.crb_satisfaction = 0.9;
  r.worst_crb_margin = -0.01;
  r.energy_per_uav.assign(static_cast<std::size_t>(s.uavs), 4.1e4);
  r.trajectory.assign(static_cast<std::size_t>(s.uavs * (s.slots + 1) * 3), 150.0);
  r.slot_rates.assign(static_cast<std::size_t>(s.slots), 2.5);
  r.slot_crbs.assign(static_cast<std::size_t>(s.slots * s.targets), 1e-7);
  r.history.assign(static_cast<std::size_t>(s.history_capacity), -1.0);
  return r;
}

std::size_t payload_bytes(const isac::algorithms::JobResult& r) {
  const std::size_t doubles = 16 + r.energy_per_uav.size() + r.trajectory.size() +
                              r.slot_rates.size() + r.slot_crbs.size() + r.history.size();
  return doubles * sizeof(double);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t jobs = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const std::size_t batch = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 256;
  const std::string dir = argc > 3 ? argv[3] : "/tmp";
  const std::string algorithm = argc > 4 ? argv[4] : "fixed";
  const std::string path = dir + "/bench_results_write.h5";
  const std::string raw_path = dir + "/bench_results_write.bin";

  isac::params::SweepPlan plan = make_plan(jobs, algorithm);
  const std::size_t job_count = plan.job_count();
  const isac::params::JobShapes shapes = plan.shapes(0);
  std::vector<isac::io::JobRecord> records(batch, {0, make_result(shapes)});
  const double rss_before = status_mib("VmRSS");

  // Each timed phase starts with no dirty pages, so none pays for another's
  // writeback.
  sync();
  auto t0 = Clock::now();
  isac::io::ResultsFile file = isac::io::ResultsFile::create(path, plan, "bench", true);
  const double create_s = seconds_since(t0);

  sync();
  t0 = Clock::now();
  for (std::size_t first = 0; first < job_count; first += batch) {
    const std::size_t n = std::min(batch, job_count - first);
    for (std::size_t k = 0; k < n; ++k) {
      records[k].first = first + k;
      records[k].second.sum_rate = static_cast<double>(first + k);
    }
    file.write(std::span(records.data(), n));
  }
  const double write_s = seconds_since(t0);
  t0 = Clock::now();
  file.close();
  const double close_s = seconds_since(t0);
  const double rss_after = status_mib("VmRSS");
  const double rss_peak = status_mib("VmHWM");
  const auto file_bytes = std::filesystem::file_size(path);

  // Peer: the same payload bytes, fwrite + fflush per batch, twice per batch
  // like the data-then-done-flag sequence.
  const std::size_t job_bytes = payload_bytes(records[0].second);
  std::vector<char> buffer(job_bytes * batch, 1);
  std::filesystem::remove(path);
  sync();
  t0 = Clock::now();
  std::FILE* raw = std::fopen(raw_path.c_str(), "wb");
  if (raw == nullptr) return 1;
  for (std::size_t first = 0; first < job_count; first += batch) {
    const std::size_t n = std::min(batch, job_count - first);
    std::fwrite(buffer.data(), job_bytes, n, raw);
    std::fflush(raw);
    std::fwrite(buffer.data(), 1, n, raw);
    std::fflush(raw);
  }
  std::fclose(raw);
  const double raw_s = seconds_since(t0);

  std::printf("jobs %zu (U=%d N=%d K=%d history=%d), batch %zu, %.0f bytes/job\n", job_count,
              shapes.uavs, shapes.slots, shapes.targets, shapes.history_capacity, batch,
              static_cast<double>(job_bytes));
  std::printf("create (full-size, zero-filled): %.3f s, file %.1f MiB\n", create_s,
              static_cast<double>(file_bytes) / (1024.0 * 1024.0));
  std::printf("write: %.3f s = %.0f jobs/s (%.1f MiB/s); close %.3f s\n", write_s,
              static_cast<double>(job_count) / write_s,
              static_cast<double>(job_bytes * job_count) / write_s / (1024.0 * 1024.0), close_s);
  std::printf(
      "peer fwrite+fflush of the same bytes: %.3f s = %.0f jobs/s; HDF5 write / peer time %.2f\n",
      raw_s, static_cast<double>(job_count) / raw_s, write_s / raw_s);
  std::printf("RSS: %.1f MiB before create, %.1f MiB after close, peak %.1f MiB\n", rss_before,
              rss_after, rss_peak);
  std::filesystem::remove(raw_path);
  return 0;
}
