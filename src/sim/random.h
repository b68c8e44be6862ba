#pragma once
// Seeded, reproducible random streams. Every run of a Monte Carlo study gets
// its own stream derived from (experiment seed, grid point, run, purpose), so
// results do not depend on which thread ran what, or in which order.
// xoshiro256++ with the Marsaglia-Tsang (2000) ziggurat normal (128 layers,
// 32-bit draws): the same numbers on every platform and standard library
// (std::normal_distribution is not portable), a few ns per draw.
#include <cstdint>

namespace reckon::sim {

// SplitMix64 mixing of the parts into one 64-bit seed.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0);

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }
  void reseed(std::uint64_t seed);
  std::uint64_t next_u64();
  double uniform();  // (0, 1), never exactly 0
  double normal();   // N(0, 1)

 private:
  double normal_tail(std::int32_t hz, int iz);
  std::uint64_t s_[4]{};
};

// Stream purposes (the `c` of derive_seed).
enum class Stream : std::uint64_t { turbulence = 1, sensor = 2, pilot_remnant = 3, task = 4 };

}  // namespace reckon::sim
