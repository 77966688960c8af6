// libFuzzer target: the `isac eval` JSON reader and evaluation. Any input
// must give metrics or a std::invalid_argument (exit 2).
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/io/eval_json.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  isac::fuzz::expect_bad_input_only([&] {
    const nlohmann::json input = isac::io::parse_json_text(text, "fuzz.json");
    isac::io::evaluate_json(input, "fuzz.json").dump();
  });
  return 0;
}
