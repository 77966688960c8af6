// libFuzzer target: `isac merge` on a damaged shard. The first byte picks
// the shard of two; the rest is a list of raw byte edits (results_base.hpp)
// applied to a copy of it. The shards are then checked and merged: every
// step must succeed (and the merged file read back) or throw
// std::invalid_argument with one line, with no merged file left behind.
// check_shards runs each shard's checks in a child first
// (engine/io/results_check.hpp): a shard on which libhdf5 crashes is a
// refusal there, and a crash in this process after that check passed is a
// finding.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "engine/io/results_merge.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/io/results_summary.hpp"
#include "fuzz/fuzz_support.hpp"
#include "fuzz/results_base.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace isac;
  namespace fs = std::filesystem;
  if (size == 0) return 0;
  const fuzz::ResultsBase& b = fuzz::results_base("merge");
  const std::size_t damaged = data[0] % b.shards.size();
  std::vector<std::string> shards = b.shards;
  shards[damaged] = (b.dir / "damaged.h5").string();
  fuzz::copy_with_flips(b.shards[damaged], shards[damaged], data + 1, size - 1, 64);
  const std::string out = (b.dir / "merged.h5").string();
  std::error_code ignored;
  fs::remove(out, ignored);
  bool merged = false;
  fuzz::expect_bad_input_only([&] {
    const io::MergeOptions options;
    merged = io::write_merged(out, io::check_shards(shards, options), b.plan, "fuzz", options);
    io::summarize(io::ResultsReader(out));
  });
  if (!merged && fs::exists(out)) {
    std::fprintf(stderr, "a refused merge left %s behind\n", out.c_str());
    std::abort();
  }
  return 0;
}
