#pragma once
// printf into a string, for the station's panel and card text: every number
// goes through a fixed format, so the text is the same on every machine.
#include <cstdarg>
#include <cstdio>
#include <string>

namespace reckon::station {

[[gnu::format(printf, 1, 2)]] inline std::string print(const char* format, ...) {
  char buffer[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

}  // namespace reckon::station
