#include "common/number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/error.h"

namespace reckon {

std::optional<double> to_finite_number(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  // strtod needs a terminated string; std::from_chars for double is not in
  // GCC 12's libstdc++ for every format strtod takes ("1e3", "0x1p3").
  const std::string copy(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return std::nullopt;
  if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) > 1.0)) return std::nullopt;
  return v;
}

double parse_number(const std::string& field, const std::string& text) {
  const auto v = to_finite_number(text);
  if (!v) throw InputError(field, "'" + text + "'", "not a finite number");
  return *v;
}

std::vector<double> parse_number_list(const std::string& field, const std::string& text, char separator) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t cut = text.find(separator, start);
    const auto v = to_finite_number(std::string_view(text).substr(start, cut == std::string::npos ? std::string::npos : cut - start));
    if (!v) throw InputError(field, "'" + text + "'", "item " + std::to_string(out.size() + 1) + " is not a finite number");
    out.push_back(*v);
    if (cut == std::string::npos) return out;
    start = cut + 1;
  }
}

}  // namespace reckon
