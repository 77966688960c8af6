#include "engine/io/results_layout.hpp"

namespace isac::io::layout {

using algorithms::JobResult;

std::string point_column(const std::string& key) {
  return std::string(kPointsGroup) + "/" + key;
}
std::string result_path(const char* name) {
  return std::string(kResultsGroup) + "/" + name;
}
std::string offset_path(const char* name) {
  return result_path(name) + "_offset";
}
std::string shape_path(const char* name) {
  return result_path(name) + "_shape";
}

const std::array<ScalarField, 13>& scalar_fields() {
  static const std::array<ScalarField, 13> fields = {{
      {"sum_rate", [](const JobResult& r) { return r.sum_rate; },
       [](JobResult& r, double v) { r.sum_rate = v; }},
      {"mean_spectral_efficiency", [](const JobResult& r) { return r.mean_spectral_efficiency; },
       [](JobResult& r, double v) { r.mean_spectral_efficiency = v; }},
      {"crb_satisfaction", [](const JobResult& r) { return r.crb_satisfaction; },
       [](JobResult& r, double v) { r.crb_satisfaction = v; }},
      {"worst_crb_margin", [](const JobResult& r) { return r.worst_crb_margin; },
       [](JobResult& r, double v) { r.worst_crb_margin = v; }},
      {"violation_power", [](const JobResult& r) { return r.violations.power; },
       [](JobResult& r, double v) { r.violations.power = v; }},
      {"violation_energy", [](const JobResult& r) { return r.violations.energy; },
       [](JobResult& r, double v) { r.violations.energy = v; }},
      {"violation_speed", [](const JobResult& r) { return r.violations.speed; },
       [](JobResult& r, double v) { r.violations.speed = v; }},
      {"violation_altitude", [](const JobResult& r) { return r.violations.altitude; },
       [](JobResult& r, double v) { r.violations.altitude = v; }},
      {"violation_separation", [](const JobResult& r) { return r.violations.separation; },
       [](JobResult& r, double v) { r.violations.separation = v; }},
      {"violation_endpoints", [](const JobResult& r) { return r.violations.endpoints; },
       [](JobResult& r, double v) { r.violations.endpoints = v; }},
      {"rank_ratio", [](const JobResult& r) { return r.rank_ratio; },
       [](JobResult& r, double v) { r.rank_ratio = v; }},
      {"infeasible_pairs", [](const JobResult& r) { return double(r.infeasible_pairs); },
       [](JobResult& r, double v) { r.infeasible_pairs = static_cast<int>(v); }},
      {"learned_sum_rate", [](const JobResult& r) { return r.learned_sum_rate; },
       [](JobResult& r, double v) { r.learned_sum_rate = v; }},
  }};
  return fields;
}

const std::array<ArrayField, 8>& array_fields() {
  static const std::array<ArrayField, 8> fields = {{
      {"energy_per_uav", 1,
       [](const params::JobShapes& s) {
         return ArrayShape{s.uavs, 1, 1};
       },
       [](const JobResult& r) -> const std::vector<double>& { return r.energy_per_uav; },
       [](JobResult& r) -> std::vector<double>& { return r.energy_per_uav; }, false},
      {"trajectory", 3,
       [](const params::JobShapes& s) {
         return ArrayShape{s.uavs, s.slots + 1, 3};
       },
       [](const JobResult& r) -> const std::vector<double>& { return r.trajectory; },
       [](JobResult& r) -> std::vector<double>& { return r.trajectory; }, false},
      {"slot_rates", 1,
       [](const params::JobShapes& s) {
         return ArrayShape{s.slots, 1, 1};
       },
       [](const JobResult& r) -> const std::vector<double>& { return r.slot_rates; },
       [](JobResult& r) -> std::vector<double>& { return r.slot_rates; }, false},
      {"slot_crbs", 2,
       [](const params::JobShapes& s) {
         return ArrayShape{s.slots, s.targets, 1};
       },
       [](const JobResult& r) -> const std::vector<double>& { return r.slot_crbs; },
       [](JobResult& r) -> std::vector<double>& { return r.slot_crbs; }, false},
      {"users", 2,
       [](const params::JobShapes& s) {
         return ArrayShape{s.users, 2, 1};
       },
       [](const JobResult& r) -> const std::vector<double>& { return r.users; },
       [](JobResult& r) -> std::vector<double>& { return r.users; }, false},
      {"targets", 2,
       [](const params::JobShapes& s) {
         return ArrayShape{s.targets, 2, 1};
       },
       [](const JobResult& r) -> const std::vector<double>& { return r.targets; },
       [](JobResult& r) -> std::vector<double>& { return r.targets; }, false},
      {"history", 1,
       [](const params::JobShapes& s) {
         return ArrayShape{s.history_capacity, 1, 1};
       },
       [](const JobResult& r) -> const std::vector<double>& { return r.history; },
       [](JobResult& r) -> std::vector<double>& { return r.history; }, true},
      {"learned_trajectory", 3,
       [](const params::JobShapes& s) {
         return ArrayShape{s.uavs, s.slots + 1, 3};
       },
       [](const JobResult& r) -> const std::vector<double>& { return r.learned_trajectory; },
       [](JobResult& r) -> std::vector<double>& { return r.learned_trajectory; }, false},
  }};
  return fields;
}

std::int64_t element_count(const ArrayShape& shape) {
  return shape[0] * shape[1] * shape[2];
}

}  // namespace isac::io::layout
