#include "sim/random.h"

#include <cmath>

namespace reckon::sim {

namespace {
std::uint64_t splitmix(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
}  // namespace

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t x = seed;
  std::uint64_t h = splitmix(x);
  x = h ^ (a * 0xD1B54A32D192ED03ULL);
  h = splitmix(x);
  x = h ^ (b * 0xABC98388FB8FAC03ULL);
  h = splitmix(x);
  x = h ^ (c * 0x8CB92BA72F3D8DD7ULL);
  return splitmix(x);
}

void Rng::reseed(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& s : s_) s = splitmix(x);
}

double Rng::uniform() { return (static_cast<double>(next_u64() >> 11) + 0.5) * 0x1.0p-53; }

namespace detail {
Ziggurat::Ziggurat() {
  const double m1 = 2147483648.0;
  double dn = 3.442619855899, tn = dn;
  const double vn = 9.91256303526217e-3;
  const double q = vn / std::exp(-0.5 * dn * dn);
  kn[0] = static_cast<std::uint32_t>((dn / q) * m1);
  kn[1] = 0;
  wn[0] = q / m1;
  wn[127] = dn / m1;
  fn[0] = 1.0;
  fn[127] = std::exp(-0.5 * dn * dn);
  for (int i = 126; i >= 1; --i) {
    dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
    kn[i + 1] = static_cast<std::uint32_t>((dn / tn) * m1);
    tn = dn;
    fn[i] = std::exp(-0.5 * dn * dn);
    wn[i] = dn / m1;
  }
}
const Ziggurat kZiggurat;
}  // namespace detail

namespace {
const detail::Ziggurat& kZig = detail::kZiggurat;

inline std::uint32_t abs32(std::int32_t v) {
  return v < 0 ? static_cast<std::uint32_t>(-static_cast<std::int64_t>(v)) : static_cast<std::uint32_t>(v);
}
}  // namespace

double Rng::normal_tail(std::int32_t hz, int iz) {
  constexpr double r = 3.442619855899;
  for (;;) {
    const double x = hz * kZig.wn[iz];
    if (iz == 0) {
      double xx, y;
      do {
        xx = -std::log(uniform()) / r;
        y = -std::log(uniform());
      } while (y + y < xx * xx);
      return hz > 0 ? r + xx : -r - xx;
    }
    if (kZig.fn[iz] + uniform() * (kZig.fn[iz - 1] - kZig.fn[iz]) < std::exp(-0.5 * x * x)) return x;
    hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(next_u64() >> 32));
    iz = static_cast<int>(static_cast<std::uint32_t>(hz) & 127u);
    if (abs32(hz) < kZig.kn[iz]) return hz * kZig.wn[iz];
  }
}

}  // namespace reckon::sim
