#pragma once
// Level boundaries of the Bandwidth criterion in the (omega_BW, tau_p) plane
// (MIL-STD-1797A 4.2.1.2, thesis Fig. 2.12; criteria.md 1.3). Each boundary
// is the bandwidth required as a function of tau_p, up to a tau_p ceiling
// above which the Level cannot be had at any bandwidth.
#include <string>
#include <vector>

#include "hq/category.h"

namespace reckon::hq {

struct BoundaryPoint {
  double tau_p_s;
  double omega_bw_rad_s;
};

struct LevelBoundary {
  int level;  // the Level whose region lies to the right of / below this line
  std::vector<BoundaryPoint> points;  // increasing tau_p; the last tau_p is the ceiling
};

struct BandwidthBoundaries {
  Category category;
  std::vector<LevelBoundary> boundaries;  // Level 1 first, then Level 2
  std::string source;                     // where the numbers come from, and how sure
};

const BandwidthBoundaries& bandwidth_boundaries(Category c);

// Minimum omega_BW for `level` at this tau_p; +inf above the ceiling.
double required_bandwidth_rad_s(const LevelBoundary& b, double tau_p_s);

// 1, 2 or 3. tau_p below 0 is read as 0 (no phase roll-off beyond -180 deg).
int bandwidth_level(Category c, double omega_bw_rad_s, double tau_p_s);

}  // namespace reckon::hq
