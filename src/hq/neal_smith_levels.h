#pragma once
// Neal-Smith Level boundaries in the (pilot compensation deg, closed-loop
// resonance dB) plane (thesis Fig. 2.14; criteria.md 2.4).
#include <string>
#include <vector>

namespace reckon::hq {

struct ChartPoint {
  double compensation_deg;
  double resonance_db;
};

struct NealSmithBoundaries {
  std::string name;                 // "old" or "new" as Regan labels them
  std::vector<ChartPoint> level12;  // decreasing compensation
  std::vector<ChartPoint> level23;  // decreasing compensation
  std::string source;
};

// 'old' (read as the original Neal & Smith 1970 chart) and 'new' (read as
// the later revision used with the MIL-STD-1797A form).
const NealSmithBoundaries& neal_smith_boundaries_old();
const NealSmithBoundaries& neal_smith_boundaries_new();

// Level 1 when the resonance is at or below the Level 1/2 line (and the
// compensation not below its leftmost point, -30 deg), Level 2 when at or
// below the Level 2/3 line (extended flat beyond its end points), else 3.
int neal_smith_level(const NealSmithBoundaries& b, double compensation_deg, double resonance_db);

}  // namespace reckon::hq
