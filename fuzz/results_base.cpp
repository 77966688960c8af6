#include "fuzz/results_base.hpp"

#include <unistd.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/io/results_file.hpp"
#include "engine/sweep/job_file.hpp"
#include "engine/sweep/scheduler.hpp"
#include "engine/sweep/shard_split.hpp"

namespace isac::fuzz {

namespace fs = std::filesystem;

namespace {

// Two points of different shapes (4 and 5 slots), three realizations, the
// one algorithm cheap enough to run at the fuzzer's start under the
// sanitizers.
const char* kJob =
    "realizations = 3\nseed = 4\nslots = [4, 5]\nhorizon = 5\nend = [60, 250, 150]\n"
    "algorithms = [\"fixed\"]\n";

struct RemoveAtExit {
  fs::path dir;
  ~RemoveAtExit() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

ResultsBase make_base(const char* name) {
  ResultsBase b;
  b.dir = fs::temp_directory_path() /
          ("isac_fuzz_" + std::string(name) + "_" + std::to_string(getpid()));
  fs::create_directories(b.dir);
  b.plan = sweep::parse_job_file(kJob, "fuzz.toml", catalog::algorithm_names());
  b.whole = (b.dir / "whole.h5").string();
  write_results(b.whole, b.plan, 0, b.plan.job_count(), io::FileOrigin());
  const sweep::ShardSplit split = sweep::split_shards(b.plan, 2);
  for (std::size_t k = 0; k < 2; ++k) {
    io::FileOrigin origin;
    origin.shard = {static_cast<std::int64_t>(k), 2, split.bounds[k], split.bounds[k + 1]};
    b.shards.push_back((b.dir / ("shard_" + std::to_string(k) + ".h5")).string());
    write_results(b.shards.back(), b.plan, split.bounds[k], split.bounds[k + 1], origin);
  }
  return b;
}

}  // namespace

void write_results(const std::string& path, const params::SweepPlan& plan, std::size_t begin,
                   std::size_t end, const io::FileOrigin& origin) {
  io::ResultsFile file = io::ResultsFile::create(path, plan, "fuzz", true, origin);
  std::vector<io::JobRecord> records;
  for (std::size_t i = begin; i < end; ++i) records.emplace_back(i, sweep::run_job(plan, i));
  file.write(records);
  file.close();
}

const ResultsBase& results_base(const char* name) {
  static const ResultsBase b = make_base(name);
  static const RemoveAtExit cleanup{b.dir};
  return b;
}

void copy_with_flips(const std::string& from, const std::string& to, const std::uint8_t* data,
                     std::size_t size, std::size_t most) {
  std::ifstream in(from, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  for (std::size_t at = 0, n = 0; at + 5 <= size && n < most && !bytes.empty(); at += 5, ++n) {
    std::uint32_t offset = 0;
    std::memcpy(&offset, data + at, sizeof offset);
    bytes[offset % bytes.size()] ^= static_cast<char>(data[at + 4]);
  }
  std::ofstream(to, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace isac::fuzz
