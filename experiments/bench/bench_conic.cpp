// Benchmark of the conic solver against the csdp binary on the same files, in
// the same run: SDPLIB, random instances shaped like the ISAC per-slot
// communication step, warm starts, and batched throughput on 1 and 2 threads.
//
//   build/bench_conic isac [COUNT]     ISAC-shaped instances, default and large shapes
//   build/bench_conic warm [COUNT]     only the warm-start part of `isac`
//   build/bench_conic shapes [COUNT]   five other ISAC shapes (U, M, users), as `isac`
//   build/bench_conic sdplib [--eps E] [--limit S] [NAMES]  SDPLIB (data/sdplib, from the
//   repository root) build/bench_conic batch [COUNT]    same-sparsity batch on 1 and 2 threads
//   build/bench_conic write [COUNT] [PREFIX]  write ISAC-shaped .dat-s files
//
// The ISAC modes time each instance BENCH_RUNS times (default 3) on each
// side, the csdp processes first and then fresh solvers back to back, and
// report the medians of each side's best run, then of the first runs alone
// (ours right after a csdp process, with cold caches).
//
// Environment: BENCH_BLOCK_ROWS=N sets Settings::refine_max_block_rows (the
// refinement's block limit), BENCH_TRIGGER=X and BENCH_GAIN=X its
// refine_trigger and refine_gain; BENCH_TRACE=1 prints each warm and cold solve of
// the warm-start part, and the refinement's steps.
#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "solvers/conic/sdpa_format.hpp"
#include "solvers/conic/sdpa_solve.hpp"
#include "solvers/conic/solver.hpp"

