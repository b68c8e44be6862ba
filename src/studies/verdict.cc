#include "studies/verdict.h"

#include <cmath>

#include "common/number.h"
#include "stats/reproduce.h"

namespace reckon::studies {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::within_rounding: return "within_rounding";
    default: return "not_reproduced";
  }
}

const char* verdict_rule_text() {
  return "reproduced: ours, rounded (half away from zero) to as many decimals as the thesis prints, equals the printed "
         "value (a tie within 1e-9 of a unit counts as a tie); within rounding: ours rounded differs from the printed value by one unit of its last printed digit, "
         "or a documented OCR/rounding issue of the thesis data (data/thesis/README.md) covers the difference; not "
         "reproduced: anything else, including a number we could not compute. The precision is read from the printed "
         "text: \"0.24\" has two decimals, so ours 0.235 is reproduced against \"0.24\" and within rounding against "
         "\"0.23\"";
}

Verdict printed_verdict(const std::optional<double>& ours, const std::string& published_text,
                        bool documented_rounding_issue) {
  const double published = parse_number("published", published_text);
  if (!ours || !std::isfinite(*ours)) return Verdict::not_reproduced;
  // stats' reading of the printed text (digits after the point), the one Appendix F uses.
  const double scale = std::pow(10.0, stats::printed_decimals(published_text));
  // Half away from zero; a tie within 1e-9 of a unit is a tie: a decimal tie
  // such as a mean of 2.12605 is 2.12604999... in binary and rounds, as printed, to 2.1261.
  const double scaled = *ours * scale;
  const double units_off = std::fabs(std::round(scaled + std::copysign(1e-9, scaled)) - std::round(published * scale));
  if (units_off == 0) return Verdict::reproduced;
  if (units_off == 1 || documented_rounding_issue) return Verdict::within_rounding;
  return Verdict::not_reproduced;
}

bool printed_tie(double ours, const std::string& published_text) {
  const double published = parse_number("published", published_text);
  const double scale = std::pow(10.0, stats::printed_decimals(published_text));
  return std::isfinite(ours) && std::fabs(std::fabs(ours * scale - std::round(published * scale)) - 0.5) <= 1e-9;
}

}  // namespace reckon::studies
