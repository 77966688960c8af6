// `isac sdp`: JSON output and the exit code of a malformed file.
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace {

struct Run {
  int code = -1;
  std::string out;
};

Run run(const std::string& args) {
  Run r;
  FILE* pipe = ::popen((std::string(ISAC_BINARY) + " " + args + " 2>&1").c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

TEST_CASE("isac sdp --json prints the documented keys", "[cli]") {
  const Run r = run("sdp " + std::string(ISAC_DATA_DIR) + "/sdplib/truss1.dat-s --json --eps 1e-8");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"status", "objective", "primal_objective", "dual_objective", "iterations", "setup_ms",
        "solve_ms", "primal_residual", "dual_residual", "gap", "reduced_constraints"})
    CHECK(j.contains(key));
  CHECK(j["status"] == "solved");
  CHECK(j["reduced_constraints"] == 0);
  // Solved within the first attempt: no search for combined certificates.
  CHECK(j["combined_certificates"] == 0);
  CHECK(j["objective"].get<double>() == Approx(-8.999996318723444).epsilon(1e-6));
}

TEST_CASE("isac sdp reports a malformed file with its line and exit code 2", "[cli]") {
  const auto path = std::filesystem::temp_directory_path() / "isac_conic_bad.dat-s";
  {
    std::ofstream out(path);
    out << "1\n1\n2\n1.0\n1 1 1 5 1.0\n";
  }
  const Run r = run("sdp " + path.string() + " --json");
  std::filesystem::remove(path);
  CHECK(r.code == 2);
  CHECK(r.out.find(":5:") != std::string::npos);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
}

TEST_CASE("isac sdp reduces gpp100's face unless --no-reduce", "[cli]") {
  const std::string file = std::string(ISAC_DATA_DIR) + "/sdplib/gpp100.dat-s";
  const Run reduced = run("sdp " + file + " --json --eps 1e-6");
  REQUIRE(reduced.code == 0);
  const auto j = nlohmann::json::parse(reduced.out);
  CHECK(j["reduced_constraints"] == 1);
  CHECK(j["status"] == "solved");
  CHECK(j["objective"].get<double>() == Approx(-44.94355092397264).epsilon(1e-5));
  // Without the presolve the same iteration budget leaves it far from solved.
  const Run plain = run("sdp " + file + " --json --eps 1e-6 --max-iters 1000 --no-reduce");
  REQUIRE(plain.code == 0);
  const auto k = nlohmann::json::parse(plain.out);
  CHECK(k["reduced_constraints"] == 0);
  CHECK(k["status"] != "solved");
}

TEST_CASE("isac sdp cuts qap6's face with a combined certificate after a first attempt", "[cli]") {
  const Run r = run("sdp " + std::string(ISAC_DATA_DIR) + "/sdplib/qap6.dat-s --json --eps 1e-6");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["combined_certificates"] == 1);
  CHECK(j["status"] == "solved");
  CHECK(j["iterations"].get<int>() > 1000);  // the first attempt's included
  CHECK(std::abs(j["objective"].get<double>() + 381.44) <= 0.005);
}
