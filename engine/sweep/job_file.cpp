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

#include "engine/params/closest_name.hpp"
#include "engine/params/param_key.hpp"
#include "engine/params/scenario_checks.hpp"
#include "engine/params/scenario_point.hpp"
#include "engine/sweep/toml_guard.hpp"

namespace isac::sweep {

namespace {

using params::Contradiction;
using params::ParamKey;
using params::ParamValue;
using params::Problem;
using params::scenario_keys;

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += (s.empty() ? "" : "\n") + l;
  return s;
}

std::string plural(std::size_t n, const std::string& noun) {
  return n == 1 ? noun : noun + "s";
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
  bool table = false;  // a [name] table or name = { ... }
  int group = -1;      // index of its [zip] group; -1: not zipped
};

// A scenario key given in the file, with its checked value(s).
struct KeyInput {
  std::size_t key = 0;  // index into scenario_keys()
  int line = 0;
  int group = -1;  // its [zip] group, swept in step with the group's other keys
  bool swept = false;
  std::size_t requested = 0;        // entries written (a sweep may have bad ones)
  std::vector<ParamValue> options;  // the entries that passed the checks
};

struct RunSettings {
  int realizations = 1;
  params::PrecisionTarget precision;
  std::uint64_t seed = 0;
  std::vector<std::string> algorithms;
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

  params::SweepPlan read(std::string_view text);

 private:
  void read_zip(const toml::table& zip, int line, std::vector<Entry>& entries);
  void check_zip_groups();
  void read_entry(const Entry& e);
  void read_run_key(const Entry& e);
  void read_precision(const Entry& e);
  void read_algorithms(const Entry& e);
  void read_scenario_key(const Entry& e, std::size_t key);
  std::size_t planned_points() const;
  void check_size();
  void expand(params::SweepPlan& plan);
  void report(const std::vector<Contradiction>& found);
  int line_of(std::string_view key) const;
  std::string format(const Problem& p) const;

  std::string path_;
  const std::vector<std::string>& known_algorithms_;
  std::vector<Problem> problems_;
  std::map<std::string, int> key_lines_;  // every key the file gives, with its line
  std::vector<std::string> groups_;       // [zip] group names, in file order
  RunSettings run_;
  bool algorithms_given_ = false;
  std::vector<KeyInput> inputs_;  // in file order
  std::vector<bool> broken_;      // per scenario key: given, but with no usable value
  bool too_large_ = false;
  std::size_t points_ = 0;
  std::vector<MergedProblem> merged_;
  std::size_t unknown_keys_ = 0;
  const toml::table* precision_table_ = nullptr;  // realizations = { ... }, in the parsed root
};

std::string JobFileReader::format(const Problem& p) const {
  std::string s = path_;
  if (p.line > 0) s += ":" + std::to_string(p.line);
  return s + ": " + params::key_text(p.key) + ": " + p.message;
}

int JobFileReader::line_of(std::string_view key) const {
  const auto it = key_lines_.find(std::string(key));
  return it == key_lines_.end() ? 0 : it->second;
}

void JobFileReader::read_zip(const toml::table& zip, int line, std::vector<Entry>& entries) {
  // [zip] holds the keys of one group, or [zip.NAME] tables of one group each.
  std::size_t tables = 0;
  for (auto&& [key, node] : zip) tables += node.is_table();
  if (tables != 0 && tables != zip.size()) {
    problems_.push_back({line, "zip",
                         "holds either keys (one group) or [zip.NAME] tables (one group each), "
                         "not both"});
    return;
  }
  const auto add_group = [&](const std::string& name, const toml::table& keys, int at) {
    const int group = static_cast<int>(groups_.size());
    groups_.push_back(name);
    if (keys.empty()) problems_.push_back({at, name, "an empty group zips no keys"});
    for (auto&& [key, node] : keys)
      entries.push_back({std::string(key.str()), static_cast<int>(key.source().begin.line),
                         static_cast<int>(key.source().begin.column), from_toml(node),
                         node.is_table(), group});
  };
  if (tables == 0) {
    add_group("zip", zip, line);
    return;
  }
  for (auto&& [key, node] : zip)
    add_group("zip." + std::string(key.str()), *node.as_table(),
              static_cast<int>(key.source().begin.line));
}

// Every key of a group sweeps the same number of values.
void JobFileReader::check_zip_groups() {
  for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
    const KeyInput* first = nullptr;
    for (const KeyInput& in : inputs_) {
      if (in.group != g || !in.swept) continue;
      if (!first) {
        first = &in;
      } else if (in.requested != first->requested) {
        problems_.push_back({in.line, scenario_keys()[in.key].name,
                             "[" + groups_[g] + "] sweeps its keys in step, but this one has " +
                                 std::to_string(in.requested) + plural(in.requested, " value") +
                                 " and " + scenario_keys()[first->key].name + " " +
                                 std::to_string(first->requested)});
      }
    }
  }
}

