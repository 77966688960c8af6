#include "engine/sweep/job_file.hpp"

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "engine/sweep/param_keys.hpp"

namespace isac::sweep {

namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += (s.empty() ? "" : "\n") + l;
  return s;
}

std::string plural(std::size_t n, const std::string& noun) {
  return n == 1 ? noun : noun + "s";
}

std::string num(double x) {
  return to_toml_text(ParamValue::of_real(x));
}

ParamValue from_toml(const toml::node& n) {
  ParamValue v;
  v.line = static_cast<int>(n.source().begin.line);
  switch (n.type()) {
    case toml::node_type::integer:
      v.kind = ParamValue::Kind::integer;
      v.integer = n.as_integer()->get();
      break;
    case toml::node_type::floating_point:
      v.kind = ParamValue::Kind::real;
      v.real = n.as_floating_point()->get();
      break;
    case toml::node_type::boolean:
      v.kind = ParamValue::Kind::boolean;
      v.boolean = n.as_boolean()->get();
      break;
    case toml::node_type::string:
      v.kind = ParamValue::Kind::string;
      v.text = n.as_string()->get();
      break;
    case toml::node_type::array:
      v.kind = ParamValue::Kind::array;
      for (const toml::node& e : *n.as_array()) v.items.push_back(from_toml(e));
      break;
    case toml::node_type::table:
      v.text = "a table";
      break;
    case toml::node_type::date:
      v.text = "a date";
      break;
    case toml::node_type::time:
      v.text = "a time";
      break;
    case toml::node_type::date_time:
      v.text = "a date-time";
      break;
    case toml::node_type::none:
      v.text = "nothing";
      break;
  }
  return v;
}

// A top-level key of the file.
struct Entry {
  std::string name;
  int line = 0;
  int column = 0;
  ParamValue value;
};

// A scenario key given in the file, with its checked value(s).
struct KeyInput {
  std::size_t key = 0;  // index into scenario_keys()
  int line = 0;
  bool swept = false;
  std::size_t requested = 0;        // entries written (a sweep may have bad ones)
  std::vector<ParamValue> options;  // the entries that passed the checks
};

struct RunSettings {
  int realizations = 1;
  std::uint64_t seed = 0;
  std::vector<std::string> algorithms;
};

// A contradiction between keys at one point. `keys` are the keys involved,
// the one most naturally at fault first; the problem is reported at the first
// of them that the file gives.
struct Contradiction {
  std::string id;
  std::vector<std::string> keys;
  std::string message;
};

const std::vector<std::string>& run_keys() {
  static const std::vector<std::string> names{"realizations", "seed", "algorithms"};
  return names;
}

std::vector<std::string> all_key_names() {
  std::vector<std::string> names = run_keys();
  for (const ParamKey& k : scenario_keys()) names.push_back(k.name);
  return names;
}

// One contradiction over all the points where it holds.
struct MergedProblem {
  std::string id;   // Contradiction::id and the key at fault
  Problem problem;  // as found at the first such point
  std::size_t points = 0;
  std::string first_point;  // the swept values there
};

class JobFileReader {
 public:
  JobFileReader(std::string path, const std::vector<std::string>& known_algorithms)
      : path_(std::move(path)), known_algorithms_(known_algorithms) {}

  SweepPlan read(std::string_view text);

 private:
  void read_entry(const Entry& e);
  void read_run_key(const Entry& e);
  void read_algorithms(const Entry& e);
  void read_scenario_key(const Entry& e, std::size_t key);
  std::size_t planned_points() const;
  void check_size();
  void expand(SweepPlan& plan);
  void report(const std::vector<Contradiction>& found);
  int line_of(std::string_view key) const;
  std::string format(const Problem& p) const;

  std::string path_;
  const std::vector<std::string>& known_algorithms_;
  std::vector<Problem> problems_;
  std::map<std::string, int> key_lines_;  // every key the file gives, with its line
  RunSettings run_;
  bool algorithms_given_ = false;
  std::vector<KeyInput> inputs_;  // in file order
  std::vector<bool> broken_;      // per scenario key: given, but with no usable value
  bool too_large_ = false;
  std::size_t points_ = 0;
  std::vector<MergedProblem> merged_;
};

std::string JobFileReader::format(const Problem& p) const {
  std::string s = path_;
  if (p.line > 0) s += ":" + std::to_string(p.line);
  return s + ": " + p.key + ": " + p.message;
}

int JobFileReader::line_of(std::string_view key) const {
  const auto it = key_lines_.find(std::string(key));
  return it == key_lines_.end() ? 0 : it->second;
}

