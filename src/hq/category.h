#pragma once
// MIL-STD-1797A flight-phase categories (thesis 2.4.1, Table 2.1): the enum
// is airframe's (shared with sim's pilot requests); its text form here.
#include <string>

#include "airframe/flying_qualities.h"

namespace reckon::hq {

using airframe::Category;
using airframe::to_string;

// "A", "B" or "C" (case-insensitive); anything else -> InputError naming `field`.
Category parse_category(const std::string& text, const std::string& field = "--category");

}  // namespace reckon::hq
