#pragma once
// Small checks that raise InputError(field, value, why) for bad numbers.
#include <string>

namespace reckon::airframe {

void require_finite(double v, const std::string& field);
void require_positive(double v, const std::string& field);      // finite and > 0
void require_non_negative(double v, const std::string& field);  // finite and >= 0

}  // namespace reckon::airframe
