#include "stats/welch.h"

#include <cmath>

#include "common/error.h"
#include "stats/descriptive.h"
#include "stats/student_t.h"

namespace reckon::stats {

namespace {
SampleSummary summarise(const std::vector<double>& v) {
  Descriptive d = describe(v);
  return {d.n, d.mean, d.std};
}
}  // namespace

WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b, double alpha) {
  if (!(alpha > 0 && alpha < 1)) throw InputError("alpha", format_number(alpha), "must lie strictly between 0 and 1");
  WelchResult r;
  r.alpha = alpha;
  r.a = summarise(a);
  r.b = summarise(b);
  if (r.a.mean && r.b.mean) r.mean_difference = *r.a.mean - *r.b.mean;
  if (r.a.n < 2 || r.b.n < 2) {
    r.note = "each sample needs at least two values (N = " + std::to_string(r.a.n) + " and " + std::to_string(r.b.n) + ")";
    return r;
  }
  const double va = *r.a.std * *r.a.std / static_cast<double>(r.a.n);
  const double vb = *r.b.std * *r.b.std / static_cast<double>(r.b.n);
  const double se2 = va + vb;
  if (se2 == 0) {
    if (*r.mean_difference == 0) {
      r.significant = false;
      r.note = "both samples are constant and equal: no difference, t undefined (0/0)";
    } else {
      r.p_value = 0.0;
      r.significant = true;
      r.note = "both samples are constant with different means: t is infinite";
    }
    return r;
  }
  r.t = *r.mean_difference / std::sqrt(se2);
  // Welch-Satterthwaite; a constant sample contributes no term.
  double den = 0;
  if (va > 0) den += va * va / static_cast<double>(r.a.n - 1);
  if (vb > 0) den += vb * vb / static_cast<double>(r.b.n - 1);
  r.df = se2 * se2 / den;
  r.p_value = t_two_sided_p(*r.t, *r.df);
  r.t_critical = t_quantile(1 - alpha / 2, *r.df);
  r.significant = *r.p_value < alpha;
  return r;
}

}  // namespace reckon::stats
