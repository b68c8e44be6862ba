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

namespace detail {
// The ziggurat's layer tables (random.cc).
struct Ziggurat {
  std::uint32_t kn[128];
  double wn[128], fn[128];
  Ziggurat();
};
extern const Ziggurat kZiggurat;
}  // namespace detail

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }
  void reseed(std::uint64_t seed);
  std::uint64_t next_u64();  // inline below, as is normal()'s fast path
  double uniform();          // (0, 1), never exactly 0
  double normal();           // N(0, 1); the step loop draws about 34 000 per run

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  double normal_tail(std::int32_t hz, int iz);
  std::uint64_t s_[4]{};
};

inline std::uint64_t Rng::next_u64() {
  const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

inline double Rng::normal() {
  // 97 % of draws end here (measured); the rest (wedges and tail) in normal_tail.
  const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(next_u64() >> 32));
  const int iz = static_cast<int>(static_cast<std::uint32_t>(hz) & 127u);
  const std::uint32_t abs_hz =
      hz < 0 ? static_cast<std::uint32_t>(-static_cast<std::int64_t>(hz)) : static_cast<std::uint32_t>(hz);
  if (abs_hz < detail::kZiggurat.kn[iz]) return hz * detail::kZiggurat.wn[iz];
  return normal_tail(hz, iz);
}

// Stream purposes (the `c` of derive_seed).
enum class Stream : std::uint64_t { turbulence = 1, sensor = 2, pilot_remnant = 3, task = 4 };

}  // namespace reckon::sim