void JobFileReader::read_entry(const Entry& e) {
  key_lines_[e.name] = e.line;
  if (std::find(run_keys().begin(), run_keys().end(), e.name) != run_keys().end()) {
    read_run_key(e);
  } else if (const auto key = find_scenario_key(e.name)) {
    read_scenario_key(e, *key);
  } else {
    problems_.push_back(
        {e.line, e.name,
         "unknown key; did you mean \"" + closest_name(e.name, all_key_names()) + "\"?"});
  }
}

void JobFileReader::read_run_key(const Entry& e) {
  if (e.name == "algorithms") {
    read_algorithms(e);
    return;
  }
  const bool is_seed = e.name == "seed";
  if (e.value.kind == ParamValue::Kind::array) {
    problems_.push_back({e.line, e.name,
                         is_seed ? "cannot be swept: give one integer (every job derives its "
                                   "random stream from it)"
                                 : "cannot be swept: it is the number of realizations at every "
                                   "point; give one integer"});
    return;
  }
  if (e.value.kind != ParamValue::Kind::integer) {
    problems_.push_back({e.line, e.name, "expected an integer, got " + describe(e.value)});
    return;
  }
  const std::int64_t v = e.value.integer;
  if (is_seed) {
    if (v < 0)
      problems_.push_back({e.line, e.name, "must be >= 0, got " + std::to_string(v)});
    else
      run_.seed = static_cast<std::uint64_t>(v);
  } else {
    if (v < 1 || v > static_cast<std::int64_t>(kMaxJobs))
      problems_.push_back(
          {e.line, e.name,
           "must be in [1, " + std::to_string(kMaxJobs) + "], got " + std::to_string(v)});
    else
      run_.realizations = static_cast<int>(v);
  }
}

void JobFileReader::read_algorithms(const Entry& e) {
  algorithms_given_ = true;
  std::vector<ParamValue> names;
  if (e.value.kind == ParamValue::Kind::string) {
    names.push_back(e.value);
  } else if (e.value.kind == ParamValue::Kind::array && !e.value.items.empty()) {
    names = e.value.items;
  } else {
    problems_.push_back(
        {e.line, e.name, "expected a list of algorithm names, got " + describe(e.value)});
    return;
  }
  std::string known;
  for (const std::string& k : known_algorithms_) known += (known.empty() ? "" : ", ") + k;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const ParamValue& n = names[i];
    const int line = n.line > 0 ? n.line : e.line;
    const std::string where = names.size() > 1 ? "entry " + std::to_string(i + 1) + ": " : "";
    if (n.kind != ParamValue::Kind::string) {
      problems_.push_back({line, e.name, where + "expected an algorithm name, got " + describe(n)});
    } else if (std::find(known_algorithms_.begin(), known_algorithms_.end(), n.text) ==
               known_algorithms_.end()) {
      std::string message = where + "unknown algorithm " + to_toml_text(n);
      if (!known_algorithms_.empty())
        message += "; did you mean \"" + closest_name(n.text, known_algorithms_) +
                   "\"? (known: " + known + ")";
      problems_.push_back({line, e.name, message});
    } else if (std::find(run_.algorithms.begin(), run_.algorithms.end(), n.text) !=
               run_.algorithms.end()) {
      problems_.push_back({line, e.name, where + to_toml_text(n) + " is listed twice"});
    } else {
      run_.algorithms.push_back(n.text);
    }
  }
}

void JobFileReader::read_scenario_key(const Entry& e, std::size_t key) {
  const ParamKey& k = scenario_keys()[key];
  KeyInput in;
  in.key = key;
  in.line = e.line;
  in.swept = is_sweep(k, e.value);
  if (in.swept) {
    in.requested = e.value.items.size();
    if (e.value.items.empty())
      problems_.push_back({e.line, e.name, "an empty list sweeps over no values"});
    for (std::size_t i = 0; i < e.value.items.size(); ++i) {
      const std::string context = "sweep entry " + std::to_string(i + 1) + ": ";
      if (auto v = check_value(k, e.value.items[i], e.line, context, problems_))
        in.options.push_back(std::move(*v));
    }
  } else {
    in.requested = 1;
    if (auto v = check_value(k, e.value, e.line, "", problems_))
      in.options.push_back(std::move(*v));
  }
  if (in.options.empty()) broken_[key] = true;
  inputs_.push_back(std::move(in));
}

std::size_t saturating_product(std::size_t a, std::size_t b) {
  if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a)
    return std::numeric_limits<std::size_t>::max();
  return a * b;
}

