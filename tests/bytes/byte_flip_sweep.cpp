// The byte-flip sweep: a small valid results file (two jobs run for real),
// each selected byte flipped (XOR 0xFF) in a fresh copy, and the CLI's
// readers run on the copy in a forked child per offset (fuzz/results_readers.hpp:
// open, summary, export, every job, resume). Every child must end by itself
// with the file read or refused in one line and, if resume refused it, the
// file unchanged; a child killed by a signal is a failure, reported with its
// offset. In-process children, not `isac` runs: exec'ing isac-results costs
// about 25 ms (libhdf5 loads libcurl and more), a fork a fraction of that.
//
//   test_byte_flips [--stride K] [--sample S] [--jobs J] [--dir DIR]
// --stride K: every byte of HDF5's structures, but only every K-th byte of
// the datasets' rows (raw data, where a flip is a wrong number); 1 (the
// default) is every offset. --sample S: only every S-th of those (to
// measure). --jobs: children at a time (2). --dir: where
// the copies go (/dev/shm if it exists: a tmpfs, so no disk is written).
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/sweep/job_file.hpp"
#include "fuzz/results_base.hpp"
#include "fuzz/results_readers.hpp"
#include "tests/bytes/raw_ranges.hpp"

namespace {

namespace fs = std::filesystem;
using namespace isac;

// Two realizations of one 4-slot point: the smallest sweep whose per-job
// arrays have offsets past 0, with the cheapest algorithm.
const char* kJob =
    "realizations = 2\nseed = 4\nslots = [4]\nhorizon = 5\nend = [60, 250, 150]\n"
    "algorithms = [\"fixed\"]\n";

constexpr int kRead = 0;
constexpr int kRefused = 3;
// Refused because the isolated check's child died or ran out of a limit: a
// file on which libhdf5 itself would have crashed this process.
constexpr int kRefusedByChild = 4;

struct Options {
  std::size_t stride = 1;
  std::size_t sample = 1;
  int jobs = 2;
  fs::path dir = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--stride") {
      o.stride = std::max<std::size_t>(1, std::stoul(argv[i + 1]));
    } else if (flag == "--sample") {
      o.sample = std::max<std::size_t>(1, std::stoul(argv[i + 1]));
    } else if (flag == "--jobs") {
      o.jobs = std::max(1, std::stoi(argv[i + 1]));
    } else if (flag == "--dir") {
      o.dir = argv[i + 1];
    } else {
      std::fprintf(stderr,
                   "usage: test_byte_flips [--stride K] [--sample S] [--jobs J] [--dir DIR]\n");
      std::exit(64);
    }
  }
  return o;
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Every offset outside the rows, and every `stride`-th one inside them; of
// those, every `sample`-th (for measuring).
std::vector<std::size_t> offsets_to_flip(std::size_t size, std::size_t stride, std::size_t sample,
                                         const std::vector<bytes::ByteRange>& rows) {
  std::vector<bool> in_rows(size, false);
  for (const bytes::ByteRange& r : rows) {
    for (std::uint64_t at = r.begin; at < r.end && at < size; ++at) in_rows[at] = true;
  }
  std::vector<std::size_t> offsets;
  for (std::size_t at = 0; at < size; ++at) {
    if ((!in_rows[at] || at % stride == 0) && at % sample == 0) offsets.push_back(at);
  }
  return offsets;
}

fs::path copy_path(const fs::path& dir, std::size_t offset) {
  return dir / ("flip_" + std::to_string(offset) + ".h5");
}

void remove_copy(const fs::path& copy) {
  std::error_code ignored;
  fs::remove(copy, ignored);
  fs::remove(copy.string() + ".isac-lock", ignored);
}

