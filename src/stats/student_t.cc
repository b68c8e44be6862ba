#include "stats/student_t.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>

#include "common/error.h"

namespace reckon::stats {

double t_quantile(double p, double df, TConvention convention) {
  if (!(df > 0) || !std::isfinite(df)) throw InputError("degrees_of_freedom", format_number(df), "must be positive");
  if (!(p > 0 && p < 1)) throw InputError("probability", format_number(p), "must lie strictly between 0 and 1");
  const double t = boost::math::quantile(boost::math::students_t(df), p);
  if (convention == TConvention::printed_table) return std::round(t * 1000.0) / 1000.0;
  return t;
}

double t_two_sided_p(double t, double df) {
  if (!(df > 0)) throw InputError("degrees_of_freedom", format_number(df), "must be positive");
  if (std::isinf(t)) return 0.0;
  return 2.0 * boost::math::cdf(boost::math::complement(boost::math::students_t(df), std::fabs(t)));
}

}  // namespace reckon::stats
