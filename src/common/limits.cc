#include "common/limits.h"

#include <cmath>

#include "common/error.h"

namespace reckon {

namespace {
std::string range_text(const Range& r) {
  std::string s = std::string(r.lo_open ? "(" : "[") + format_number(r.lo) + ", " + format_number(r.hi) + "]";
  if (*r.unit) s += std::string(" ") + r.unit;
  return s + " (" + r.why + ")";
}
}  // namespace

std::string range_violation(double v, const Range& r) {
  if (!std::isfinite(v)) return "must be a finite number";
  if (v < r.lo || v > r.hi || (r.lo_open && v == r.lo)) return "must be in " + range_text(r);
  return "";
}

double check_range(const std::string& field, double v, const Range& r) {
  const std::string why = range_violation(v, r);
  if (!why.empty()) throw InputError(field, format_number(v), why);
  return v;
}

long long check_count(const std::string& field, long long v, const Range& r) {
  if (static_cast<double>(v) < r.lo || static_cast<double>(v) > r.hi || (r.lo_open && static_cast<double>(v) == r.lo))
    throw InputError(field, std::to_string(v), "must be in " + range_text(r));
  return v;
}

}  // namespace reckon
