// libFuzzer target: the results-file reader on damaged files. A small valid
// file is made once; each input is a list of edits (set a value, change a
// dataset's length, delete a dataset: what a user can do with h5py, see
// tests/engine/io/results_damage.hpp) applied to a fresh copy, which is then
// opened, checked, summarized, exported, read job by job and resumed. Every
// step must succeed or throw std::invalid_argument with one line.
//
// The edits go through the HDF5 library rather than flipping bytes of the
// file: our code is what is under test, and libhdf5's own parser (not built
// with the sanitizers here) is not.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/io/results_csv.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/io/results_summary.hpp"
#include "engine/sweep/job_file.hpp"
#include "engine/sweep/scheduler.hpp"
#include "fuzz/fuzz_support.hpp"
#include "tests/engine/io/results_damage.hpp"

namespace {

namespace fs = std::filesystem;
using namespace isac;

// Two points of different shapes (4 and 5 slots), three realizations, the
// one algorithm cheap enough to run at the fuzzer's start under the
// sanitizers.
const char* kJob =
    "realizations = 3\nseed = 4\nslots = [4, 5]\nhorizon = 5\nend = [60, 250, 150]\n"
    "algorithms = [\"fixed\"]\n";

struct Base {
  fs::path dir;
  std::string original;
  std::string copy;
  params::SweepPlan plan;
  std::vector<std::string> datasets;
};

Base make_base() {
  Base b;
  b.dir = fs::temp_directory_path() / ("isac_fuzz_results_" + std::to_string(getpid()));
  fs::create_directories(b.dir);
  b.original = (b.dir / "original.h5").string();
  b.copy = (b.dir / "edited.h5").string();
  b.plan = sweep::parse_job_file(kJob, "fuzz.toml", catalog::algorithm_names());
  io::ResultsFile file = io::ResultsFile::create(b.original, b.plan, "fuzz", true);
  std::vector<io::JobRecord> records;
  for (std::size_t i = 0; i < b.plan.job_count(); ++i) {
    records.emplace_back(i, sweep::run_job(b.plan, i));
  }
  file.write(records);
  file.close();
  b.datasets = io::test::results_dataset_names(b.original);
  return b;
}

// Removes the scratch directory when the fuzzer exits.
struct RemoveAtExit {
  fs::path dir;
  ~RemoveAtExit() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

const Base& base() {
  static const Base b = make_base();
  static const RemoveAtExit cleanup{b.dir};
  return b;
}

// One edit: 12 bytes (operation, dataset, a 16-bit count, a 64-bit value).
// A dataset an earlier edit deleted is gone for the later ones, as in h5py.
void apply(const Base& b, const std::uint8_t* edit, std::set<std::string>& deleted) {
  const std::string& name = b.datasets[edit[1] % b.datasets.size()];
  if (deleted.count(name) != 0) return;
  std::uint16_t count = 0;
  double value = 0;
  std::memcpy(&count, edit + 2, sizeof count);
  std::memcpy(&value, edit + 4, sizeof value);
  switch (edit[0] % 4) {
    case 0:
      io::test::set_value(b.copy, name, count, value);
      break;
    case 1:
      io::test::set_value(b.copy, name, count % 64, static_cast<double>(count >> 6));
      break;
    case 2:
      io::test::resize_rows(b.copy, name, count % 512);
      break;
    default:
      io::test::delete_dataset(b.copy, name);
      deleted.insert(name);
      break;
  }
}

void read_everything(const Base& b) {
  {
    const io::ResultsReader reader(b.copy);
    io::summary_to_json(io::summarize(reader), b.copy).dump();
    std::ostringstream csv;
    io::write_results_csv(reader, csv);
    for (std::size_t i = 0; i < reader.job_count(); ++i) reader.job(i);
  }
  io::ResultsFile file = io::ResultsFile::resume(b.copy, b.plan);
  file.close();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Base& b = base();
  fs::copy_file(b.original, b.copy, fs::copy_options::overwrite_existing);
  std::set<std::string> deleted;
  for (std::size_t at = 0; at + 12 <= size && at < 12 * 16; at += 12) apply(b, data + at, deleted);
  isac::fuzz::expect_bad_input_only([&] { read_everything(b); });
  return 0;
}
