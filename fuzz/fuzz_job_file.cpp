// libFuzzer target: the TOML job reader. Any input must give a plan or a
// std::invalid_argument (JobFileError, exit 2); anything else — another
// exception, a crash, ASan or UBSan — is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/sweep/job_file.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> known = isac::catalog::algorithm_names();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  isac::fuzz::expect_bad_input_only([&] { isac::sweep::parse_job_file(text, "fuzz.toml", known); },
                                    isac::fuzz::Lines::many);
  return 0;
}
