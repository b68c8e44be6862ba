#pragma once
// The one rule `reckon reproduce all` grades a regenerated number by, against
// the number as the thesis prints it. The printed text fixes the precision:
// "0.24" has two decimals, so one unit of its last digit is 0.01.
//
//   reproduced      ours rounded to the printed decimals equals the printed value
//   within rounding ours rounded differs by one unit of the last printed digit, or
//                   a documented OCR/rounding issue of the thesis data covers it
//   not reproduced  anything else, and a number we could not compute
//
// Rounding is half away from zero on ours scaled by 10^decimals (0.235 -> 0.24);
// a tie within 1e-9 of a unit is a tie (2.12605, 2.1260499999999998 in binary, -> 2.1261).
#include <optional>
#include <string>

namespace reckon::studies {

enum class Verdict { reproduced, within_rounding, not_reproduced };

// "reproduced", "within_rounding", "not_reproduced" (the JSON's words).
const char* to_string(Verdict v);

// The rule above in one sentence, for the report.
const char* verdict_rule_text();

// InputError "published" when the printed text is not a finite number.
Verdict printed_verdict(const std::optional<double>& ours, const std::string& published_text,
                        bool documented_rounding_issue = false);

// True when ours lies half a unit of the last printed digit from the printed
// value (within 1e-9 of a unit): a tie, which the rule rounds away from zero
// and the thesis may have rounded the other way.
bool printed_tie(double ours, const std::string& published_text);

}  // namespace reckon::studies