// The child: never returns, and leaves with _exit so that nothing of the
// parent's (HDF5's state, stdio buffers) runs twice.
[[noreturn]] void flip_and_read(const std::string& base, std::size_t offset, const fs::path& copy,
                                const params::SweepPlan& plan) {
  std::string bytes = base;
  bytes[offset] = static_cast<char>(bytes[offset] ^ 0xFF);
  std::ofstream(copy, std::ios::binary | std::ios::trunc) << bytes;
  const fuzz::ReadOutcome outcome = fuzz::read_and_resume(copy.string(), plan);
  remove_copy(copy);
  const bool by_child = outcome.message.find(": is damaged: reading it ") != std::string::npos;
  if (by_child) std::printf("  offset %zu: %s\n", offset, outcome.message.c_str());
  std::fflush(nullptr);
  _exit(!outcome.refused ? kRead : by_child ? kRefusedByChild : kRefused);
}

struct Tally {
  std::size_t read = 0;
  std::size_t refused = 0;
  std::size_t by_child = 0;
  std::vector<std::string> failures;
};

void record(Tally& tally, std::size_t offset, int status) {
  if (WIFEXITED(status) && WEXITSTATUS(status) == kRead) {
    ++tally.read;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kRefused) {
    ++tally.refused;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kRefusedByChild) {
    ++tally.refused;
    ++tally.by_child;
  } else if (WIFSIGNALED(status)) {
    tally.failures.push_back("offset " + std::to_string(offset) + ": killed by signal " +
                             std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) +
                             ")");
  } else {
    tally.failures.push_back("offset " + std::to_string(offset) + ": exit status " +
                             std::to_string(WEXITSTATUS(status)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const params::SweepPlan plan =
      sweep::parse_job_file(kJob, "byte_flips.toml", catalog::algorithm_names());
  const fs::path dir = o.dir / ("isac_byte_flips_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path base_path = dir / "base.h5";
  fuzz::write_results(base_path.string(), plan, 0, plan.job_count(), io::FileOrigin());
  const std::string base = bytes_of(base_path);
  const std::vector<bytes::ByteRange> rows = bytes::raw_data_ranges(base_path.string());
  std::uint64_t row_bytes = 0;
  for (const bytes::ByteRange& r : rows) row_bytes += r.end - r.begin;
  std::printf("byte flips: a %zu-byte file, %llu bytes of it rows (raw data)\n", base.size(),
              static_cast<unsigned long long>(row_bytes));
  const std::vector<std::size_t> offsets = offsets_to_flip(base.size(), o.stride, o.sample, rows);

  const auto start = std::chrono::steady_clock::now();
  Tally tally;
  std::map<pid_t, std::size_t> running;
  const auto reap_one = [&] {
    int status = 0;
    const pid_t pid = ::wait(&status);
    if (pid < 0) return;
    record(tally, running[pid], status);
    remove_copy(copy_path(dir, running[pid]));
    running.erase(pid);
  };
  std::fflush(nullptr);
  for (const std::size_t offset : offsets) {
    while (static_cast<int>(running.size()) >= o.jobs) reap_one();
    const pid_t pid = ::fork();
    if (pid < 0) {
      std::perror("fork");
      return 1;
    }
    if (pid == 0) flip_and_read(base, offset, copy_path(dir, offset), plan);
    running[pid] = offset;
  }
  while (!running.empty()) reap_one();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ignored;
  fs::remove_all(dir, ignored);

  std::printf(
      "byte flips: %zu of %zu offsets (rows every %zu, then every %zu-th), %zu read, %zu refused "
      "(%zu by the isolated check's child dying), %zu failed, in %.1f s (%.2f ms per offset per "
      "child, %d at a time)\n",
      offsets.size(), base.size(), o.stride, o.sample, tally.read, tally.refused, tally.by_child,
      tally.failures.size(), seconds, 1e3 * seconds * o.jobs / static_cast<double>(offsets.size()),
      o.jobs);
  for (const std::string& f : tally.failures) std::printf("  %s\n", f.c_str());
  return tally.failures.empty() ? 0 : 1;
}
