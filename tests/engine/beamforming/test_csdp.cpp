// Every conic step agrees with Debian's csdp (an interior-point method) on
// the same problem in SDPA form, over random realizations, FP iterations
// and slots; and `isac bf export-sdp` writes those files.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/beamforming/comm_step_conic.hpp"
#include "engine/beamforming/sdp_export.hpp"
#include "engine/beamforming/sensing_step_conic.hpp"
#include "fixtures.hpp"

using namespace isac;
using namespace isac::beamforming;

namespace {

conic::ConicProblem program_of(const test::StepState& s, StepKind step) {
  if (step == StepKind::comm)
    return comm_program(s.problem, comm_weights(s.problem, s.beams, s.price)).problem;
  return sensing_program(s.problem, sensing_weights(s.problem, s.beams, s.price)).problem;
}

struct CliRun {
  int code = -1;
  std::string out;
};

// `isac ARGS` with stdout and stderr captured through a file next to `dir`.
CliRun run_isac(const std::string& args, const std::filesystem::path& dir) {
  const std::filesystem::path log = dir / "isac.log";
  const int status =
      std::system((std::string(ISAC_BINARY) + " " + args + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1,
           std::string(std::istreambuf_iterator<char>(in), {})};
  return r;
}

}  // namespace

TEST_CASE("conic steps match csdp on random realizations", "[beamforming][csdp]") {
  int compared = 0;
  for (int r = 0; r < 4; ++r) {
    const test::Case c = test::make_case(test::small_params(3), 10 + r);
    for (StepKind step : {StepKind::comm, StepKind::sensing}) {
      for (const test::StepState& s : test::collect_states(c, 3, step, {r % 3})) {
        if (s.iteration == 1) continue;  // iterations 0 and 2
        const conic::ConicProblem program = program_of(s, step);
        const double ours = test::solve_tight(program);
        // Our solver on the real embedding too: the SDPA form is the same problem.
        const conic::SdpaProblem sdpa = step_sdpa(program);
        const double embedded = test::solve_tight(conic::to_conic(sdpa, false));
        const double csdp = test::csdp_objective(sdpa, "step" + std::to_string(compared));
        INFO("realization " << 10 + r << " step " << (step == StepKind::comm ? "comm" : "sensing")
                            << " iteration " << s.iteration << " slot " << s.slot);
        CHECK(test::relative_error(ours, csdp) < 1e-6);
        CHECK(test::relative_error(embedded, csdp) < 1e-6);
        ++compared;
      }
    }
  }
  CHECK(compared == 4 * 2 * 2);
}

TEST_CASE("isac bf export-sdp writes the step that csdp and isac sdp agree on",
          "[beamforming][cli]") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("isac_bf_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string job = (dir / "job.toml").string();
  std::ofstream(job) << "realizations = 3\nseed = 7\nalgorithms = [\"bfwot\"]\n"
                        "slots = 4\nhorizon = 4\nstart = [250, 250, 150]\nend = [310, 250, 150]\n"
                        "crb_threshold = [1e-6, 5e-6]\n";
  for (const char* step : {"comm", "sensing"}) {
    const std::string out = (dir / (std::string(step) + ".dat-s")).string();
    const CliRun r = run_isac("bf export-sdp --job " + job +
                                  " --point 1 --realization 2 --slot 3 "
                                  "--iteration 1 --step " +
                                  step + " -o " + out,
                              dir);
    INFO(r.out);
    REQUIRE(r.code == 0);
    const double csdp = test::csdp_objective_of_file(out);
    const conic::SdpaProblem sdpa = conic::read_sdpa(out);
    // Read back, the real embedding is detected as native Hermitian blocks.
    const conic::ConicProblem native = conic::to_conic(sdpa);
    CHECK(!native.cone.hpsd.empty());
    CHECK(native.cone.psd.size() == (std::string(step) == "comm" ? native.cone.hpsd.size() : 0u));
    CHECK(test::relative_error(test::solve_tight(native), csdp) < 1e-6);
  }
  for (const std::string bad :
       {"--step both", "--point 9", "--realization 3", "--slot 4", "--iteration -1", "--bogus 1"}) {
    const CliRun r = run_isac(
        "bf export-sdp --job " + job + " -o " + (dir / "x.dat-s").string() + " " + bad, dir);
    INFO(bad << ": " << r.out);
    CHECK(r.code == 2);
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
    CHECK(r.out.rfind("isac: error: ", 0) == 0);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the real embedding refuses Hermitian blocks whose real rows exceed int", "[csdp]") {
  // 40000^2 Hermitian rows fit in int; the embedding's order 80000 needs
  // 3200040000 rows.
  conic::ConicProblem p;
  p.cone.hpsd = {40000};
  p.a = conic::SparseMatrix(1600000000, 1);
  p.a.makeCompressed();
  CHECK_THROWS_WITH(embed_hermitian_blocks(p), Catch::Matchers::Contains("3200040000 rows"));
}
