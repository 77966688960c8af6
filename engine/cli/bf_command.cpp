// `isac bf export-sdp`: the conic step of one realization, slot and FP
// iteration of the beamforming (BFWOT straight line), in SDPA sparse format,
// so that any SDP solver (csdp) can be compared with ours on it.
//
//   isac bf export-sdp --job FILE [--point I] [--realization R] [--slot N]
//                      [--iteration K] [--step comm|sensing] -o OUT.dat-s
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/sdp_export.hpp"
#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/cli/commands.hpp"
#include "engine/io/output_file.hpp"
#include "engine/scenario/realization.hpp"
#include "engine/sweep/job_file.hpp"
#include "engine/trajectory/straight_line.hpp"

namespace isac::cli {

namespace {

struct ExportOptions {
  std::string job_file;
  std::string output;
  int point = 0;
  int realization = 0;
  int slot = 0;
  int iteration = 0;
  std::string step = "comm";
};

void export_sdp(const ExportOptions& o) {
  if (o.step != "comm" && o.step != "sensing")
    throw std::invalid_argument("--step must be comm or sensing, got '" + o.step + "'");
  if (o.iteration < 0) throw std::invalid_argument("--iteration must be >= 0");
  const params::SweepPlan plan = sweep::load_job_file(o.job_file, catalog::algorithm_names());
  if (o.point < 0 || o.point >= static_cast<int>(plan.points.size()))
    throw std::invalid_argument("--point " + std::to_string(o.point) + " is not in 0.." +
                                std::to_string(plan.points.size() - 1));
  if (o.realization < 0 || o.realization >= plan.realizations)
    throw std::invalid_argument("--realization " + std::to_string(o.realization) +
                                " is not in 0.." + std::to_string(plan.realizations - 1));
  const model::ScenarioParams& p = plan.points[o.point].params;
  const scenario::Realization r = scenario::make_realization(p, plan.seed, o.realization);
  const model::Trajectory trajectory = trajectory::straight_line(p);
  const std::vector<model::SlotChannels> channels =
      algorithms::trajectory_channels(p, r, trajectory);
  const beamforming::StepKind step =
      o.step == "comm" ? beamforming::StepKind::comm : beamforming::StepKind::sensing;
  const conic::ConicProblem program =
      beamforming::step_program(p, r.nodes, trajectory, channels, o.slot, o.iteration, step);
  const conic::SdpaProblem sdpa = beamforming::step_sdpa(program);
  io::write_output_file(o.output, [&](std::ostream& out) { conic::write_sdpa(sdpa, out); });
}

}  // namespace

void add_bf_command(CLI::App& app) {
  CLI::App* bf = app.add_subcommand("bf", "beamforming tools");
  bf->require_subcommand(1);
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = bf->add_subcommand(
      "export-sdp", "write one conic step of the beamforming as an SDPA .dat-s file");
  cmd->add_option("--job", o->job_file, "job file (TOML)")->required();
  cmd->add_option("--point", o->point, "parameter point (0-based, default 0)");
  cmd->add_option("--realization", o->realization, "realization (0-based, default 0)");
  cmd->add_option("--slot", o->slot, "slot (0-based, default 0)");
  cmd->add_option("--iteration", o->iteration, "FP iteration (0-based, default 0)");
  cmd->add_option("--step", o->step, "comm or sensing (default comm)");
  cmd->add_option("-o,--output", o->output, "output .dat-s file")->required();
  cmd->callback([o] { export_sdp(*o); });
}

}  // namespace isac::cli
