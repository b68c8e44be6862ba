#include "stats/descriptive.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace reckon::stats {

Descriptive describe(const std::vector<double>& values, const CiOptions& ci) {
  if (!(ci.confidence > 0 && ci.confidence < 1))
    throw InputError("confidence", format_number(ci.confidence), "must lie strictly between 0 and 1");
  for (double v : values)
    if (!std::isfinite(v)) throw InputError("value", format_number(v), "must be finite");
  Descriptive d;
  d.n = values.size();
  if (d.n == 0) {
    d.undefined = "no values";
    return d;
  }
  double sum = 0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(d.n);
  d.mean = mean;
  d.min = *std::min_element(values.begin(), values.end());
  d.max = *std::max_element(values.begin(), values.end());
  if (d.n < 2) {
    d.undefined = "N = 1: the sample standard deviation and the confidence interval need at least two values";
    return d;
  }
  double ss = 0;  // two-pass sum of squares: exact zero for constant data
  for (double v : values) ss += (v - mean) * (v - mean);
  const double s = std::sqrt(ss / static_cast<double>(d.n - 1));
  d.std = s;
  const double t = t_quantile(0.5 + ci.confidence / 2.0, static_cast<double>(d.n - 1), ci.convention);
  d.t = t;
  const double half = t * s / std::sqrt(static_cast<double>(d.n));
  d.lower_ci = mean - half;
  d.upper_ci = mean + half;
  return d;
}

}  // namespace reckon::stats
