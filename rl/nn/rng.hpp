#pragma once
// A small, portable random stream (xoshiro256**, seeded through splitmix64).
// Every random draw in rl/ goes through an explicit Rng so that a result
// depends only on (seed, stream) and never on the standard library's
// distribution implementations, the number of agents or the thread count.
#include <cstdint>

namespace isac::rl {

class Rng {
 public:
  // Streams with different ids are statistically independent sequences for
  // the same seed; agent b of a batch uses ids derived from b only.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

  std::uint64_t next_u64();
  // Uniform on [0, 1) with 53 random bits.
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer on [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);
  // Standard normal (Box-Muller; the second value of each pair is kept).
  double normal();

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace isac::rl
