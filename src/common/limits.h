#pragma once
// The documented ranges of what reckon accepts (issue 16 item 1;
// docs/architecture.md, "Input limits"). Each is checked once, where a number
// enters - a flag or the file key it overrides - with the same range for
// both, so a study cannot ask for a million-point grid or a 1e12 s pass and
// hang, and a typo cannot become a silent default.
#include <cstddef>
#include <string>

namespace reckon {

struct Range {
  double lo, hi;
  bool lo_open;  // lo itself is refused (a rate of 0 Hz)
  const char* unit;
  const char* why;  // what the range stands for, said in the error
};

namespace limits {
// Delays: pure time delays of a model, added delays, compensator horizons,
// pilot delays. The thesis flew up to 0.5 s; 10 s is far past any piloted
// loop and keeps e^{A tau} and the frequency walks finite.
inline constexpr Range delay_s{0.0, 10.0, false, "s", "a delay of a piloted loop"};
// Simulated or flown durations (one pass, a link emulation, a run).
inline constexpr Range duration_s{0.0, 3600.0, true, "s", "one pass or run (an hour at most)"};
// A service's running time, where 0 means until interrupted.
inline constexpr Range duration_or_forever_s{0.0, 1e7, false, "s", "a running time (0: until interrupted)"};
// Sample, display, stick, telemetry and discretisation rates.
inline constexpr Range rate_hz{0.0, 10000.0, true, "Hz", "a sample rate"};
// Monte Carlo runs per point.
inline constexpr Range runs{1.0, 1e6, false, "", "Monte Carlo runs per point"};
// Frequencies of a frequency response or a filter.
inline constexpr Range frequency_rad_s{1e-4, 1e4, false, "rad/s", "a frequency of a piloted loop"};
// Gust and turbulence velocities (a severe-turbulence sigma is ~20 ft/s).
// The same bound, 300 ft/s, in both units.
inline constexpr Range gust_ft_s{0.0, 300.0, false, "ft/s", "a gust or turbulence velocity"};
inline constexpr Range gust_m_s{0.0, 300.0 * 0.3048, false, "m/s", "a gust or turbulence velocity"};
// An identification input (sim/identification_input.h): its amplitude in
// deg of elevator, either sign (0 is refused beside it; no elevator travels
// 30 deg), its pulse width and its start within a pass.
inline constexpr Range input_amplitude_deg{-30.0, 30.0, false, "deg", "an elevator input's amplitude"};
inline constexpr Range input_pulse_s{0.0, 60.0, true, "s", "an input's pulse width"};
inline constexpr Range input_start_s{0.0, 3600.0, false, "s", "when an input starts in a pass"};
// Points of a START:STOP:STEP grid.
inline constexpr std::size_t grid_points = 10000;
}  // namespace limits

// "" when v lies in r, else why not ("must be in [0, 10] s (a delay of a
// piloted loop)").
std::string range_violation(double v, const Range& r);

// v when lo <= v <= hi (lo < v when open) and finite; InputError(field,
// value, "must be in [lo, hi] UNIT (why)") otherwise.
double check_range(const std::string& field, double v, const Range& r);
// As check_range for a whole number (run counts, sizes).
long long check_count(const std::string& field, long long v, const Range& r);

}  // namespace reckon
