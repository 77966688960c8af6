// libFuzzer target: the SDPA reader and the conversion to a cone program
// (what `isac sdp` does before solving). Any input must give a problem or a
// std::invalid_argument (SdpaError, exit 2).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "solvers/conic/sdpa_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  isac::fuzz::expect_bad_input_only([&] {
    const isac::conic::SdpaProblem problem = isac::conic::parse_sdpa(in, "fuzz.dat-s");
    isac::conic::to_conic(problem).cone.validate();
  });
  return 0;
}
