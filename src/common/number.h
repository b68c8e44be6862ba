#pragma once
// Numbers read from text (command-line flags, spec keys, delay profiles):
// the one parser every module uses, so that "1e999", "nan", "3x" and ""
// are refused the same way everywhere, naming the field.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace reckon {

// The whole of `text` (spaces around it allowed) as a finite double, or
// nothing: empty, trailing characters, NaN, Inf and overflow all fail.
std::optional<double> to_finite_number(std::string_view text);

// As to_finite_number; throws InputError(field, 'text', "not a finite number").
double parse_number(const std::string& field, const std::string& text);

// "1,2.5,3" -> {1, 2.5, 3} (items split at `separator`); throws InputError
// naming `field` and the whole text on a bad item.
std::vector<double> parse_number_list(const std::string& field, const std::string& text, char separator = ',');

}  // namespace reckon
