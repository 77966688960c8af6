// Whole-process time of commands, for the start-up benchmark of
// docs/performance.md ("Start-up"): each command is started N times, the
// commands taking turns so that a change in the machine's load falls on all
// of them alike; prints each command's median and fastest wall time (spawn
// to exit, as a shell sees it) and median CPU time (user + system of the
// child), and each median against the last command's.
//
//   build/bench_startup [-n N] 'COMMAND ARGS...' 'COMMAND ARGS...' ...
//
// Arguments are split at spaces; the program is looked up in PATH. The
// commands' output goes to /dev/null; a command that fails stops the bench.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

struct Sample {
  double wall_ms;
  double cpu_ms;
};

double now_ms() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double ms(const timeval& t) {
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) * 1e-3;
}

std::vector<std::string> split(const std::string& command) {
  std::istringstream in(command);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

Sample run_once(const std::vector<std::string>& words, const std::string& command) {
  std::vector<char*> argv;
  for (const std::string& w : words) argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const double start = now_ms();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    std::fprintf(stderr, "bench_startup: cannot start %s: %s\n", command.c_str(),
                 std::strerror(spawned));
    std::exit(1);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const double wall = now_ms() - start;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bench_startup: %s failed (status %d)\n", command.c_str(), status);
    std::exit(1);
  }
  return {wall, ms(usage.ru_utime) + ms(usage.ru_stime)};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 20;
  std::vector<std::string> commands;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "-n") == 0 && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else {
      commands.emplace_back(argv[i]);
    }
  }
  if (commands.empty()) {
    std::fprintf(stderr, "usage: bench_startup [-n N] 'COMMAND ARGS...'...\n");
    return 2;
  }
  std::vector<std::vector<std::string>> words;
  for (const std::string& c : commands) words.push_back(split(c));
  std::vector<std::vector<Sample>> samples(commands.size());
  for (std::size_t k = 0; k < commands.size(); ++k) run_once(words[k], commands[k]);  // warm
  for (int r = 0; r < runs; ++r)
    for (std::size_t k = 0; k < commands.size(); ++k)
      samples[k].push_back(run_once(words[k], commands[k]));

  std::printf("%d runs each, taking turns; wall = spawn to exit, cpu = user + system\n", runs);
  std::vector<double> medians;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    std::vector<double> wall, cpu;
    for (const Sample& s : samples[k]) {
      wall.push_back(s.wall_ms);
      cpu.push_back(s.cpu_ms);
    }
    medians.push_back(median(wall));
    std::printf("  %-48s median %6.2f ms  fastest %6.2f ms  cpu %6.2f ms\n", commands[k].c_str(),
                medians.back(), *std::min_element(wall.begin(), wall.end()), median(cpu));
  }
  if (commands.size() > 1) {
    std::printf("median wall time against the last command's:\n");
    for (std::size_t k = 0; k + 1 < commands.size(); ++k)
      std::printf("  %-48s %.2fx faster\n", commands[k].c_str(), medians.back() / medians[k]);
  }
  return 0;
}