std::size_t JobFileReader::planned_points() const {
  std::size_t n = 1;
  for (const KeyInput& in : inputs_)
    if (in.swept) n = saturating_product(n, std::max<std::size_t>(in.requested, 1));
  return n;
}

void JobFileReader::check_size() {
  const std::size_t points = planned_points();
  const std::size_t algorithms = std::max<std::size_t>(run_.algorithms.size(), 1);
  const std::size_t jobs =
      saturating_product(saturating_product(points, run_.realizations), algorithms);
  // The largest sweep is the one to shrink, unless the realizations are.
  const KeyInput* largest = nullptr;
  for (const KeyInput& in : inputs_)
    if (in.swept && (!largest || in.requested > largest->requested)) largest = &in;
  const std::string largest_name = largest ? scenario_keys()[largest->key].name : "";
  auto count = [](std::size_t n) {
    return n == std::numeric_limits<std::size_t>::max() ? std::string("more than 10^19")
                                                        : std::to_string(n);
  };
  if (points > kMaxPoints) {
    too_large_ = true;
    problems_.push_back({largest->line, largest_name,
                         "the sweep expands to " + count(points) + " points, more than the " +
                             std::to_string(kMaxPoints) + " allowed"});
  } else if (jobs > kMaxJobs) {
    too_large_ = true;
    std::string at = line_of("realizations") > 0 && run_.realizations > 1 ? "realizations"
                     : largest                                            ? largest_name
                                                                          : "algorithms";
    problems_.push_back(
        {line_of(at), at,
         "the sweep expands to " + count(points) + plural(points, " point") + " x " +
             std::to_string(run_.realizations) + plural(run_.realizations, " realization") + " x " +
             std::to_string(algorithms) + plural(algorithms, " algorithm") + " = " + count(jobs) +
             " jobs, more than the " + std::to_string(kMaxJobs) + " allowed"});
  }
}

// Straight-line distances are compared with a relative slack so that a plan
// that is exactly tight (e.g. 500 m at 10 m/s for 50 s) is accepted.
bool exceeds(double a, double b) {
  return a > b + 1e-9 * std::max(1.0, std::abs(b));
}

