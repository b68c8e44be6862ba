#pragma once
// The Nelder-Mead simplex search of MATLAB 4/5's fmins, the routine the
// thesis's navion.m called (x = fmins('pcost', stab_dir, ...)). The fit to
// literal factors is under-determined (five derivatives, three targets), so
// where it stops depends on the optimiser's exact path; this replica follows
// fmins' rules so that Table A.2's K_theta column can be reproduced. The
// default fit uses NLopt (literal_factor_fit.h).
//
// Rules: initial simplex x0 and x0 + 5 % of each coordinate (0.00025 for a
// zero one); reflection 1, expansion 2 (kept only if better than the best
// vertex), contraction 1/2 towards the centroid from the better of the worst
// vertex and the reflected point, otherwise shrink towards the best vertex;
// stop when every vertex is within tol_x of the best in every coordinate AND
// every value within tol_f of the best, or after max_evaluations.
#include <functional>
#include <vector>

namespace reckon::airframe {

struct FminsResult {
  std::vector<double> x;
  double f = 0.0;
  int evaluations = 0;
};

FminsResult fmins(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& x0,
                  double tol_x = 1e-4, double tol_f = 1e-4, int max_evaluations = 0 /* 0: 200 n */);

}  // namespace reckon::airframe
