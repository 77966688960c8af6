// libFuzzer target: the results readers on raw byte damage. Each input is a
// list of byte edits (results_base.hpp) applied to a copy of a small valid
// file, which is then opened, summarized, exported, read job by job and
// resumed (results_readers.hpp): every step must succeed or throw
// std::invalid_argument with one line, and a file resume refuses must be
// left as it was.
//
// Unlike fuzz_results_file, which edits through HDF5, this reaches HDF5's
// own parser with damaged structures: the checks made before HDF5 opens a
// file (engine/io/hdf5_structure.hpp), and the isolated check
// (engine/io/results_check.hpp) that turns a crash inside libhdf5 into a
// refusal, are what is under test. A crash in that check's child is a
// refusal, not a finding; a crash in this process after the check passed is.
#include "fuzz/results_base.hpp"
#include "fuzz/results_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace isac;
  const fuzz::ResultsBase& b = fuzz::results_base("results_bytes");
  const std::string copy = (b.dir / "damaged.h5").string();
  fuzz::copy_with_flips(b.whole, copy, data, size, 64);
  fuzz::read_and_resume(copy, b.plan);
  return 0;
}