std::vector<Contradiction> contradictions(const model::ScenarioParams& p) {
  std::vector<Contradiction> out;
  const auto count_lengths = [&](const std::string& key, std::size_t size) {
    if (size != static_cast<std::size_t>(p.uavs))
      out.push_back({"length " + key,
                     {key, "uavs"},
                     key + " has " + std::to_string(size) + (size == 1 ? " entry" : " entries") +
                         " but uavs = " + std::to_string(p.uavs) + " (one per UAV)"});
  };
  count_lengths("users_per_uav", p.users_per_uav.size());
  count_lengths("targets_per_uav", p.targets_per_uav.size());
  count_lengths("cluster_centres", p.cluster_centres.size());

  const bool altitudes_ordered = !(p.altitude_min > p.altitude_max);
  if (!altitudes_ordered)
    out.push_back({"altitude order",
                   {"altitude_min", "altitude_max"},
                   "altitude_min = " + num(p.altitude_min) +
                       " exceeds altitude_max = " + num(p.altitude_max)});
  const bool speeds_ordered = !(p.speed_min > p.speed_max);
  if (!speeds_ordered)
    out.push_back({"speed order",
                   {"speed_min", "speed_max"},
                   "speed_min = " + num(p.speed_min) + " exceeds speed_max = " + num(p.speed_max)});
  if (altitudes_ordered) {
    for (const auto& [key, o] : {std::pair{"start", p.start}, std::pair{"end", p.end}}) {
      if (o.z < p.altitude_min || o.z > p.altitude_max)
        out.push_back({std::string(key) + " altitude",
                       {key, "altitude_min", "altitude_max"},
                       std::string(key) + " altitude " + num(o.z) +
                           " is outside [altitude_min, altitude_max] = [" + num(p.altitude_min) +
                           ", " + num(p.altitude_max) + "]"});
    }
  }

  const double dx = p.end.x - p.start.x;
  const double dy = p.end.y - p.start.y;
  const double dz = p.end.z - p.start.z;
  const double distance = std::hypot(dx, dy);
  const double distance_3d = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (distance <= 1e-9 * std::max(1.0, p.area_size)) {
    out.push_back({"no direction",
                   {"end", "start"},
                   "end is horizontally at start, so headings (measured from the direction "
                   "start -> end) have no reference"});
    return out;
  }
  const std::string from_to = num(distance) + " m from start";
  if (exceeds(distance, p.speed_max * p.horizon))
    out.push_back({"reach",
                   {"horizon", "speed_max", "end", "start"},
                   "end is " + from_to +
                       " horizontally, farther than speed_max * horizon = " + num(p.speed_max) +
                       " * " + num(p.horizon) + " = " + num(p.speed_max * p.horizon) + " m"});
  if (exceeds(distance_3d, p.speed_max_3d * p.horizon))
    out.push_back(
        {"reach 3d",
         {"horizon", "speed_max_3d", "end", "start"},
         "end is " + num(distance_3d) +
             " m from start, farther than speed_max_3d * horizon = " + num(p.speed_max_3d) + " * " +
             num(p.horizon) + " = " + num(p.speed_max_3d * p.horizon) + " m"});
  // Every slot moves at least speed_min * tau, of which at least cos(heading_max)
  // goes towards end; beyond the start-end distance no trajectory lands on end.
  const double least_advance = p.speed_min * p.horizon * std::cos(p.heading_max);
  if (speeds_ordered && exceeds(least_advance, distance))
    out.push_back({"overshoot",
                   {"speed_min", "horizon", "heading_max", "end", "start"},
                   "at speed_min = " + num(p.speed_min) + " m/s for horizon = " + num(p.horizon) +
                       " s with headings within heading_max = " + num(p.heading_max) +
                       " rad, every UAV advances at least " + num(least_advance) +
                       " m towards end, more than the " + num(distance) + " m from start to end"});

  // The straight-line baseline (docs/model.md §6.3) flies UAV u at altitude_min +
  // u * separation_min, climbing there in the first slot and descending in the last.
  const double top = p.altitude_min + (p.uavs - 1) * p.separation_min;
  if (altitudes_ordered && p.uavs > 1 && exceeds(top, p.altitude_max)) {
    out.push_back({"stack",
                   {"separation_min", "uavs", "altitude_max", "altitude_min"},
                   "the straight-line baseline flies UAV u at altitude_min + u * separation_min, "
                   "up to " +
                       num(p.altitude_min) + " + " + std::to_string(p.uavs - 1) + " * " +
                       num(p.separation_min) + " = " + num(top) +
                       " m, above altitude_max = " + num(p.altitude_max)});
  } else if (altitudes_ordered) {
    const double tau = p.horizon / p.slots;
    const double step = distance / p.slots;
    double worst_climb = 0;
    for (int u = 0; u < p.uavs; ++u) {
      const double cruise = p.altitude_min + u * p.separation_min;
      worst_climb =
          std::max({worst_climb, std::abs(cruise - p.start.z), std::abs(cruise - p.end.z)});
    }
    const double first_slot = std::hypot(step, worst_climb);
    if (exceeds(first_slot, p.speed_max_3d * tau))
      out.push_back(
          {"climb",
           {"speed_max_3d", "separation_min", "slots", "horizon", "altitude_min", "start", "end"},
           "the straight-line baseline changes altitude by up to " + num(worst_climb) +
               " m in its first or last slot, a 3D step of " + num(first_slot) +
               " m, more than speed_max_3d * horizon / slots = " + num(p.speed_max_3d * tau) +
               " m"});
  }

  for (std::size_t u = 0; u < p.cluster_centres.size(); ++u) {
    const model::Point2 c = p.cluster_centres[u];
    if (c.x < 0 || c.y < 0 || c.x > p.area_size || c.y > p.area_size) {
      out.push_back(
          {"centre",
           {"cluster_centres", "area_size"},
           "centre " + std::to_string(u + 1) + " [" + num(c.x) + ", " + num(c.y) +
               "] is outside the area [0, area_size]^2 with area_size = " + num(p.area_size)});
      break;
    }
  }
  if (p.batch_size > p.replay_size)
    out.push_back({"batch",
                   {"batch_size", "replay_size"},
                   "batch_size = " + std::to_string(p.batch_size) +
                       " exceeds replay_size = " + std::to_string(p.replay_size)});
  return out;
}

void JobFileReader::report(const std::vector<Contradiction>& found) {
  for (const Contradiction& c : found) {
    // A key whose value was unusable stands at its default: blaming it would mislead.
    bool involves_broken = false;
    for (const std::string& k : c.keys)
      if (const auto i = find_scenario_key(k); i && broken_[*i]) involves_broken = true;
    if (involves_broken) continue;
    std::string at = c.keys.front();
    for (const std::string& k : c.keys) {
      if (line_of(k) > 0) {
        at = k;
        break;
      }
    }
    const std::string id = c.id + "|" + at;
    auto it = std::find_if(merged_.begin(), merged_.end(),
                           [&](const MergedProblem& m) { return m.id == id; });
    if (it == merged_.end()) {
      merged_.push_back({id, Problem{line_of(at), at, c.message}, 1, ""});
    } else {
      ++it->points;
    }
  }
}

