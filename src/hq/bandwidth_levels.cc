#include "hq/bandwidth_levels.h"

#include <algorithm>
#include <limits>

namespace reckon::hq {

namespace {

// Category A (and B, which MIL-STD-1797A treats identically: thesis 3.1.3).
// C. Regan, BandwidthCrit.m (2006, after P. Stoliker; MIL-STD-1797A App. A
// 4.2.1.2 and Hoh & Hodgkinson AGARD-CP-333), digitised and flagged "TODO:
// check" by its author; criteria.md 1.3 [single source]. The published
// polylines are reordered by tau_p; the Level 1 line's closing segment back
// to (11.2, 0) is read as a plotting closure, so Level 1 ends at the ceiling
// tau_p = 0.06 s and Level 2 at tau_p = 0.15 s (our reading).
const LevelBoundary kCatALevel1{1, {{0.000, 6.50}, {0.020, 6.50}, {0.030, 6.54}, {0.035, 6.60}, {0.040, 6.80},
                                    {0.045, 7.08}, {0.050, 7.60}, {0.055, 8.16}, {0.060, 8.80}}};
const LevelBoundary kCatALevel2{2, {{0.000, 1.00}, {0.085, 1.00}, {0.100, 1.16}, {0.110, 1.40}, {0.120, 1.76},
                                    {0.130, 2.08}, {0.140, 2.60}, {0.150, 3.40}}};

// Category C: NOT FOUND in any stored source (criteria.md 1.3). These are
// the commonly quoted MIL-STD-1797A landing limits as recalled here -
// Level 1 omega_BW >= 2.5 rad/s with tau_p <= 0.12 s, Level 2 omega_BW >=
// 1.5 rad/s with tau_p <= 0.17 s - and are [uncertain]: replace them by a
// digitisation of MIL-HDBK-1797 Fig. "Bandwidth requirements" (Cat C).
const LevelBoundary kCatCLevel1{1, {{0.000, 2.5}, {0.120, 2.5}}};
const LevelBoundary kCatCLevel2{2, {{0.000, 1.5}, {0.170, 1.5}}};

const BandwidthBoundaries kA{Category::A, {kCatALevel1, kCatALevel2},
                             "Regan BandwidthCrit.m digitisation of MIL-STD-1797A (criteria.md 1.3), single source"};
const BandwidthBoundaries kB{Category::B, {kCatALevel1, kCatALevel2},
                             "as Category A (thesis 3.1.3: identical requirements), single source"};
const BandwidthBoundaries kC{Category::C, {kCatCLevel1, kCatCLevel2},
                             "uncertain: recalled MIL-STD-1797A Cat C limits, not found in stored sources (criteria.md 1.3)"};

}  // namespace

const BandwidthBoundaries& bandwidth_boundaries(Category c) {
  switch (c) {
    case Category::A: return kA;
    case Category::B: return kB;
    case Category::C: return kC;
  }
  return kA;
}

double required_bandwidth_rad_s(const LevelBoundary& b, double tau_p_s) {
  const auto& p = b.points;
  const double t = std::max(0.0, tau_p_s);
  if (t > p.back().tau_p_s) return std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (t <= p[i].tau_p_s) {
      const double dt = p[i].tau_p_s - p[i - 1].tau_p_s;
      if (dt <= 0) return std::max(p[i].omega_bw_rad_s, p[i - 1].omega_bw_rad_s);
      const double f = (t - p[i - 1].tau_p_s) / dt;
      return p[i - 1].omega_bw_rad_s + f * (p[i].omega_bw_rad_s - p[i - 1].omega_bw_rad_s);
    }
  }
  return p.back().omega_bw_rad_s;
}

int bandwidth_level(Category c, double omega_bw_rad_s, double tau_p_s) {
  for (const auto& b : bandwidth_boundaries(c).boundaries)
    if (omega_bw_rad_s >= required_bandwidth_rad_s(b, tau_p_s)) return b.level;
  return 3;
}

}  // namespace reckon::hq