void JobFileReader::read_entry(const Entry& e) {
  if (e.group >= 0 && !params::find_scenario_key(e.name)) {
    const bool run_key =
        std::find(run_keys().begin(), run_keys().end(), e.name) != run_keys().end();
    problems_.push_back({e.line, e.name,
                         run_key ? "only scenario keys can be zipped"
                                 : "unknown key; did you mean \"" +
                                       params::closest_name(e.name, params::scenario_key_names()) +
                                       "\"?"});
    return;
  }
  if (e.name == "zip") {
    problems_.push_back({e.line, e.name,
                         "expected a table of keys swept in step ([zip], docs/job-files.md), got " +
                             describe(e.value)});
    return;
  }
  if (key_lines_.count(e.name)) {
    problems_.push_back(
        {e.line, e.name, "is given twice (at line " + std::to_string(key_lines_[e.name]) + ")"});
    return;
  }
  key_lines_[e.name] = e.line;
  if (std::find(run_keys().begin(), run_keys().end(), e.name) != run_keys().end()) {
    read_run_key(e);
  } else if (const auto key = params::find_scenario_key(e.name)) {
    read_scenario_key(e, *key);
  } else if (++unknown_keys_ > kShownProblems) {  // not shown: spare the search
    problems_.push_back({e.line, e.name, e.table ? "tables are not supported" : "unknown key"});
  } else {
    const std::string meant = params::closest_name(e.name, all_key_names());
    problems_.push_back({e.line, e.name,
                         e.table ? "tables are not supported: every key stands at the top level or "
                                   "in [zip] (did you mean \"" +
                                       meant + "\"?)"
                                 : "unknown key; did you mean \"" + meant + "\"?"});
  }
}

