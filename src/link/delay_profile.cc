#include "link/delay_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/error.h"
#include "common/limits.h"
#include "common/number.h"

namespace reckon::link {
namespace {

void require_delay(const std::string& field, double v) { check_range(field, v, limits::delay_s); }

// A square wave's breakpoints are expanded over a pass (breakpoints()): a
// period shorter than a millisecond is no link a pilot flies, and would make
// that table unbounded.
constexpr Range kSquarePeriod{1e-3, 1e7, false, "s", "a square wave's period"};
// Breakpoints one expansion may hold (a 1 ms square wave over an hour).
constexpr double kMaxBreakpoints = 4.0 * 3.6e6 + 8;

double number(const std::string& field, const std::string& whole, const std::string& part) {
  const auto v = to_finite_number(part);
  if (!v) throw InputError(field, "'" + whole + "'", "'" + part + "' is not a number");
  return *v;
}

// Linear between points a and b (a.first <= t < b.first).
double interpolate(const std::pair<double, double>& a, const std::pair<double, double>& b, double t) {
  return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
}

// A (t, delay) table read at t (binary search): constant outside it.
double read_table(const std::vector<std::pair<double, double>>& tb, double t) {
  // First point with time > t; the segment ends there.
  const auto it = std::upper_bound(tb.begin(), tb.end(), t, [](double x, const auto& p) { return x < p.first; });
  if (it == tb.begin()) return tb.front().second;
  if (it == tb.end()) return tb.back().second;
  return interpolate(*(it - 1), *it, t);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    auto pos = s.find(sep, start);
    out.push_back(s.substr(start, pos - start));
    if (pos == std::string::npos) return out;
    start = pos + 1;
  }
}

}  // namespace

DelayProfile DelayProfile::fixed(double delay_s) {
  require_delay("delay_s", delay_s);
  DelayProfile p;
  p.a_ = delay_s;
  return p;
}

DelayProfile DelayProfile::ramp(double d0_s, double d1_s, double duration_s) {
  require_delay("ramp start delay_s", d0_s);
  require_delay("ramp end delay_s", d1_s);
  if (!(duration_s > 0) || !std::isfinite(duration_s))
    throw InputError("ramp duration_s", format_number(duration_s), "must be positive and finite");
  DelayProfile p;
  p.kind_ = Kind::ramp;
  p.a_ = d0_s;
  p.b_ = d1_s;
  p.c_ = duration_s;
  return p;
}

DelayProfile DelayProfile::steps(std::vector<std::pair<double, double>> schedule) {
  if (schedule.empty()) throw InputError("steps", "[]", "needs at least one TIME=DELAY");
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (!std::isfinite(schedule[i].first))
      throw InputError("steps time_s", format_number(schedule[i].first), "must be finite");
    if (i > 0 && !(schedule[i].first > schedule[i - 1].first))
      throw InputError("steps time_s", format_number(schedule[i].first), "times must increase");
    require_delay("steps delay_s", schedule[i].second);
  }
  DelayProfile p;
  p.kind_ = Kind::steps;
  p.steps_ = std::move(schedule);
  return p;
}

DelayProfile DelayProfile::square(double low_s, double high_s, double period_s) {
  require_delay("square low delay_s", low_s);
  require_delay("square high delay_s", high_s);
  check_range("square period_s", period_s, kSquarePeriod);
  DelayProfile p;
  p.kind_ = Kind::square;
  p.a_ = low_s;
  p.b_ = high_s;
  p.c_ = period_s;
  return p;
}

DelayProfile DelayProfile::points(std::vector<std::pair<double, double>> table, const std::string& field) {
  if (table.empty()) throw InputError(field, "[]", "needs at least one (t_s, delay_s) point");
  for (std::size_t i = 0; i < table.size(); ++i) {
    const auto [t, d] = table[i];
    if (!std::isfinite(t)) throw InputError(field + " t_s", format_number(t), "must be finite");
    if (i > 0 && t < table[i - 1].first) throw InputError(field + " t_s", format_number(t), "times must not decrease");
    check_range(field + " delay_s", d, limits::delay_s);
  }
  DelayProfile p;
  p.kind_ = Kind::points;
  p.steps_ = std::move(table);
  return p;
}

DelayProfile DelayProfile::parse(const std::string& field, const std::string& text) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon == std::string::npos) {
    const double d = number(field, text, text);
    if (d < 0) throw InputError(field, text, "must be a delay >= 0 s");
    return fixed(d);
  }
  const auto parts = split(text.substr(colon + 1), ':');
  try {
    if (kind == "ramp" || kind == "square") {
      if (parts.size() != 3)
        throw InputError(field, "'" + text + "'", "expected " + kind + (kind == "ramp" ? ":D0:D1:DURATION" : ":LOW:HIGH:PERIOD"));
      const double x = number(field, text, parts[0]), y = number(field, text, parts[1]),
                   z = number(field, text, parts[2]);
      return kind == "ramp" ? ramp(x, y, z) : square(x, y, z);
    }
    if (kind == "steps" || kind == "points") {
      std::vector<std::pair<double, double>> sched;
      for (const auto& item : split(text.substr(colon + 1), ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos) throw InputError(field, "'" + text + "'", "expected " + kind + ":TIME=DELAY,...");
        sched.emplace_back(number(field, text, item.substr(0, eq)), number(field, text, item.substr(eq + 1)));
      }
      return kind == "steps" ? steps(std::move(sched)) : points(std::move(sched), field);
    }
  } catch (const InputError& e) {
    if (e.field() == field) throw;
    throw InputError(field, "'" + text + "'", e.what());
  }
  throw InputError(field, "'" + text + "'", "unknown profile '" + kind + "' (use a number, ramp:, steps:, square: or points:)");
}

