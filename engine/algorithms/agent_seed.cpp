#include "engine/algorithms/agent_seed.hpp"

namespace isac::algorithms {
namespace {

// splitmix64's finaliser: a bijection that spreads every input bit.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// FNV-1a 64 of the name: stable across builds and registry order.
std::uint64_t name_hash(std::string_view name) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

}  // namespace

std::uint64_t agent_seed(const scenario::Realization& r, std::string_view algorithm, int round) {
  std::uint64_t h = mix(r.seed);
  h = mix(h ^ static_cast<std::uint64_t>(r.index));
  h = mix(h ^ name_hash(algorithm));
  return mix(h ^ static_cast<std::uint64_t>(round));
}

}  // namespace isac::algorithms
