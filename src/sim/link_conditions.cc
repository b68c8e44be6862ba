#include "sim/link_conditions.h"

#include <algorithm>

#include "common/error.h"

namespace reckon::sim {

DelaySchedule::DelaySchedule(std::vector<std::pair<double, double>> points, const std::string& field)
    : points_(std::move(points)) {
  if (points_.empty()) throw InputError(field, "[]", "needs at least one (t_s, delay_s) point");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto [t, d] = points_[i];
    if (!std::isfinite(t)) throw InputError(field + " t_s", format_number(t), "must be finite");
    if (i > 0 && t < points_[i - 1].first) throw InputError(field + " t_s", format_number(t), "times must not decrease");
    if (!std::isfinite(d) || d < 0 || d > 10) throw InputError(field + " delay_s", format_number(d), "must be in [0, 10] s");
  }
}

double DelaySchedule::at(double t) const {
  if (points_.empty()) return 0.0;
  // First point with time > t; the segment ends there.
  const auto it = std::upper_bound(points_.begin(), points_.end(), t, [](double x, const auto& p) { return x < p.first; });
  if (it == points_.begin()) return points_.front().second;
  if (it == points_.end()) return points_.back().second;
  const auto& a = *(it - 1);
  const auto& b = *it;
  return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
}

double DelaySchedule::max_s() const {
  double m = 0;
  for (const auto& p : points_) m = std::max(m, p.second);
  return m;
}

double DelaySchedule::mean_s(double t0, double t1) const {
  if (points_.empty()) return 0.0;
  if (!(t1 > t0)) return at(t0);
  // Trapezoids over the breakpoints inside [t0, t1] (the table is linear between them).
  std::vector<double> ts{t0};
  for (const auto& p : points_)
    if (p.first > t0 && p.first < t1) ts.push_back(p.first);
  ts.push_back(t1);
  double area = 0;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double a = ts[i], b = ts[i + 1];
    if (b <= a) continue;
    // Values just inside the segment (a jump at a or b belongs to the side it opens).
    const double eps = 1e-12 * std::max(1.0, std::abs(b - a));
    const double va = at(a + eps) , vb = at(b - eps);
    area += 0.5 * (va + vb) * (b - a);
  }
  return area / (t1 - t0);
}

double DelaySchedule::Cursor::at(double t) {
  const auto& p = s_->points_;
  if (p.empty()) return 0.0;
  while (i_ < p.size() && p[i_].first <= t) ++i_;  // i_: first point later than t
  if (i_ == 0) return p.front().second;
  if (i_ == p.size()) return p.back().second;
  const auto& a = p[i_ - 1];
  const auto& b = p[i_];
  return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
}

std::string to_string(HorizonPolicy p) {
  switch (p) {
    case HorizonPolicy::fixed: return "fixed";
    case HorizonPolicy::tracking: return "tracking";
    case HorizonPolicy::oracle: return "oracle";
  }
  return "?";
}

HorizonPolicy horizon_policy_from_string(const std::string& field, const std::string& t) {
  if (t == "fixed") return HorizonPolicy::fixed;
  if (t == "tracking") return HorizonPolicy::tracking;
  if (t == "oracle") return HorizonPolicy::oracle;
  throw InputError(field, t, "must be fixed, tracking or oracle");
}

void LinkConditions::validate() const {
  for (const Interval& d : dropouts)
    if (!std::isfinite(d.start_s) || !std::isfinite(d.end_s) || !(d.end_s > d.start_s))
      throw InputError("link.dropouts", format_number(d.start_s) + ".." + format_number(d.end_s), "each dropout needs finite start < end");
  if (!(link_timeout_s > 0) || !std::isfinite(link_timeout_s))
    throw InputError("link.timeout_s", format_number(link_timeout_s), "must be finite and > 0");
  if (!std::isnan(fixed_horizon_s) && !(fixed_horizon_s >= 0 && fixed_horizon_s <= max_horizon_s))
    throw InputError("link.fixed_horizon_s", format_number(fixed_horizon_s), "must be in [0, max_horizon_s]");
  if (!(tracking_gain > 0 && tracking_gain <= 1)) throw InputError("link.tracking_gain", format_number(tracking_gain), "must be in (0, 1]");
  if (!(latency_noise_s >= 0) || !std::isfinite(latency_noise_s))
    throw InputError("link.latency_noise_s", format_number(latency_noise_s), "must be finite and >= 0");
  if (!(stamp_resolution_s >= 0) || !std::isfinite(stamp_resolution_s))
    throw InputError("link.stamp_resolution_s", format_number(stamp_resolution_s), "must be finite and >= 0");
  if (!std::isfinite(horizon_offset_s) || std::abs(horizon_offset_s) > max_horizon_s)
    throw InputError("link.horizon_offset_s", format_number(horizon_offset_s), "must be finite, |offset| <= max_horizon_s");
  if (!(max_horizon_s > 0 && max_horizon_s <= 10)) throw InputError("link.max_horizon_s", format_number(max_horizon_s), "must be in (0, 10] s");
  if (!added_delay.empty() && added_delay.max_s() > max_horizon_s)
    throw InputError("link.delay", format_number(added_delay.max_s()) + " s peak", "exceeds link.max_horizon_s (" + format_number(max_horizon_s) + " s)");
}

}  // namespace reckon::sim