double DelayProfile::at(double t_s) const {
  switch (kind_) {
    case Kind::fixed: return a_;
    case Kind::ramp: {
      const double f = std::clamp(t_s / c_, 0.0, 1.0);
      return a_ + f * (b_ - a_);
    }
    case Kind::steps: {
      double d = steps_.front().second;
      for (const auto& [t, v] : steps_)
        if (t_s >= t) d = v;
      return d;
    }
    case Kind::square: {
      const double phase = t_s / c_ - std::floor(t_s / c_);
      return phase < 0.5 ? a_ : b_;
    }
    case Kind::points: return read_table(steps_, t_s);
  }
  return 0.0;
}

double DelayProfile::max_s() const {
  switch (kind_) {
    case Kind::fixed: return a_;
    case Kind::ramp:
    case Kind::square: return std::max(a_, b_);
    case Kind::steps:
    case Kind::points: {
      double m = 0;
      for (const auto& s : steps_) m = std::max(m, s.second);
      return m;
    }
  }
  return 0.0;
}

std::vector<std::pair<double, double>> DelayProfile::breakpoints(double t_end) const {
  if (!(t_end > 0) || !std::isfinite(t_end)) throw InputError("t_end_s", format_number(t_end), "must be finite and > 0");
  std::vector<std::pair<double, double>> p;
  switch (kind_) {
    case Kind::fixed: p = {{0.0, a_}}; break;
    case Kind::ramp: p = {{0.0, a_}, {c_, b_}}; break;
    case Kind::steps:
      p.emplace_back(std::min(0.0, steps_.front().first), steps_.front().second);
      for (std::size_t i = 1; i < steps_.size(); ++i) {
        p.emplace_back(steps_[i].first, steps_[i - 1].second);
        p.emplace_back(steps_[i].first, steps_[i].second);
      }
      break;
    case Kind::points: p = steps_; break;
    case Kind::square: {
      if (4.0 * (t_end / c_ + 1) > kMaxBreakpoints)
        throw InputError("t_end_s", format_number(t_end), "is too long for a square wave of period " + format_number(c_) + " s");
      p.emplace_back(0.0, a_);
      for (long k = 0; static_cast<double>(k) * c_ <= t_end; ++k) {
        const double mid = (static_cast<double>(k) + 0.5) * c_, next = static_cast<double>(k + 1) * c_;
        p.emplace_back(mid, a_);
        p.emplace_back(mid, b_);
        p.emplace_back(next, b_);
        p.emplace_back(next, a_);
      }
      break;
    }
  }
  return p;
}

double DelayProfile::mean_s(double t0, double t1) const {
  if (!(t1 > t0)) return at(t0);
  const std::vector<std::pair<double, double>> tb = breakpoints(t1);
  // Trapezoids over the breakpoints inside [t0, t1] (the table is linear between them).
  std::vector<double> ts{t0};
  for (const auto& p : tb)
    if (p.first > t0 && p.first < t1) ts.push_back(p.first);
  ts.push_back(t1);
  double area = 0;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double a = ts[i], b = ts[i + 1];
    if (b <= a) continue;
    // Values just inside the segment (a jump at a or b belongs to the side it opens).
    const double eps = 1e-12 * std::max(1.0, std::abs(b - a));
    area += 0.5 * (read_table(tb, a + eps) + read_table(tb, b - eps)) * (b - a);
  }
  return area / (t1 - t0);
}

double DelayProfile::Cursor::at(double t) {
  const auto& p = points_;
  if (p.empty()) return 0.0;
  while (i_ < p.size() && p[i_].first <= t) ++i_;  // i_: first point later than t
  if (i_ == 0) return p.front().second;
  if (i_ == p.size()) return p.back().second;
  return interpolate(p[i_ - 1], p[i_], t);
}

std::string DelayProfile::describe() const {
  switch (kind_) {
    case Kind::fixed: return format_number(a_);
    case Kind::ramp: return "ramp:" + format_number(a_) + ":" + format_number(b_) + ":" + format_number(c_);
    case Kind::square: return "square:" + format_number(a_) + ":" + format_number(b_) + ":" + format_number(c_);
    case Kind::steps:
    case Kind::points: {
      std::string s = kind_ == Kind::steps ? "steps:" : "points:";
      for (std::size_t i = 0; i < steps_.size(); ++i)
        s += (i ? "," : "") + format_number(steps_[i].first) + "=" + format_number(steps_[i].second);
      return s;
    }
  }
  return "";
}

}  // namespace reckon::link
