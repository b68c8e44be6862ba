#pragma once
// Typed errors for invalid input. The message always names the field and the
// offending value so the command line can print one self-explaining line.
#include <stdexcept>
#include <string>

namespace reckon {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& field, const std::string& value, const std::string& why)
      : std::runtime_error(field + " = " + value + ": " + why), field_(field), value_(value), why_(why) {}
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& why() const { return why_; }

 private:
  std::string field_;
  std::string value_;
  std::string why_;
};

// A numerical routine failed (no convergence, singular system) on input that
// was otherwise well formed.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string format_number(double v);

// Two tiers of failure. InputError and NumericalError are for what a user's
// input can cause. An invariant that only a bug in reckon can break is a
// RECKON_DEMAND: it prints the condition, the place and the message on
// stderr and aborts, so a bug is never reported as a property of the input.
[[noreturn]] void demand_failed(const char* condition, const char* file, int line, const std::string& message);

}  // namespace reckon

#define RECKON_DEMAND(condition, message)                                          \
  do {                                                                             \
    if (!(condition)) ::reckon::demand_failed(#condition, __FILE__, __LINE__, (message)); \
  } while (false)
