#include "engine/run/run_job_file.hpp"

#include <omp.h>

#include <filesystem>
#include <stdexcept>
#include <streambuf>
#include <vector>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/io/results_file.hpp"
#include "engine/run/precision_run.hpp"
#include "engine/run/shard_run.hpp"
#include "engine/sweep/job_file.hpp"

namespace isac::run {

namespace {

class FileSink : public sweep::ResultSink {
 public:
  explicit FileSink(io::ResultsFile& file) : file_(file) {}
  void write(std::span<const sweep::CompletedJob> batch) override { file_.write(batch); }

 private:
  io::ResultsFile& file_;
};

// Where messages go when the caller wants none.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c; }
};

params::SweepPlan load_plan(const RunRequest& r) {
  const std::vector<std::string> names = catalog::algorithm_names();
  return r.job_text ? sweep::parse_job_file(*r.job_text, r.job_file, names)
                    : sweep::load_job_file(r.job_file, names);
}

}  // namespace

RunReport run_job_file(const RunRequest& r, const RunHooks& hooks) {
  NullBuffer discard;
  std::ostream nowhere(&discard);
  std::ostream& out = hooks.messages ? *hooks.messages : nowhere;

  if (r.resume && r.force)
    throw std::invalid_argument("--resume and --force contradict each other: pick one");
  // Given but empty (`--shard ""`) is refused by the parser, not taken as none.
  const std::optional<sweep::ShardSpec> shard =
      r.shard ? std::optional(sweep::parse_shard_spec(*r.shard, "--shard")) : std::nullopt;
  const params::SweepPlan plan = load_plan(r);
  io::FileOrigin origin;
  if (shard) origin.shard = shard_range(plan, shard);
  const bool existed = r.resume && std::filesystem::exists(r.output);
  io::ResultsFile file =
      r.resume ? io::ResultsFile::resume_or_create(r.output, plan, ISAC_VERSION, origin)
               : io::ResultsFile::create(r.output, plan, ISAC_VERSION, r.force, origin);
  // After resume() has checked the job file: a file of another sweep is
  // refused for that first, whichever build wrote it.
  const io::ShardRange range =
      existed ? check_resumable(file, plan, shard, r.strict, out) : shard_range(plan, shard);
  const std::vector<bool> skip = jobs_to_skip(file.done(), range);
  RunReport report;
  report.already = done_within(file.done(), range);
  report.owned = range.size();
  const int threads = r.threads > 0 ? r.threads : omp_get_max_threads();
  std::optional<io::RunLog> record = begin_run_record(file, threads, range);

  sweep::ProgressMeter progress("isac run", range.size(), report.already, r.quiet ? nullptr : &out,
                                hooks.interactive);
  FileSink sink(file);
  sweep::SchedulerOptions options;
  options.threads = r.threads;
  options.stop = hooks.stop;
  report.stats = plan.precision.active() ? run_to_precision(plan, file, sink, options, &progress)
                                         : sweep::run_sweep(plan, skip, sink, options, &progress);
  if (record) record->end(report.stats.completed);
  const std::size_t done_now = file.done_count();
  file.close();

  const std::string what = range.describe(plan.job_count());
  const std::size_t completed = report.stats.completed;
  if (report.stats.interrupted) {
    out << "isac run: interrupted after " << completed << " new jobs; "
        << report.already + completed << "/" << range.size() << " of " << what << " are in "
        << r.output << "; continue with: isac run " << r.job_file << " -o " << r.output
        << " --resume\n";
  } else if (!r.quiet && plan.precision.active()) {
    out << "isac run: every point has settled its realizations: " << done_now << " of at most "
        << range.size() << " jobs in " << r.output << " (" << completed << " run now, "
        << report.already << " already done)\n";
  } else if (!r.quiet) {
    out << "isac run: " << what << " in " << r.output << " (" << completed << " run now, "
        << report.already << " already done)\n";
  }
  return report;
}

}  // namespace isac::run
