#include "hq/neal_smith_levels.h"

#include <limits>

namespace reckon::hq {

namespace {

// C. Regan, NealSmithCrit.m (2006), digitised and flagged "TODO: check" by its
// author; criteria.md 2.4 [single source].
const NealSmithBoundaries kOld{"old",
                               {{90, -18.889}, {42.5, 1.1667}, {15, 3}, {-15, 3}, {-30, -5}},
                               {{90, 6.5}, {0, 11}, {-30, 11}},
                               "Regan NealSmithCrit.m 'old' set (criteria.md 2.4), single source"};
const NealSmithBoundaries kNew{"new",
                               {{90, -17}, {45, 2}, {30, 3}, {-15, 3}, {-30, -5}},
                               {{90, 5.4375}, {-30, 12.1875}},
                               "Regan NealSmithCrit.m 'new' set (criteria.md 2.4), single source"};

// Piecewise-linear y(x) on points given with decreasing x; flat beyond the
// ends when `extend`, else -inf outside.
double line_at(const std::vector<ChartPoint>& p, double x, bool extend) {
  if (x >= p.front().compensation_deg) return extend ? p.front().resonance_db : -std::numeric_limits<double>::infinity();
  if (x <= p.back().compensation_deg) {
    if (x == p.back().compensation_deg) return p.back().resonance_db;
    return extend ? p.back().resonance_db : -std::numeric_limits<double>::infinity();
  }
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (x >= p[i].compensation_deg) {
      const double f = (x - p[i].compensation_deg) / (p[i - 1].compensation_deg - p[i].compensation_deg);
      return p[i].resonance_db + f * (p[i - 1].resonance_db - p[i].resonance_db);
    }
  }
  return p.back().resonance_db;
}

}  // namespace

const NealSmithBoundaries& neal_smith_boundaries_old() { return kOld; }
const NealSmithBoundaries& neal_smith_boundaries_new() { return kNew; }

int neal_smith_level(const NealSmithBoundaries& b, double compensation_deg, double resonance_db) {
  // Level 1 region ends at +90 deg of lead (the most a first-order lead gives)
  // and at the -30 deg lag edge; at 90 deg the point itself is inside.
  const double x = compensation_deg >= 90 ? 89.999999 : compensation_deg;
  if (resonance_db <= line_at(b.level12, x, false)) return 1;
  if (resonance_db <= line_at(b.level23, x, true)) return 2;
  return 3;
}

}  // namespace reckon::hq
