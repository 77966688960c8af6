#include "fuzz/results_readers.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "engine/io/results_csv.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_provenance.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/io/results_summary.hpp"
#include "fuzz/fuzz_support.hpp"

namespace isac::fuzz {

namespace {

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

ReadOutcome read_and_resume(const std::string& path, const params::SweepPlan& plan) {
  ReadOutcome outcome;
  expect_bad_input_only([&] {
    try {
      const io::ResultsReader reader(path);
      io::summary_to_json(io::summarize(reader), path).dump();
      io::read_provenance(reader.hdf5_id(), reader.job_count(), reader.path());
      std::ostringstream csv;
      io::write_results_csv(reader, csv);
      for (std::size_t i = 0; i < reader.job_count(); ++i) reader.job(i);
    } catch (const std::invalid_argument& e) {
      outcome = {true, e.what()};
      throw;
    }
  });
  const std::string before = bytes_of(path);
  try {
    io::ResultsFile file = io::ResultsFile::resume(path, plan);
    file.close();
  } catch (const std::invalid_argument& e) {
    if (bytes_of(path) != before) {
      std::fprintf(stderr, "resume refused the file but changed it: %s\n", e.what());
      std::abort();
    }
    expect_bad_input_only([&] { throw; });
    if (!outcome.refused) outcome = {true, e.what()};
    return outcome;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a bad-input error (the CLI would exit 1): %s\n", e.what());
    std::abort();
  }
  return outcome;
}

}  // namespace isac::fuzz