void JobFileReader::read_run_key(const Entry& e) {
  if (e.name == "algorithms") {
    read_algorithms(e);
    return;
  }
  if (e.name == "realizations" && e.table) {
    read_precision(e);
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

void JobFileReader::read_precision(const Entry& e) {
  params::PrecisionTarget t;
  bool ok = true;
  const auto problem = [&](const std::string& field, const std::string& message) {
    problems_.push_back({e.line, "realizations." + field, message});
    ok = false;
  };
  for (auto&& [key, node] : *precision_table_) {
    const std::string field(key.str());
    const ParamValue v = from_toml(node);
    if (field == "ci_rel") {
      const double x = v.kind == ParamValue::Kind::real      ? v.real
                       : v.kind == ParamValue::Kind::integer ? static_cast<double>(v.integer)
                                                             : -1;
      if (v.kind != ParamValue::Kind::real && v.kind != ParamValue::Kind::integer)
        problem(field, "expected a number, got " + describe(v));
      else if (!(x > 0 && x < 1))
        problem(field, "must be in (0, 1), a fraction of the mean, got " + to_toml_text(v));
      else
        t.ci_rel = x;
    } else if (field == "min" || field == "max" || field == "batch") {
      const std::int64_t least = field == "min" ? 2 : 1;  // an interval needs 2 samples
      if (v.kind != ParamValue::Kind::integer)
        problem(field, "expected an integer, got " + describe(v));
      else if (v.integer < least || v.integer > static_cast<std::int64_t>(kMaxJobs))
        problem(field, "must be in [" + std::to_string(least) + ", " + std::to_string(kMaxJobs) +
                           "], got " + std::to_string(v.integer));
      else
        (field == "min" ? t.min : field == "max" ? t.max : t.batch) = static_cast<int>(v.integer);
    } else {
      problem(field,
              "unknown field; realizations = { min = 20, max = 2000, ci_rel = 0.01 } "
              "(and batch, by default min) or one integer");
    }
  }
  for (const char* field : {"min", "max", "ci_rel"})
    if (!precision_table_->contains(field)) problem(field, "is missing");
  if (!ok) return;
  if (t.max < t.min) {
    problem("max",
            "must be at least min (" + std::to_string(t.min) + "), got " + std::to_string(t.max));
    return;
  }
  if (t.batch == 0) t.batch = t.min;
  run_.precision = t;
  run_.realizations = t.max;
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
      std::string message = where + "unknown algorithm " + params::quote_short(n.text);
      if (!known_algorithms_.empty())
        message += "; did you mean \"" + params::closest_name(n.text, known_algorithms_) +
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
  in.group = e.group;
  in.swept = params::is_sweep(k, e.value);
  if (e.group >= 0 && !in.swept) {
    problems_.push_back({e.line, e.name,
                         "a key of [" + groups_[static_cast<std::size_t>(e.group)] +
                             "] takes a list of values, one per point of the group"});
    broken_[key] = true;
    return;
  }
  if (in.swept) {
    in.requested = e.value.items.size();
    if (e.value.items.empty())
      problems_.push_back({e.line, e.name, "an empty list sweeps over no values"});
    for (std::size_t i = 0; i < e.value.items.size(); ++i) {
      const std::string context = "sweep entry " + std::to_string(i + 1) + ": ";
      if (auto v = params::check_value(k, e.value.items[i], e.line, context, problems_))
        in.options.push_back(std::move(*v));
    }
  } else {
    in.requested = 1;
    if (auto v = params::check_value(k, e.value, e.line, "", problems_))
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
  std::vector<bool> counted(groups_.size(), false);  // a group is one axis
  for (const KeyInput& in : inputs_) {
    if (!in.swept) continue;
    if (in.group >= 0) {
      if (counted[static_cast<std::size_t>(in.group)]) continue;
      counted[static_cast<std::size_t>(in.group)] = true;
    }
    n = saturating_product(n, std::max<std::size_t>(in.requested, 1));
  }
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

void JobFileReader::report(const std::vector<Contradiction>& found) {
  for (const Contradiction& c : found) {
    // A key whose value was unusable stands at its default: blaming it would mislead.
    bool involves_broken = false;
    for (const std::string& k : c.keys)
      if (const auto i = params::find_scenario_key(k); i && broken_[*i]) involves_broken = true;
    if (involves_broken) continue;
    const std::string& at =
        params::blamed_key(c, [&](const std::string& k) { return line_of(k) > 0; });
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

void JobFileReader::expand(params::SweepPlan& plan) {
  const auto& keys = scenario_keys();
  // One axis per swept key outside [zip] and per [zip] group, in file order.
  struct Axis {
    std::vector<const KeyInput*> keys;
    std::size_t size = 0;  // the values its keys step through together
  };
  std::vector<Axis> axes;
  std::vector<int> axis_of_group(groups_.size(), -1);
  std::vector<const KeyInput*> swept;
  std::vector<const ParamValue*> given(keys.size(), nullptr);
  for (const KeyInput& in : inputs_) {
    if (in.options.empty()) continue;
    if (!in.swept) {
      given[in.key] = &in.options.front();
      continue;
    }
    swept.push_back(&in);
    const bool zipped = in.group >= 0;
    int axis = zipped ? axis_of_group[static_cast<std::size_t>(in.group)] : -1;
    if (axis < 0) {
      axes.push_back({});
      axis = static_cast<int>(axes.size()) - 1;
      if (zipped) axis_of_group[static_cast<std::size_t>(in.group)] = axis;
    }
    Axis& a = axes[static_cast<std::size_t>(axis)];
    // A bad entry leaves a group's keys with fewer values (and a problem).
    a.size = a.keys.empty() ? in.options.size() : std::min(a.size, in.options.size());
    a.keys.push_back(&in);
  }
  for (const KeyInput* in : swept) plan.swept_keys.push_back(keys[in->key].name);
  // An odometer over the axes, the last one turning fastest.
  std::vector<std::size_t> at(axes.size(), 0);
  for (bool done = false; !done;) {
    for (std::size_t s = 0; s < axes.size(); ++s)
      for (const KeyInput* in : axes[s].keys) given[in->key] = &in->options[at[s]];
    const params::PointValues values = params::complete_point(given);
    params::ParameterPoint point;
    point.params = params::to_params(values);
    for (const KeyInput* in : swept) point.swept_values.push_back(to_toml_text(values[in->key]));
    const std::size_t before = merged_.size();
    report(params::contradictions(point.params));
    for (std::size_t m = before; m < merged_.size(); ++m) {
      for (std::size_t s = 0; s < swept.size(); ++s)
        merged_[m].first_point +=
            (s ? ", " : "") + plan.swept_keys[s] + " = " + point.swept_values[s];
    }
    if (problems_.empty() && merged_.empty()) {
      point.json = params::to_json_text(values);
      plan.points.push_back(std::move(point));
    }
    ++points_;
    done = true;
    for (std::size_t s = axes.size(); s-- > 0;) {
      if (++at[s] < axes[s].size) {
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

params::SweepPlan JobFileReader::read(std::string_view text) {
  if (const auto guard = toml_guard(text))
    throw JobFileError({format({guard->line, "syntax", guard->message})});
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
    if (key.str() == "zip" && node.is_table()) {
      read_zip(*node.as_table(), static_cast<int>(key.source().begin.line), entries);
      continue;
    }
    if (key.str() == "realizations" && node.is_table()) precision_table_ = node.as_table();
    entries.push_back({std::string(key.str()), static_cast<int>(key.source().begin.line),
                       static_cast<int>(key.source().begin.column), from_toml(node),
                       node.is_table()});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  broken_.assign(scenario_keys().size(), false);
  for (const Entry& e : entries) read_entry(e);
  check_zip_groups();
  if (!algorithms_given_) {
    const std::string fallback = "fixed";
    if (std::find(known_algorithms_.begin(), known_algorithms_.end(), fallback) ==
        known_algorithms_.end())
      problems_.push_back({0, "algorithms", "the default \"fixed\" is not a known algorithm"});
    else
      run_.algorithms = {fallback};
  }
  check_size();

  params::SweepPlan plan;
  plan.job_file_path = path_;
  plan.job_file_text = std::string(text);
  plan.job_file_hash = fnv1a64(text);
  plan.seed = run_.seed;
  plan.realizations = run_.realizations;
  plan.precision = run_.precision;
  plan.algorithms = run_.algorithms;
  if (!too_large_) expand(plan);
  if (!problems_.empty()) {
    std::stable_sort(problems_.begin(), problems_.end(),
                     [](const Problem& a, const Problem& b) { return a.line < b.line; });
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < std::min(problems_.size(), kShownProblems); ++i)
      lines.push_back(format(problems_[i]));
    if (problems_.size() > kShownProblems)
      lines.push_back(path_ + ": and " + std::to_string(problems_.size() - kShownProblems) +
                      " more problems");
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

params::SweepPlan parse_job_file(std::string_view text, const std::string& path,
                                 const std::vector<std::string>& known_algorithms) {
  return JobFileReader(path, known_algorithms).read(text);
}

params::SweepPlan load_job_file(const std::string& path,
                                const std::vector<std::string>& known_algorithms) {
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
