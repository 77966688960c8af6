// DDPG update throughput on the 3-UAV shapes (state 33, action 9, hidden
// 256-256, minibatch 32): a single agent on one thread, and 64 batched agents
// on one and two threads. Every heap allocation made during the timed loops is
// counted (malloc is interposed below) and must be zero.
//
//   bench_rl_update [--agents B] [--rounds R] [--single N] [--repeat K]
//
// Each case runs K times (default 5) and the fastest run is reported: on a
// shared machine the fastest run is the one least disturbed by others.
#include <malloc.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "rl/ddpg/ddpg_agents.hpp"

// The allocation counter has to be process-wide: it sees every malloc made by
// any library, which is the point. Counting is off outside the timed loops.
namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
void note_allocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  note_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  note_allocation();
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  note_allocation();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  note_allocation();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  note_allocation();
  *out = __libc_memalign(alignment, n);
  return *out ? 0 : 12;  // ENOMEM
}
}

namespace {

using isac::rl::DdpgAgents;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Measurement {
  double seconds = 0;
  double cpu_seconds = 0;
  long agent_updates = 0;
  long allocations = 0;
};

void fill_replay(DdpgAgents& agents, std::uint64_t seed) {
  isac::rl::Rng rng(seed, 99);
  Eigen::VectorXf o(agents.observation_size()), n(agents.observation_size()),
      a(agents.action_size());
  for (int b = 0; b < agents.agents(); ++b)
    for (int i = 0; i < agents.config().replay_size; ++i) {
      for (Eigen::Index k = 0; k < o.size(); ++k) o[k] = float(rng.uniform(-1, 1));
      for (Eigen::Index k = 0; k < n.size(); ++k) n[k] = float(rng.uniform(-1, 1));
      for (Eigen::Index k = 0; k < a.size(); ++k) a[k] = float(rng.uniform(-1, 1));
      agents.remember(b, o, a, rng.uniform(0, 10), n, false);
    }
}

Measurement run(int agents, int threads, int rounds) {
  isac::rl::DdpgConfig c;  // the paper's UAV defaults: buffer 1600, batch 32
  DdpgAgents d(33, 9, c, agents, 7);
  d.set_threads(threads);
  fill_replay(d, 7);
  for (int i = 0; i < 3; ++i) d.update();  // warm-up: thread pool, page faults
  g_allocations = 0;
  g_counting = true;
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < rounds; ++r) d.update();
  const auto t1 = std::chrono::steady_clock::now();
  const double c1 = cpu_seconds();
  g_counting = false;
  Measurement m;
  m.seconds = std::chrono::duration<double>(t1 - t0).count();
  m.cpu_seconds = c1 - c0;
  m.agent_updates = static_cast<long>(rounds) * agents;
  m.allocations = g_allocations.load();
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  int batched = 64, rounds = 30, single = 2000, repeat = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (k == "--agents")
      batched = v;
    else if (k == "--rounds")
      rounds = v;
    else if (k == "--single")
      single = v;
    else if (k == "--repeat")
      repeat = v;
    else {
      std::fprintf(stderr, "bench_rl_update: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (batched <= 0 || rounds <= 0 || single <= 0 || repeat <= 0) {
    std::fprintf(stderr, "bench_rl_update: counts must be positive\n");
    return 2;
  }
  const double flops = DdpgAgents(33, 9, isac::rl::DdpgConfig{}, 1, 0).update_flops();
  std::printf("DDPG update, state 33, action 9, hidden 256-256, batch 32: %.1f MFLOP\n",
              flops / 1e6);
  // Wall-clock rates are the figures; the CPU-time rate (agent-updates per
  // CPU-second) shows what a busy machine hides: it drops only if the code
  // itself gets slower, not when other processes take the cores.
  std::printf("%-22s %8s %12s %9s %8s %14s %12s\n", "case", "threads", "agent-upd/s", "ms/upd",
              "GFLOP/s", "upd/cpu-s", "allocations");
  struct Case {
    const char* name;
    int agents, threads, rounds;
  };
  const Case cases[] = {{"single agent", 1, 1, single},
                        {"batched agents", batched, 1, rounds},
                        {"batched agents", batched, 2, rounds}};
  double per_thread_rate[3] = {0, 0, 0};
  long total_allocations = 0;
  for (int i = 0; i < 3; ++i) {
    Measurement m = run(cases[i].agents, cases[i].threads, cases[i].rounds);
    for (int k = 1; k < repeat; ++k) {
      const Measurement again = run(cases[i].agents, cases[i].threads, cases[i].rounds);
      if (again.seconds < m.seconds) m.seconds = again.seconds;
      if (again.cpu_seconds < m.cpu_seconds) m.cpu_seconds = again.cpu_seconds;
      m.allocations += again.allocations;
    }
    const double rate = m.agent_updates / m.seconds;
    per_thread_rate[i] = rate;
    total_allocations += m.allocations;
    char label[64];
    std::snprintf(label, sizeof label, "%s (B=%d)", cases[i].name, cases[i].agents);
    std::printf("%-22s %8d %12.0f %9.3f %8.1f %14.0f %12ld\n", label, cases[i].threads, rate,
                1e3 * m.seconds / m.agent_updates * cases[i].threads, rate * flops / 1e9,
                m.agent_updates / m.cpu_seconds, m.allocations);
  }
  std::printf("2-thread speed-up of the batched agents: %.2fx\n",
              per_thread_rate[2] / per_thread_rate[1]);
  if (total_allocations != 0) {
    std::printf("FAIL: the update loop allocated on the heap\n");
    return 1;
  }
  return 0;
}