namespace {

using namespace isac::conic;
using Clock = std::chrono::steady_clock;

struct Shape {
  const char* name;
  int uavs;
  int antennas;
  std::vector<int> users;  // per UAV
};

// The real embedding [[A, -B], [B, A]] of the Hermitian matrix A + iB.
Eigen::MatrixXd embed(const Eigen::MatrixXcd& h) {
  const int n = static_cast<int>(h.rows());
  Eigen::MatrixXd e(2 * n, 2 * n);
  e << h.real(), -h.imag(), h.imag(), h.real();
  return e;
}

void add_block(SdpaProblem& p, int matrix, int block, const Eigen::MatrixXd& f) {
  for (int col = 0; col < f.cols(); ++col)
    for (int row = 0; row <= col; ++row)
      if (f(row, col) != 0.0) p.entries.push_back({matrix, block, row, col, f(row, col)});
}

// The shape of the fractional-programming communication step in SDPA's (D)
// form: max sum_v 2 psi_v t_v - psi_v^2 sum_v' tr(H_{v,u(v')} G_v') subject to
// [[a_v, t_v], [t_v, 1]] psd, a_v = k_v tr(H_v G_v), sum_{v of u} tr G_v <= P,
// G_v psd (each the real embedding of an M x M Hermitian block).
//
// With change > 0 the fractional-programming weights psi_v and k_v are
// multiplied by (1 + change * N(0, 1)) drawn from `perturbation`: the next
// iteration of the same slot, with the same sparsity.
SdpaProblem isac_shaped(const Shape& shape, std::mt19937& rng, double change = 0.0,
                        std::mt19937* perturbation = nullptr) {
  std::normal_distribution<double> g;
  auto jitter = [&] { return change > 0.0 ? 1.0 + change * g(*perturbation) : 1.0; };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int users = 0;
  std::vector<int> owner;
  for (int u = 0; u < shape.uavs; ++u)
    for (int k = 0; k < shape.users[u]; ++k, ++users) owner.push_back(u);
  const int m_ant = shape.antennas;
  // Channel of user v from UAV u, with a gain spread of about 10 dB.
  std::vector<std::vector<Eigen::VectorXcd>> h(users, std::vector<Eigen::VectorXcd>(shape.uavs));
  for (int v = 0; v < users; ++v)
    for (int u = 0; u < shape.uavs; ++u) {
      const double gain = std::sqrt((u == owner[v] ? 1.0 : 0.2) * std::pow(10.0, unit(rng) - 0.5));
      h[v][u] = Eigen::VectorXcd::NullaryExpr(
          m_ant, [&] { return std::complex<double>(g(rng), g(rng)) * (gain / std::sqrt(2.0)); });
    }
  SdpaProblem p;
  p.m = 2 * users + shape.uavs;
  for (int v = 0; v < users; ++v) p.blocks.push_back(2 * m_ant);
  for (int v = 0; v < users; ++v) p.blocks.push_back(2);
  p.blocks.push_back(-shape.uavs);
  p.c = Eigen::VectorXd::Zero(p.m);
  const int lp_block = 2 * users;
  for (int v = 0; v < users; ++v) {
    const double k = (1.0 + 2.0 * unit(rng)) * jitter();
    const Eigen::MatrixXcd hv = h[v][owner[v]] * h[v][owner[v]].adjoint();
    add_block(p, 1 + v, v, 0.5 * k * embed(hv));
    p.entries.push_back({1 + v, users + v, 0, 0, -1.0});
    p.entries.push_back({1 + users + v, users + v, 1, 1, 1.0});
    p.c[users + v] = 1.0;
  }
  for (int u = 0; u < shape.uavs; ++u) {
    for (int v = 0; v < users; ++v)
      if (owner[v] == u)
        add_block(p, 1 + 2 * users + u, v, 0.5 * Eigen::MatrixXd::Identity(2 * m_ant, 2 * m_ant));
    p.entries.push_back({1 + 2 * users + u, lp_block, u, u, 1.0});
    p.c[2 * users + u] = 1.0;
  }
  std::vector<double> psi(users);
  for (int v = 0; v < users; ++v) psi[v] = (0.5 + 1.5 * unit(rng)) * jitter();
  for (int w = 0; w < users; ++w) {
    Eigen::MatrixXcd interference = Eigen::MatrixXcd::Zero(m_ant, m_ant);
    for (int v = 0; v < users; ++v)
      interference += psi[v] * psi[v] * h[v][owner[w]] * h[v][owner[w]].adjoint();
    add_block(p, 0, w, -0.5 * embed(interference));
    p.entries.push_back({0, users + w, 0, 1, psi[w]});
  }
  return p;
}

struct CsdpRun {
  double objective = NAN;
  double ms = NAN;
  int code = -1;
};

CsdpRun run_csdp(const std::string& path) {
  CsdpRun r;
  const auto start = Clock::now();
  FILE* pipe = ::popen(("/usr/bin/csdp " + path + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 512> buf{};
  const std::string key = "Primal objective value:";
  while (std::fgets(buf.data(), buf.size(), pipe)) {
    const std::string line(buf.data());
    const auto at = line.find(key);
    if (at != std::string::npos) r.objective = std::stod(line.substr(at + key.size()));
  }
  const int status = ::pclose(pipe);
  r.ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double relative(double a, double b) {
  return std::abs(a - b) / std::max(1.0, std::abs(b));
}

Settings bench_settings(double eps) {
  Settings s;
  s.eps_abs = s.eps_rel = eps;
  if (const char* v = std::getenv("BENCH_BLOCK_ROWS")) s.refine_max_block_rows = std::atoi(v);
  if (const char* v = std::getenv("BENCH_TRIGGER")) s.refine_trigger = std::atof(v);
  if (const char* v = std::getenv("BENCH_GAIN")) s.refine_gain = std::atof(v);
  return s;
}

// Runs per ISAC instance, for both solvers; each side's time is its best run
// (the machine is shared: single runs move by +-20% within minutes).
int timing_runs() {
  const char* v = std::getenv("BENCH_RUNS");
  return v ? std::max(1, std::atoi(v)) : 3;
}

std::string temp_path(const std::string& tag) {
  return (std::filesystem::temp_directory_path() /
          ("bench_conic_" + tag + "_" + std::to_string(::getpid()) + ".dat-s"))
      .string();
}

const Shape kDefault{"default U=3 M=3 V=3+4+5", 3, 3, {3, 4, 5}};
const Shape kLarge{"large U=5 M=8 V=5x6", 5, 8, {6, 6, 6, 6, 6}};

// Other shapes of the same program, between and around the two above: the
// solver must not depend on the shapes it was tuned on.
const std::vector<Shape> kOtherShapes{{"U=2 M=2 V=2+2", 2, 2, {2, 2}},
                                      {"U=2 M=4 V=3+3", 2, 4, {3, 3}},
                                      {"U=3 M=5 V=4+4+4", 3, 5, {4, 4, 4}},
                                      {"U=4 M=4 V=2+3+4+5", 4, 4, {2, 3, 4, 5}},
                                      {"U=4 M=6 V=4x5", 4, 6, {5, 5, 5, 5}}};

void bench_isac(int count, double eps, const std::vector<Shape>& shapes) {
  std::printf("ISAC-shaped instances, eps %.0e, %d per shape\n", eps, count);
  for (const Shape& shape : shapes) {
    std::mt19937 rng(12345);
    std::vector<double> ours, csdp, ours_first, csdp_first, iters, worst;
    int solved = 0, within = 0;
    for (int i = 0; i < count; ++i) {
      const SdpaProblem sdpa = isac_shaped(shape, rng);
      const std::string path = temp_path("isac");
      write_sdpa(sdpa, path);
      const ConicProblem prob = to_conic(sdpa);
      // The csdp process timing_runs() times, then as many fresh solvers
      // (setup + solve) back to back, as a sweep runs them: the first of
      // ours starts right after a csdp process, as in a single run.
      double ours_best = INFINITY, csdp_best = INFINITY;
      CsdpRun ref;
      for (int run = 0; run < timing_runs(); ++run) {
        const CsdpRun r = run_csdp(path);
        csdp_best = std::min(csdp_best, r.ms);
        if (run == 0) {
          ref = r;
          csdp_first.push_back(r.ms);
        }
      }
      for (int run = 0; run < timing_runs(); ++run) {
        Solver solver;
        solver.setup(prob, bench_settings(eps));
        const Summary& s = solver.solve();
        const double ms = s.setup_ms + s.solve_ms;
        ours_best = std::min(ours_best, ms);
        if (run > 0) continue;
        ours_first.push_back(ms);
        const double objective = 0.5 * (s.primal_objective + s.dual_objective);
        const double err = relative(objective, ref.objective);
        solved += s.status == Status::solved;
        within += err <= 1e-6;
        iters.push_back(s.iterations);
        worst.push_back(err);
      }
      std::filesystem::remove(path);
      ours.push_back(ours_best);
      csdp.push_back(csdp_best);
    }
    const double ours_med = median(ours), csdp_med = median(csdp);
    std::printf(
        "  %-26s m=%d: solved %d/%d, within 1e-6 of csdp %d/%d (worst %.1e), median %.3f ms "
        "(setup+solve), %g iterations; csdp %.1f ms whole process; ratio %.1fx "
        "[best of %d runs each; first runs: %.3f ms, csdp %.1f ms, %.1fx]\n",
        shape.name,
        2 *
                [&] {
                  int v = 0;
                  for (int k : shape.users) v += k;
                  return v;
                }() +
            shape.uavs,
        solved, count, within, count, *std::max_element(worst.begin(), worst.end()), ours_med,
        median(iters), csdp_med, csdp_med / ours_med, timing_runs(), median(ours_first),
        median(csdp_first), median(csdp_first) / median(ours_first));
  }
}

// One warm re-solve of `next` after a solve of `prob`, with and without the
// Newton refinement, against cold solves of `next` (with and without).
struct WarmTrial {
  Summary warm, cold;
};

WarmTrial warm_trial(const ConicProblem& prob, const ConicProblem& next, Settings settings) {
  WarmTrial trial;
  Solver solver;
  solver.setup(prob, settings);
  solver.solve();
  solver.update_matrix(next.a);
  solver.update_b(next.b);
  solver.update_c(next.c);
  settings.warm_start = true;
  settings.verbose = std::getenv("BENCH_TRACE") != nullptr;
  solver.update_settings(settings);
  trial.warm = solver.solve();
  settings.warm_start = settings.verbose = false;
  Solver cold;
  cold.setup(next, settings);
  trial.cold = cold.solve();
  return trial;
}

void bench_warm(int count, double eps, double change) {
  std::printf(
      "Warm start after a %.0e relative change of the weights psi, k (default shape, same "
      "sparsity: update_matrix/update_b/update_c, then a warm solve)\n",
      change);
  for (const bool refine : {true, false}) {
    std::vector<double> iterations, time, steps, warm_ms, cold_ms;
    for (int i = 0; i < count; ++i) {
      std::mt19937 rng(777 + i), again(777 + i), perturbation(5 + i);
      const ConicProblem prob = to_conic(isac_shaped(kDefault, rng));
      const ConicProblem next = to_conic(isac_shaped(kDefault, again, change, &perturbation));
      Settings settings = bench_settings(eps);
      if (!refine) settings.refine_steps = 0;
      const WarmTrial t = warm_trial(prob, next, settings);
      if (std::getenv("BENCH_TRACE")) {
        std::printf("    warm: %s\n", t.warm.brief().c_str());
        std::printf("    cold: %s\n", t.cold.brief().c_str());
      }
      iterations.push_back(static_cast<double>(t.warm.iterations) / t.cold.iterations);
      time.push_back(t.warm.solve_ms / (t.cold.setup_ms + t.cold.solve_ms));
      steps.push_back(t.warm.refinement_steps);
      warm_ms.push_back(t.warm.solve_ms);
      cold_ms.push_back(t.cold.setup_ms + t.cold.solve_ms);
    }
    std::printf(
        "  %-18s median warm/cold: iterations %.2f (max %.2f), time %.2f (max %.2f); "
        "median warm %.3f ms (%g Newton steps), cold %.3f ms; %d instances\n",
        refine ? "with refinement" : "without refinement", median(iterations),
        *std::max_element(iterations.begin(), iterations.end()), median(time),
        *std::max_element(time.begin(), time.end()), median(warm_ms), median(steps),
        median(cold_ms), count);
  }
}

void bench_batch(int count, double eps) {
  std::printf("Batch of %d same-sparsity default-shape problems\n", count);
  std::mt19937 rng(99);
  const SdpaProblem first = isac_shaped(kDefault, rng);
  std::vector<ConicProblem> problems;
  for (int i = 0; i < count; ++i) problems.push_back(to_conic(isac_shaped(kDefault, rng)));
  // All share the first problem's pattern only if the entries coincide; the
  // generator always writes the same positions, so one analysis serves all.
  Solver reference;
  reference.setup(problems[0], bench_settings(eps));
  const auto symbolic = reference.symbolic();
  double base_ms = 0.0;
  for (int threads : {1, 2}) {
    const auto start = Clock::now();
    int solved = 0;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4) reduction(+ : solved)
    for (int i = 0; i < count; ++i) {
      Solver solver;
      solver.setup(problems[i], bench_settings(eps), symbolic);
      solved += solver.solve().status == Status::solved;
    }
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (threads == 1) base_ms = ms;
    std::printf("  %d thread(s): %.1f ms, %.0f problems/s, solved %d/%d, speed-up %.2fx\n", threads,
                ms, 1e3 * count / ms, solved, count, base_ms / ms);
  }
  (void)first;
}

// SDPLIB's published optima (data/sdplib/README.md, the SDPLIB table column;
// some have only 1-5 significant digits).
double sdplib_table_optimum(const std::string& name) {
  static const std::map<std::string, double> table = {
      {"arch0", 5.66517e-01},     {"control1", 1.778463e+01}, {"control2", 8.300000e+00},
      {"control3", 1.363327e+01}, {"gpp100", -4.49435e+01},   {"gpp124-1", -7.3431e+00},
      {"hinf1", 2.0326e+00},      {"hinf12", 2e-1},           {"hinf2", 1.0967e+01},
      {"mcp100", 2.261574e+02},   {"mcp124-1", 1.419905e+02}, {"mcp250-1", 3.172643e+02},
      {"qap5", -4.360e+02},       {"qap6", -3.8144e+02},      {"ss30", 2.02395e+01},
      {"theta1", 2.300000e+01},   {"theta2", 3.287917e+01},   {"truss1", -8.999996e+00},
      {"truss2", -1.233804e+02},  {"truss3", -9.109996e+00},  {"truss4", -9.009996e+00},
      {"truss5", -1.326357e+02}};
  const auto at = table.find(name);
  return at == table.end() ? NAN : at->second;
}

void bench_sdplib(const std::vector<std::string>& names, double eps, double limit_s) {
  std::printf("SDPLIB, eps %.0e, time limit %.0f s\n", eps, limit_s);
  for (const std::string& name : names) {
    const std::string path = std::string("data/sdplib/") + name + ".dat-s";
    const CsdpRun ref = run_csdp(path);
    Settings settings = bench_settings(eps);
    settings.time_limit_s = limit_s;
    // As `isac sdp` runs it: with the facial reduction presolve.
    const SdpaSolve run = solve_sdpa(read_sdpa(path), settings);
    const Summary& s = run.summary;
    const double objective = 0.5 * (s.primal_objective + s.dual_objective);
    std::printf(
        "  %-9s %-10s obj %.10g  csdp %.10g  rel %.1e  table rel %.1e  iters %6d (%d ipm)"
        "  ours %9.1f ms  csdp %8.1f ms  %-14s (presolve: %d dropped, %d combined)\n",
        name.c_str(), to_string(s.status).c_str(), objective, ref.objective,
        relative(objective, ref.objective), relative(objective, sdplib_table_optimum(name)),
        s.iterations, s.interior_point_iterations, s.setup_ms + s.solve_ms, ref.ms,
        to_string(s.phase).c_str(), run.reduced_constraints, run.combined_certificates);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "isac";
  const double eps = 1e-7;
  if (mode == "isac") {
    const int count = argc > 2 ? std::atoi(argv[2]) : 41;
    bench_isac(count, eps, {kDefault, kLarge});
    for (double change : {1e-2, 1e-3, 1e-4}) bench_warm(std::min(count, 21), eps, change);
  } else if (mode == "shapes") {
    bench_isac(argc > 2 ? std::atoi(argv[2]) : 11, eps, kOtherShapes);
  } else if (mode == "warm") {
    const int count = argc > 2 ? std::atoi(argv[2]) : 21;
    for (double change : {1e-2, 1e-3, 1e-4}) bench_warm(count, eps, change);
  } else if (mode == "write") {
    // Writes ISAC-shaped instances as .dat-s files for other solvers.
    const int count = argc > 2 ? std::atoi(argv[2]) : 5;
    const std::string prefix = argc > 3 ? argv[3] : "isac";
    std::vector<std::pair<const Shape*, std::string>> shapes{{&kDefault, "default"},
                                                             {&kLarge, "large"}};
    for (const Shape& other : kOtherShapes) {
      // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive)
      // on "U" + std::string.
      std::string tag = "U";
      tag += std::to_string(other.uavs);
      tag += 'M';
      tag += std::to_string(other.antennas);
      shapes.emplace_back(&other, tag);
    }
    for (const auto& [shape, tag] : shapes) {
      std::mt19937 rng(12345);
      for (int i = 0; i < count; ++i)
        write_sdpa(isac_shaped(*shape, rng),
                   prefix + "_" + tag + "_" + std::to_string(i) + ".dat-s");
    }
  } else if (mode == "batch") {
    bench_batch(argc > 2 ? std::atoi(argv[2]) : 400, eps);
  } else if (mode == "sdplib") {
    // Optional leading --eps E (default 1e-6: the criterion is the objective
    // within 1e-5) and --limit SECONDS (default 55).
    int first = 2;
    double sdplib_eps = 1e-6, limit_s = 55.0;
    while (first + 1 < argc &&
           (std::string(argv[first]) == "--eps" || std::string(argv[first]) == "--limit")) {
      (std::string(argv[first]) == "--eps" ? sdplib_eps : limit_s) = std::atof(argv[first + 1]);
      first += 2;
    }
    std::vector<std::string> names(argv + first, argv + argc);
    if (names.empty())
      names = {"arch0",  "control1", "control2", "control3", "gpp100",   "gpp124-1",
               "hinf1",  "hinf2",    "mcp100",   "mcp124-1", "mcp250-1", "qap5",
               "qap6",   "ss30",     "theta1",   "theta2",   "truss1",   "truss2",
               "truss3", "truss4",   "truss5",   "hinf12"};
    bench_sdplib(names, sdplib_eps, limit_s);
  } else {
    std::fprintf(stderr, "usage: bench_conic isac|batch|sdplib [...]\n");
    return 2;
  }
  return 0;
}
