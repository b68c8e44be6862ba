#pragma once
// Added link delay as a function of time since the emulation (or the run)
// started: fixed, a linear ramp (e.g. 100 -> 400 ms), piecewise-constant
// steps, a square wave between two values (satellite-like hand-over jumps),
// or a piecewise-linear table of points. The one delay profile type: the
// relay's emulators and the simulation's downlink (sim/link_conditions.h)
// both use it.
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
  // Piecewise linear through (t_s, delay_s) points with non-decreasing
  // times; two points at one time make a jump (the later value holds from
  // that time on); constant before the first and after the last point (an
  // experiment file's link.delay_points_s). InputError naming `field` for no
  // points, decreasing times, or a delay outside [0, 10] s.
  static DelayProfile points(std::vector<std::pair<double, double>> table, const std::string& field = "points");

  // Text form used on the command line:
  //   "0.25" | "ramp:D0:D1:DURATION" | "steps:T=D,T=D,..." | "square:LOW:HIGH:PERIOD"
  //   | "points:T=D,T=D,..."
  static DelayProfile parse(const std::string& field, const std::string& text);

  double at(double t_s) const;
  double max_s() const;
  // The profile over [0, t_end_s] as piecewise-linear (time, delay) points,
  // exactly: two points at one time mark a jump (the later value holds from
  // then on). InputError unless t_end_s is finite and > 0.
  std::vector<std::pair<double, double>> breakpoints(double t_end_s) const;
  // Time average over [t0_s, t1_s], exact (trapezoids over breakpoints(t1_s));
  // at(t0_s) when t1_s <= t0_s.
  double mean_s(double t0_s, double t1_s) const;
  std::string describe() const;

  // Evaluation at non-decreasing times without search or allocation (a
  // simulation's step loop): the profile's breakpoints over [0, t_end_s],
  // tabulated at construction, read by linear interpolation.
  class Cursor {
   public:
    Cursor() = default;
    Cursor(const DelayProfile& profile, double t_end_s) : points_(profile.breakpoints(t_end_s)) {}
    double at(double t_s);
    void reset() { i_ = 0; }

   private:
    std::vector<std::pair<double, double>> points_;
    std::size_t i_ = 0;
  };

 private:
  enum class Kind { fixed, ramp, steps, square, points } kind_ = Kind::fixed;
  double a_ = 0, b_ = 0, c_ = 0;
  std::vector<std::pair<double, double>> steps_;  // steps: (start, delay); points: (t, delay)
};

}  // namespace reckon::link
