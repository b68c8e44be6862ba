#include "common/error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace reckon {

std::string format_number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void demand_failed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "reckon: internal error (a bug, please report it): %s:%d: %s failed: %s\n", file, line, condition,
               message.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace reckon