void JobFileReader::expand(SweepPlan& plan) {
  const auto& keys = scenario_keys();
  std::vector<const KeyInput*> swept;
  std::vector<const ParamValue*> given(keys.size(), nullptr);
  for (const KeyInput& in : inputs_) {
    if (in.options.empty()) continue;
    if (in.swept) {
      swept.push_back(&in);
    } else {
      given[in.key] = &in.options.front();
    }
  }
  for (const KeyInput* in : swept) plan.swept_keys.push_back(keys[in->key].name);
  // An odometer over the swept keys, the last one turning fastest.
  std::vector<std::size_t> at(swept.size(), 0);
  for (bool done = false; !done;) {
    for (std::size_t s = 0; s < swept.size(); ++s) given[swept[s]->key] = &swept[s]->options[at[s]];
    const PointValues values = complete_point(given);
    ParameterPoint point;
    point.params = to_params(values);
    for (const KeyInput* in : swept) point.swept_values.push_back(to_toml_text(values[in->key]));
    const std::size_t before = merged_.size();
    report(contradictions(point.params));
    for (std::size_t m = before; m < merged_.size(); ++m) {
      for (std::size_t s = 0; s < swept.size(); ++s)
        merged_[m].first_point +=
            (s ? ", " : "") + plan.swept_keys[s] + " = " + point.swept_values[s];
    }
    if (problems_.empty() && merged_.empty()) {
      point.json = to_json_text(values);
      plan.points.push_back(std::move(point));
    }
    ++points_;
    done = true;
    for (std::size_t s = swept.size(); s-- > 0;) {
      if (++at[s] < swept[s]->options.size()) {
        done = false;
        break;
      }
      at[s] = 0;
    }
  }
  for (const MergedProblem& m : merged_) {
    Problem p = m.problem;
    if (points_ > 1 && m.points == points_) {
      p.message += " (at all " + std::to_string(points_) + " points)";
    } else if (points_ > 1) {
      p.message += " (at " + std::to_string(m.points) + " of " + std::to_string(points_) +
                   " points, first where " + m.first_point + ")";
    }
    problems_.push_back(std::move(p));
  }
}

SweepPlan JobFileReader::read(std::string_view text) {
  toml::table root;
  try {
    root = toml::parse(text, path_);
  } catch (const toml::parse_error& e) {
    std::string message(e.description());
    std::replace(message.begin(), message.end(), '\n', ' ');
    throw JobFileError({format({static_cast<int>(e.source().begin.line), "syntax", message})});
  }
  std::vector<Entry> entries;
  for (auto&& [key, node] : root) {
    entries.push_back({std::string(key.str()), static_cast<int>(key.source().begin.line),
                       static_cast<int>(key.source().begin.column), from_toml(node)});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  broken_.assign(scenario_keys().size(), false);
  for (const Entry& e : entries) read_entry(e);
  if (!algorithms_given_) {
    const std::string fallback = "fixed";
    if (std::find(known_algorithms_.begin(), known_algorithms_.end(), fallback) ==
        known_algorithms_.end())
      problems_.push_back({0, "algorithms", "the default \"fixed\" is not a known algorithm"});
    else
      run_.algorithms = {fallback};
  }
  check_size();

  SweepPlan plan;
  plan.job_file_path = path_;
  plan.job_file_text = std::string(text);
  plan.job_file_hash = fnv1a64(text);
  plan.seed = run_.seed;
  plan.realizations = run_.realizations;
  plan.algorithms = run_.algorithms;
  if (!too_large_) expand(plan);
  if (!problems_.empty()) {
    std::stable_sort(problems_.begin(), problems_.end(),
                     [](const Problem& a, const Problem& b) { return a.line < b.line; });
    std::vector<std::string> lines;
    for (const Problem& p : problems_) lines.push_back(format(p));
    throw JobFileError(std::move(lines));
  }
  return plan;
}

}  // namespace

JobFileError::JobFileError(std::vector<std::string> problems)
    : std::invalid_argument(join_lines(problems)), problems_(std::move(problems)) {}

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

SweepPlan parse_job_file(std::string_view text, const std::string& path,
                         const std::vector<std::string>& known_algorithms) {
  return JobFileReader(path, known_algorithms).read(text);
}

SweepPlan load_job_file(const std::string& path, const std::vector<std::string>& known_algorithms) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw JobFileError(
        {path + ": cannot read the job file: " +
         (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file")});
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw JobFileError({path + ": cannot read the job file"});
  return parse_job_file(text.str(), path, known_algorithms);
}

}  // namespace isac::sweep
