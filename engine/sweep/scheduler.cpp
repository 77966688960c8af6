#include "engine/sweep/scheduler.hpp"

#include <omp.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "engine/algorithms/registry.hpp"
#include "engine/scenario/realization.hpp"
#include "engine/sweep/job_costs.hpp"

namespace isac::sweep {

algorithms::JobResult run_job(const SweepPlan& plan, std::size_t index) {
  const JobSpec j = plan.job(index);
  const model::ScenarioParams& p = plan.points[j.point].params;
  const auto start = std::chrono::steady_clock::now();
  const scenario::Realization r = scenario::make_realization(p, plan.seed, j.realization);
  algorithms::JobResult out = algorithms::run_algorithm(plan.algorithms[j.algorithm], p, r);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

namespace {

// The hand-over between the worker threads and the one writer thread. Bounded,
// so that a slow disk makes workers wait instead of growing memory.
class CompletionQueue {
 public:
  explicit CompletionQueue(std::size_t capacity) : capacity_(capacity) {}

  void push(CompletedJob job) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return items_.size() < capacity_ || closed_; });
    if (closed_) return;
    items_.push_back(std::move(job));
    if (items_.size() >= batch_hint_) ready_.notify_one();
  }

  // Waits until `batch` items are there, `timeout` passes, or the queue is
  // finished; moves out what there is. Returns false once finished and empty.
  bool pop_batch(std::vector<CompletedJob>& out, std::size_t batch,
                 std::chrono::duration<double> timeout) {
    std::unique_lock lock(mutex_);
    batch_hint_ = batch;
    ready_.wait_for(lock, timeout, [&] { return items_.size() >= batch || finished_ || closed_; });
    out.clear();
    while (!items_.empty() && out.size() < batch) {
      out.push_back(std::move(items_.front()));
      items_.pop_front();
    }
    space_.notify_all();
    return !(out.empty() && (finished_ || closed_));
  }

  void finish() {
    std::lock_guard lock(mutex_);
    finished_ = true;
    ready_.notify_all();
  }

  // The writer failed: let blocked workers go.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    space_.notify_all();
    ready_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<CompletedJob> items_;
  std::size_t capacity_;
  std::size_t batch_hint_ = 1;
  bool finished_ = false;
  bool closed_ = false;
};

}  // namespace

SweepStats run_sweep(const SweepPlan& plan, const std::vector<bool>& done, ResultSink& sink,
                     const SchedulerOptions& options, ProgressMeter* progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::size_t> pending;
  const std::size_t total = plan.job_count();
  for (std::size_t i = 0; i < total; ++i)
    if (done.empty() || !done[i]) pending.push_back(i);

  SweepStats stats;
  stats.skipped = total - pending.size();
  const JobCosts costs(plan);
  if (progress) {
    double work = 0;
    for (const std::size_t i : pending) work += costs.of(i);
    progress->expect_work(work);
  }
  CompletionQueue queue(4 * options.batch_size);
  std::atomic<bool> failed{false};
  std::exception_ptr worker_error, writer_error;
  std::mutex error_mutex;
  const auto should_stop = [&] {
    return failed.load(std::memory_order_relaxed) ||
           (options.stop && options.stop->load(std::memory_order_relaxed));
  };

  std::thread writer([&] {
    std::vector<CompletedJob> batch;
    const std::chrono::duration<double> interval(options.flush_interval_s);
    try {
      while (queue.pop_batch(batch, options.batch_size, interval)) {
        if (batch.empty()) continue;
        sink.write(batch);
        stats.completed += batch.size();
        if (progress) {
          double work = 0;
          for (const CompletedJob& c : batch) work += costs.of(c.first);
          progress->advance(batch.size(), work);
        }
      }
    } catch (...) {
      writer_error = std::current_exception();
      failed = true;
      queue.close();
    }
  });

  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const auto count = static_cast<std::ptrdiff_t>(pending.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    if (should_stop()) continue;
    try {
      queue.push({pending[k], run_job(plan, pending[k])});
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!worker_error) worker_error = std::current_exception();
      failed = true;
    }
  }
  queue.finish();
  writer.join();
  if (progress) progress->finish();

  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.interrupted = stats.completed < pending.size();
  if (writer_error) std::rethrow_exception(writer_error);
  if (worker_error) std::rethrow_exception(worker_error);
  return stats;
}

}  // namespace isac::sweep
