// libFuzzer target: the results readers on raw byte damage. Each input is a
// list of byte edits (results_base.hpp) applied to a copy of a small valid
// file, which is then opened, summarized, exported, read job by job and
// resumed. Every step must succeed or throw std::invalid_argument with one
// line, and a file resume refuses must be left as it was.
//
// Unlike fuzz_results_file, which edits through HDF5, this reaches HDF5's
// own parser with damaged structures: the checks made before HDF5 opens a
// file (engine/io/hdf5_structure.hpp) are what is under test.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "engine/io/results_csv.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/io/results_summary.hpp"
#include "fuzz/fuzz_support.hpp"
#include "fuzz/results_base.hpp"

namespace {

using namespace isac;

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::ResultsBase& b = fuzz::results_base("results_bytes");
  const std::string copy = (b.dir / "damaged.h5").string();
  fuzz::copy_with_flips(b.whole, copy, data, size, 64);
  fuzz::expect_bad_input_only([&] {
    const io::ResultsReader reader(copy);
    io::summary_to_json(io::summarize(reader), copy).dump();
    std::ostringstream csv;
    io::write_results_csv(reader, csv);
    for (std::size_t i = 0; i < reader.job_count(); ++i) reader.job(i);
  });
  const std::string before = bytes_of(copy);
  try {
    io::ResultsFile file = io::ResultsFile::resume(copy, b.plan);
    file.close();
  } catch (const std::invalid_argument& e) {
    if (bytes_of(copy) != before) {
      std::fprintf(stderr, "resume refused the file but changed it: %s\n", e.what());
      std::abort();
    }
    fuzz::expect_bad_input_only([&] { throw; });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a bad-input error (the CLI would exit 1): %s\n", e.what());
    std::abort();
  }
  return 0;
}
