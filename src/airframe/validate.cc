#include "airframe/validate.h"

#include <cmath>

#include "common/error.h"

namespace reckon::airframe {

void require_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw InputError(field, format_number(v), "must be a finite number");
}

void require_positive(double v, const std::string& field) {
  require_finite(v, field);
  if (!(v > 0.0)) throw InputError(field, format_number(v), "must be greater than zero");
}

void require_non_negative(double v, const std::string& field) {
  require_finite(v, field);
  if (v < 0.0) throw InputError(field, format_number(v), "must not be negative");
}

}  // namespace reckon::airframe
