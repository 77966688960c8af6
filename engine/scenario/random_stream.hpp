#pragma once
// A counter-based random stream: the i-th draw is a pure function of a key
// and i, and the key is a pure function of (seed, path). Any entity's draws
// (user v of UAV u, the fading of slot n, ...) can therefore be produced in
// any order, on any thread, and stay the same when unrelated parts of the
// scenario change (common random numbers across algorithms and thresholds).
#include <complex>
#include <cstdint>
#include <initializer_list>

namespace isac::scenario {

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::initializer_list<std::uint64_t> path);

  std::uint64_t next_bits();
  double uniform();                       // in (0, 1), never 0 or 1
  double normal();                        // N(0, 1)
  std::complex<double> complex_normal();  // CN(0, 1): real and imaginary parts N(0, 1/2)

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
  bool has_spare_ = false;
  double spare_ = 0;
};

// Purposes of the streams of one realization; part of every stream's path.
enum class StreamTag : std::uint64_t {
  user_position = 1,
  target_position = 2,
  user_fading = 3,
  echo_fading = 4,
};

}  // namespace isac::scenario
