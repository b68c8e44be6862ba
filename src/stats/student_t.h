#pragma once
// Student's t distribution as the thesis used it. The published confidence
// intervals were computed with t values from a printed three-decimal table
// (2.920 for df = 2, 2.132 for df = 4, 2.015 for df = 5), not with the exact
// quantile; Table F.2 shows the difference in its fourth decimal.
namespace reckon::stats {

enum class TConvention {
  printed_table,  // quantile rounded to three decimals, as in a printed t table (the thesis)
  exact,          // the exact quantile
};

// t such that P(T <= t) = p for df degrees of freedom (df > 0, may be fractional).
double t_quantile(double p, double df, TConvention convention = TConvention::exact);
// Two-sided p-value of an observed t: P(|T| >= |t|).
double t_two_sided_p(double t, double df);

}  // namespace reckon::stats
