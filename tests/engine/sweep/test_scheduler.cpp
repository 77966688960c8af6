#include <catch2/catch.hpp>
#include <cstring>
#include <map>
#include <stdexcept>

#include "engine/sweep/progress.hpp"
#include "engine/sweep/scheduler.hpp"

using namespace isac;

namespace {

params::SweepPlan small_plan() {
  params::SweepPlan plan;
  plan.seed = 9;
  plan.realizations = 6;
  plan.algorithms = {"fixed"};
  plan.swept_keys = {"crb_threshold"};
  for (double gamma : {5e-7, 1e-6, 1e-5}) {
    params::ParameterPoint pt;
    pt.params.slots = 10;
    pt.params.horizon = 10;
    pt.params.start = {0, 250, 150};
    pt.params.end = {100, 250, 150};
    pt.params.crb_threshold = gamma;
    pt.swept_values = {std::to_string(gamma)};
    plan.points.push_back(pt);
  }
  return plan;
}

struct MemorySink : sweep::ResultSink {
  std::map<std::size_t, algorithms::JobResult> rows;
  std::size_t batches = 0;
  void write(std::span<const sweep::CompletedJob> batch) override {
    ++batches;
    for (const auto& [index, result] : batch) {
      REQUIRE(rows.count(index) == 0);
      rows[index] = result;
    }
  }
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void require_identical(const algorithms::JobResult& a, const algorithms::JobResult& b) {
  CHECK(std::memcmp(&a.sum_rate, &b.sum_rate, sizeof(double)) == 0);
  CHECK(a.crb_satisfaction == b.crb_satisfaction);
  CHECK(a.status == b.status);
  CHECK(same_bits(a.trajectory, b.trajectory));
  CHECK(same_bits(a.slot_rates, b.slot_rates));
  CHECK(same_bits(a.slot_crbs, b.slot_crbs));
  CHECK(same_bits(a.energy_per_uav, b.energy_per_uav));
  CHECK(same_bits(a.history, b.history));
}

// Runs every job of the plan on 1 thread into `one` and on 2 into `two`
// (opt.threads is set here; opt is left on 2).
void run_on_one_and_two_threads(const params::SweepPlan& plan, sweep::SchedulerOptions& opt,
                                MemorySink& one, MemorySink& two) {
  opt.threads = 1;
  sweep::run_sweep(plan, {}, one, opt, nullptr);
  opt.threads = 2;
  sweep::run_sweep(plan, {}, two, opt, nullptr);
  REQUIRE(one.rows.size() == plan.job_count());
  REQUIRE(two.rows.size() == plan.job_count());
}

}  // namespace

TEST_CASE("job order is (point, realization, algorithm), algorithm fastest") {
  params::SweepPlan plan = small_plan();
  plan.algorithms = {"fixed", "fixed"};
  REQUIRE(plan.job_count() == 36);
  const params::JobSpec j = plan.job(2 * 12 + 3 * 2 + 1);
  CHECK(j.point == 2);
  CHECK(j.realization == 3);
  CHECK(j.algorithm == 1);
  const params::JobShapes s = plan.shapes(5);
  CHECK(s.uavs == 3);
  CHECK(s.slots == 10);
  CHECK(s.targets == 9);
  CHECK(s.history_capacity == 1);
}

TEST_CASE("results are bit-identical for 1 and 2 threads and for any subset") {
  const params::SweepPlan plan = small_plan();
  MemorySink one, two, part;
  sweep::SchedulerOptions opt;
  opt.batch_size = 4;
  run_on_one_and_two_threads(plan, opt, one, two);
  CHECK(one.batches > 1);

  std::vector<bool> done(plan.job_count(), false);
  for (std::size_t i = 0; i < done.size(); i += 3) done[i] = true;
  const sweep::SweepStats st = sweep::run_sweep(plan, done, part, opt, nullptr);
  CHECK(st.skipped == 6);
  CHECK(part.rows.size() == plan.job_count() - 6);
  for (const auto& [i, r] : one.rows) {
    require_identical(r, two.rows.at(i));
    if (!done[i]) require_identical(r, part.rows.at(i));
  }
  // Common random numbers: the same realization gives the same channel and
  // trajectory under each threshold, so only the beams (and rates) differ.
  CHECK(one.rows.at(0).trajectory == one.rows.at(6).trajectory);
  CHECK(one.rows.at(0).sum_rate != one.rows.at(6).sum_rate);
}

TEST_CASE("learned algorithms give bit-identical results on 1 and 2 threads") {
  // Their agents are seeded from (seed, realization, algorithm, round), so
  // neither the thread nor the order in which jobs run can change a bit.
  params::SweepPlan plan = small_plan();
  plan.realizations = 2;
  plan.algorithms = {"twobf", "proposed", "a2c"};
  plan.points.resize(2);
  for (params::ParameterPoint& pt : plan.points) {
    pt.params.end = {100, 250, 150};
    pt.params.algorithm.rl_episodes = 3;
    pt.params.algorithm.rl_hidden = 16;
    pt.params.algorithm.bcd_max_iterations = 2;
    pt.params.algorithm.bf_max_iterations = 3;
    pt.params.algorithm.bf_comm_step = model::CommStep::closed_form;
  }
  MemorySink one, two;
  sweep::SchedulerOptions opt;
  opt.batch_size = 3;
  run_on_one_and_two_threads(plan, opt, one, two);
  for (const auto& [i, r] : one.rows) {
    INFO("job " << i << ": " << plan.algorithms[plan.job(i).algorithm]);
    require_identical(r, two.rows.at(i));
  }
}

TEST_CASE("a stop request ends the sweep early and keeps what was written") {
  const params::SweepPlan plan = small_plan();
  MemorySink sink;
  std::atomic<bool> stop{true};
  sweep::SchedulerOptions opt;
  opt.stop = &stop;
  const sweep::SweepStats st = sweep::run_sweep(plan, {}, sink, opt, nullptr);
  CHECK(st.interrupted);
  CHECK(sink.rows.empty());
}

TEST_CASE("a failing sink stops the sweep and its error reaches the caller") {
  struct FailingSink : sweep::ResultSink {
    void write(std::span<const sweep::CompletedJob>) override {
      throw std::runtime_error("disk full");
    }
  } sink;
  const params::SweepPlan plan = small_plan();
  sweep::SchedulerOptions opt;
  opt.threads = 2;
  opt.batch_size = 2;
  CHECK_THROWS_WITH(sweep::run_sweep(plan, {}, sink, opt, nullptr), "disk full");
}

TEST_CASE("durations print compactly") {
  CHECK(sweep::format_duration(12.2) == "12s");
  CHECK(sweep::format_duration(185) == "3m05s");
  CHECK(sweep::format_duration(3720) == "1h02m");
}

TEST_CASE("the ETA weighs the jobs left by their expected cost") {
  // 10 jobs: one cheap job done in 5 s; the 9 left are expected to cost 90
  // of the 100 units. Counting jobs would say 45 s; their cost says 4500 s.
  sweep::ProgressMeter weighted("t", 10, 0, nullptr, false);
  weighted.expect_work(100);
  weighted.advance(1, 0.1);
  CHECK(weighted.eta_seconds(5.0) == Approx(99.9 * 5.0 / 0.1));
  sweep::ProgressMeter counted("t", 10, 0, nullptr, false);
  counted.advance(1);
  CHECK(counted.eta_seconds(5.0) == Approx(45.0));
  // A resumed run's earlier jobs count towards done, not towards the rate.
  sweep::ProgressMeter resumed("t", 10, 5, nullptr, false);
  resumed.advance(1);
  CHECK(resumed.eta_seconds(2.0) == Approx(8.0));
}

TEST_CASE("a sweep tells the progress meter the expected cost of its jobs") {
  const params::SweepPlan plan = small_plan();
  MemorySink sink;
  sweep::ProgressMeter progress("t", plan.job_count(), 0, nullptr, false);
  sweep::run_sweep(plan, {}, sink, {}, &progress);
  REQUIRE(progress.done() == plan.job_count());
  // All the expected work is done: nothing is left.
  CHECK(progress.eta_seconds(1.0) == 0.0);
}
