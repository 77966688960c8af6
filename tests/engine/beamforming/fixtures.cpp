#include "fixtures.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/slot_problem.hpp"
#include "engine/model/energy.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "solvers/conic/solver.hpp"

namespace isac::beamforming::test {

Case make_case(const model::ScenarioParams& p, int index) {
  Case c;
  c.params = p;
  c.realization = scenario::make_realization(p, 2026, index);
  c.trajectory = trajectory::straight_line(p);
  c.channels = algorithms::trajectory_channels(p, c.realization, c.trajectory);
  return c;
}

model::ScenarioParams small_params(int slots) {
  model::ScenarioParams p;
  p.slots = slots;
  p.horizon = slots;  // tau = 1 s, speeds as in the default
  p.start = {250, 250, 150};
  p.end = {250 + 15.0 * slots, 250, 150};
  return p;
}

Violations check_constraints(const Case& c, const std::vector<model::SlotBeams>& beams) {
  const model::ScenarioParams& p = c.params;
  const double tau = p.slot_duration();
  Violations v;
  std::vector<double> energy(p.uavs, 0.0);
  for (int u = 0; u < p.uavs; ++u)
    energy[u] = model::path_flight_energy(c.trajectory.uav[u], tau, p.energy);
  for (int n = 0; n < p.slots; ++n) {
    const model::SlotMetrics m = model::evaluate_slot(c.channels[n], beams[n], c.realization.nodes,
                                                      p.uavs, p.noise_power, tau);
    v.finite = v.finite && beams[n].user.allFinite();
    for (const model::CMatrix& i : beams[n].target) v.finite = v.finite && i.allFinite();
    const SlotProblem sp = make_slot_problem(p, c.realization.nodes, c.channels[n]);
    for (std::size_t k = 0; k < m.crb.size(); ++k)
      if (!sp.frozen[sp.target_uav[k]])
        v.crb = std::max(v.crb, (m.crb[k] - p.crb_threshold) / p.crb_threshold);
    for (int u = 0; u < p.uavs; ++u) {
      v.power = std::max(v.power, (m.power[u] - p.p_max) / p.p_max);
      energy[u] += tau * m.power[u];
    }
  }
  for (int u = 0; u < p.uavs; ++u)
    v.energy = std::max(v.energy, (energy[u] - p.energy_budget) / p.energy_budget);
  return v;
}

std::vector<StepState> collect_states(const Case& c, int iterations, StepKind step,
                                      const std::vector<int>& slots) {
  std::vector<StepState> out;
  FpOptions options;
  options.conic = default_conic_settings();
  options.observer = [&](const StepTrace& t) {
    if (t.step != step || std::find(slots.begin(), slots.end(), t.slot) == slots.end()) return;
    out.push_back({t.iteration, t.slot, *t.problem, *t.beams, *t.price});
  };
  model::ScenarioParams p = c.params;
  p.algorithm.bf_max_iterations = iterations;
  run_fp(p, c.realization.nodes, c.trajectory, c.channels, nullptr, options);
  return out;
}

double csdp_objective_of_file(const std::string& path) {
  const char* csdp = "/usr/bin/csdp";
  REQUIRE(std::filesystem::exists(csdp));  // Debian coinor-csdp
  const std::string command = std::string(csdp) + " " + path + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 512> buffer{};
  const std::string key = "Primal objective value:";
  double value = NAN;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) {
    const std::string line(buffer.data());
    const auto at = line.find(key);
    if (at != std::string::npos) value = std::stod(line.substr(at + key.size()));
  }
  const int status = ::pclose(pipe);
  INFO("csdp on " << path);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  REQUIRE(std::isfinite(value));
  return value;
}

double csdp_objective(const conic::SdpaProblem& problem, const std::string& tag) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("isac_bf_" + tag + "_" + std::to_string(::getpid()) + ".dat-s"))
                               .string();
  conic::write_sdpa(problem, path);
  const double value = csdp_objective_of_file(path);
  std::filesystem::remove(path);
  return value;
}

double solve_tight(const conic::ConicProblem& problem, conic::ConicSolution* solution) {
  conic::Settings s;
  s.eps_abs = s.eps_rel = 1e-9;
  conic::Solver solver;
  solver.setup(problem, s);
  const conic::Summary& summary = solver.solve();
  INFO(summary.brief());
  REQUIRE((summary.status == conic::Status::solved || summary.status == conic::Status::inaccurate));
  if (solution) *solution = solver.solution();
  return summary.primal_objective;
}

double relative_error(double a, double b) {
  return std::abs(a - b) / std::max(1.0, std::abs(b));
}

}  // namespace isac::beamforming::test
