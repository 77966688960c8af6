#include "engine/sweep/shard_split.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/sweep/job_costs.hpp"

namespace isac::sweep {

namespace {

bool parse_int(const std::string& text, int& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return !text.empty() && ec == std::errc() && ptr == end;
}

std::string seconds_text(double s) {
  char text[32];
  if (s < 120) {
    std::snprintf(text, sizeof text, "%.3g s", s);
  } else if (s < 7200) {
    std::snprintf(text, sizeof text, "%.3g min", s / 60);
  } else {
    std::snprintf(text, sizeof text, "%.3g h", s / 3600);
  }
  return text;
}

}  // namespace

ShardSpec parse_shard_spec(const std::string& text, const std::string& flag) {
  const std::size_t slash = text.find('/');
  ShardSpec s;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), s.index) ||
      !parse_int(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 0 ||
      s.index >= s.count) {
    throw std::invalid_argument(flag + " '" + text +
                                "': expected I/N with 0 <= I < N, e.g. 0/4 for the first of 4");
  }
  return s;
}

ShardSplit split_shards(const params::SweepPlan& plan, int count) {
  const std::size_t jobs = plan.job_count();
  if (count < 1 || static_cast<std::size_t>(count) > jobs) {
    throw std::invalid_argument(plan.job_file_path + ": cannot split " + std::to_string(jobs) +
                                " jobs into " + std::to_string(count) +
                                " shards (at least 1, at most one shard per job)");
  }
  if (plan.precision.active() && count > 1)
    throw std::invalid_argument(
        plan.job_file_path +
        ": realizations: a precision-driven sweep cannot be sharded: each point's stopping "
        "rule needs all its realizations in one file (split the job file by points instead)");
  const JobCosts costs(plan);
  std::vector<double> prefix(jobs + 1, 0.0);
  for (std::size_t i = 0; i < jobs; ++i) prefix[i + 1] = prefix[i] + costs.of(i);
  ShardSplit split;
  split.bounds.assign(static_cast<std::size_t>(count) + 1, 0);
  split.bounds.back() = jobs;
  for (int k = 1; k < count; ++k) {
    const double target = prefix[jobs] * k / count;
    // Cut at the job boundary nearest the target; every shard keeps at
    // least one job, and leaves at least one for each shard after it.
    auto cut = static_cast<std::size_t>(std::lower_bound(prefix.begin(), prefix.end(), target) -
                                        prefix.begin());
    if (cut > 0 && target - prefix[cut - 1] < prefix[cut] - target) --cut;
    const std::size_t lowest = split.bounds[static_cast<std::size_t>(k) - 1] + 1;
    const std::size_t highest = jobs - static_cast<std::size_t>(count - k);
    split.bounds[static_cast<std::size_t>(k)] = std::clamp(cut, lowest, highest);
  }
  for (int k = 0; k < count; ++k)
    split.costs.push_back(prefix[split.bounds[static_cast<std::size_t>(k) + 1]] -
                          prefix[split.bounds[static_cast<std::size_t>(k)]]);
  return split;
}

std::string describe_split(const ShardSplit& split) {
  std::string text;
  const std::size_t count = split.costs.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t begin = split.bounds[k], end = split.bounds[k + 1];
    text += "shard " + std::to_string(k) + "/" + std::to_string(count) + ": jobs " +
            std::to_string(begin) + "-" + std::to_string(end - 1) + " (" +
            std::to_string(end - begin) + " jobs; expected " + seconds_text(split.costs[k]) +
            " on one core)\n";
  }
  return text;
}

}  // namespace isac::sweep
