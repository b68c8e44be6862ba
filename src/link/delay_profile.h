#pragma once
// Added link delay as a function of time since the emulation started:
// fixed, a linear ramp (e.g. 100 -> 400 ms), piecewise-constant steps, or a
// square wave between two values (satellite-like hand-over jumps).
#include <string>
#include <utility>
#include <vector>

namespace reckon::link {

class DelayProfile {
 public:
  DelayProfile() = default;  // zero delay
  // All throw InputError for negative or non-finite delays or times.
  static DelayProfile fixed(double delay_s);
  // d0 up to t = 0, linear to d1 at t = duration_s, d1 after.
  static DelayProfile ramp(double d0_s, double d1_s, double duration_s);
  // (start time, delay) pairs with increasing start times; the first delay
  // also applies before its start time.
  static DelayProfile steps(std::vector<std::pair<double, double>> schedule);
  // low for half a period, high for the other half, repeating.
  static DelayProfile square(double low_s, double high_s, double period_s);

  // Text form used on the command line and in experiment files:
  //   "0.25" | "ramp:D0:D1:DURATION" | "steps:T=D,T=D,..." | "square:LOW:HIGH:PERIOD"
  static DelayProfile parse(const std::string& field, const std::string& text);

  double at(double t_s) const;
  double max_s() const;
  // The profile over [0, t_end_s] as piecewise-linear (time, delay) points,
  // exactly: two points at one time mark a jump (the later value holds from
  // then on). For the simulation (sim::DelaySchedule), which cannot see
  // this module. InputError unless t_end_s is finite and > 0.
  std::vector<std::pair<double, double>> breakpoints(double t_end_s) const;
  std::string describe() const;

 private:
  enum class Kind { fixed, ramp, steps, square } kind_ = Kind::fixed;
  double a_ = 0, b_ = 0, c_ = 0;
  std::vector<std::pair<double, double>> steps_;
};

}  // namespace reckon::link
