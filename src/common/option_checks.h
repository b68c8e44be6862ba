#pragma once
// Checks on every command-line option, attached once after a program has
// declared its options (issue 16 items 1 and 5): an empty or blank value is
// refused (it never becomes a default), a number must be finite, and a flag
// named in the program's table must lie in its documented range
// (common/limits.h, the same ranges the file keys use). Header-only: only
// the programs, which own CLI11, include it.
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "common/limits.h"
#include "common/number.h"

namespace reckon {

using OptionRanges = std::map<std::string, Range>;

namespace option_checks_detail {

inline bool blank(const std::string& s) { return s.find_first_not_of(" \t\r\n\v\f") == std::string::npos; }

inline std::string quote_value(const std::string& s) {
  // Cut here too: the error line is short whatever the value was.
  return "'" + (s.size() > 60 ? s.substr(0, 57) + "..." : s) + "'";
}

inline CLI::Validator non_blank() {
  return CLI::Validator([](std::string& s) { return blank(s) ? std::string("an empty value is not allowed") : std::string(); },
                        "", "NonBlank");
}

inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) { return to_finite_number(s) ? std::string() : quote_value(s) + " is not a finite number"; }, "",
      "Finite");
}

inline CLI::Validator in_range(const Range& r) {
  return CLI::Validator(
      [r](std::string& s) {
        const auto v = to_finite_number(s);
        if (!v) return std::string();  // the number checks say why
        const std::string why = range_violation(*v, r);
        return why.empty() ? why : quote_value(s) + " " + why;
      },
      "", "Range");
}

}  // namespace option_checks_detail

// Attaches the checks to every option of `app` and of its subcommands.
inline void check_every_option(CLI::App& app, const OptionRanges& ranges) {
  namespace d = option_checks_detail;
  for (CLI::Option* o : app.get_options()) {
    if (o->get_expected_min() == 0) continue;  // a flag takes no value
    if (o->get_name() == "--help" || o->get_name() == "--version") continue;
    o->check(d::non_blank());
    const std::string type = o->get_type_name();
    const bool numeric = type == "FLOAT" || type == "INT" || type == "UINT" || type == "NUMBER";
    if (numeric) o->check(d::finite_number());
    const auto r = ranges.find(o->get_name());
    if (numeric && r != ranges.end()) o->check(d::in_range(r->second));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) check_every_option(*sub, ranges);
}

}  // namespace reckon
