// `isac sdp FILE [--eps E] [--max-iters N] [--no-reduce] [--json]`: solves
// an SDPA sparse file with the project's conic solver, after the partial
// facial reduction of facial_reduction.hpp.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/cli/commands.hpp"
#include "engine/io/bounded_input.hpp"
#include "solvers/conic/sdpa_format.hpp"
#include "solvers/conic/sdpa_solve.hpp"

namespace isac::cli {

namespace {

struct SdpOptions {
  std::string file;
  double eps = 1e-7;
  int max_iters = 100000;
  bool json = false;
  bool no_reduce = false;
};

// The most `isac sdp` reads: SDPLIB's largest files are a few MB; the bound
// keeps /dev/zero or an endless pipe from taking all memory.
constexpr std::size_t kMaxSdpaBytes = 256'000'000;

conic::SdpaProblem read_bounded_sdpa(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path);
  // read_sdpa has the messages for what cannot be read at all.
  if (std::filesystem::is_directory(path, ec) || !in) return conic::read_sdpa(path);
  std::istringstream text(io::read_at_most(in, kMaxSdpaBytes, path + ":0", "isac sdp"));
  return conic::parse_sdpa(text, path);
}

// The optimal value of (P) = (D) in the SDPA convention; +inf for an
// infeasible (P), -inf for an unbounded one (printed as null in JSON).
double sdpa_objective(const conic::Summary& s) {
  if (s.status == conic::Status::infeasible) return INFINITY;
  if (s.status == conic::Status::unbounded) return -INFINITY;
  return 0.5 * (s.primal_objective + s.dual_objective);
}

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

void run_sdp(const SdpOptions& options) {
  if (!(options.eps > 0.0) || !std::isfinite(options.eps))
    throw std::invalid_argument("--eps must be a positive number");
  if (options.max_iters < 1) throw std::invalid_argument("--max-iters must be >= 1");
  const conic::SdpaProblem sdpa = read_bounded_sdpa(options.file);
  conic::Settings settings;
  settings.eps_abs = options.eps;
  settings.eps_rel = options.eps;
  settings.max_iters = options.max_iters;
  const conic::SdpaSolve run = conic::solve_sdpa(sdpa, settings, !options.no_reduce);
  const conic::Summary& s = run.summary;
  if (options.json) {
    const nlohmann::json out = {
        {"status", conic::to_string(s.status)},
        {"objective", number(sdpa_objective(s))},
        {"primal_objective", number(s.primal_objective)},
        {"dual_objective", number(s.dual_objective)},
        {"iterations", s.iterations},
        {"setup_ms", s.setup_ms},
        {"solve_ms", s.solve_ms},
        {"primal_residual", number(s.primal_residual)},
        {"dual_residual", number(s.dual_residual)},
        {"gap", number(s.gap)},
        {"reduced_constraints", run.reduced_constraints},
        {"combined_certificates", run.combined_certificates},
        {"phase", conic::to_string(s.phase)},
        {"interior_point_iterations", s.interior_point_iterations},
    };
    std::cout << out.dump() << "\n";
  } else {
    std::cout << options.file << ": " << s.brief();
    if (run.reduced_constraints + run.combined_certificates > 0)
      std::cout << " (facial reduction: " << run.reduced_constraints << " constraints dropped, "
                << run.combined_certificates << " combined certificates)";
    std::cout << " [" << conic::to_string(s.phase) << "]\n";
  }
}

}  // namespace

void add_sdp_command(CLI::App& app) {
  auto options = std::make_shared<SdpOptions>();
  CLI::App* cmd = app.add_subcommand("sdp", "solve an SDPA sparse (.dat-s) problem");
  cmd->add_option("FILE", options->file, "the .dat-s file")->required();
  cmd->add_option("--eps", options->eps, "absolute and relative tolerance (default 1e-7)");
  cmd->add_option("--max-iters", options->max_iters, "iteration limit (default 100000)");
  cmd->add_flag("--json", options->json, "print one JSON object");
  cmd->add_flag("--no-reduce", options->no_reduce,
                "solve the file as it is, without the facial reduction presolve");
  cmd->callback([options] { run_sdp(*options); });
}

}  // namespace isac::cli
