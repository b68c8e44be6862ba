#include "common/error_line.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>

#include "common/error.h"

namespace reckon {

std::string printable_text(std::string_view text, std::size_t max_chars) {
  std::string out;
  out.reserve(std::min(text.size(), max_chars) + 8);
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    char buf[8];
    if (c == '\n') {
      std::snprintf(buf, sizeof buf, "\\n");
    } else if (c == '\t') {
      std::snprintf(buf, sizeof buf, "\\t");
    } else if (c == '\r') {
      std::snprintf(buf, sizeof buf, "\\r");
    } else if (c < 0x20 || c >= 0x7f) {
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
    } else {
      buf[0] = ch;
      buf[1] = '\0';
    }
    if (out.size() + std::char_traits<char>::length(buf) > max_chars) {
      // Room for the ellipsis: a cut line says it was cut.
      while (out.size() + 3 > max_chars && !out.empty()) out.pop_back();
      out += "...";
      return out;
    }
    out += buf;
  }
  return out;
}

namespace {

void print_line(std::string_view program, std::string_view kind, const std::string& message) {
  const std::string head = std::string(program) + ": " + std::string(kind) + ": ";
  const std::size_t room = kMaxErrorLineChars > head.size() ? kMaxErrorLineChars - head.size() : 0;
  std::cerr << head << printable_text(message, room) << "\n" << std::flush;
}

std::string input_error_message(const InputError& e, const FieldToFlag& to_flag) {
  const std::string field = to_flag ? to_flag(e.field()) : e.field();
  return field + " = " + printable_text(e.value(), kMaxErrorValueChars) + ": " + e.why();
}

}  // namespace

int report_usage_error(std::string_view program, std::string_view message) {
  print_line(program, "error", std::string(message));
  return kExitInput;
}

int report_error(std::string_view program, const std::exception_ptr& error, const FieldToFlag& to_flag) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    print_line(program, "error", input_error_message(e, to_flag));
    return kExitInput;
  } catch (const NumericalError& e) {
    print_line(program, "numerical error", e.what());
    return kExitNumerical;
  } catch (const std::bad_alloc&) {
    // Bounds at the entry points keep inputs within memory; reaching this is
    // an input they missed, so it is reported as one (and not as a crash).
    print_line(program, "error", "out of memory: the input asks for more than this machine has; make it smaller");
    return kExitInput;
  } catch (const std::filesystem::filesystem_error& e) {
    print_line(program, "error", e.code().message() + ": " + e.path1().string());
    return kExitInput;
  } catch (const std::exception& e) {
    print_line(program, "error", e.what());
    return kExitInput;
  } catch (...) {
    print_line(program, "error", "unknown failure");
    return kExitInput;
  }
}

}  // namespace reckon
