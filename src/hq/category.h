#pragma once
// MIL-STD-1797A flight-phase categories (thesis 2.4.1, Table 2.1).
#include <string>

namespace reckon::hq {

enum class Category { A, B, C };

// "A", "B" or "C" (case-insensitive); anything else -> InputError naming `field`.
Category parse_category(const std::string& text, const std::string& field = "--category");
std::string to_string(Category c);

}  // namespace reckon::hq
