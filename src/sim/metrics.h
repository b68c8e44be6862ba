#pragma once
// Run metrics (issue 5 item 5), from time histories on the stick grid.
//
//  RMSTE (eq. F.1, adjusted for the delay as Appendix F.3.1 says): the error
//    theta_T(t) - theta_D(t + shift), where theta_D is the delayed pitch the
//    display shows and `shift` is the delay the display compensates (the
//    predictor's horizon; 0 without a compensator), so that "the error due
//    solely to the imposed time displacement between the two data streams"
//    is not counted. With theta_D(t) = theta(t - total_delay) this is
//    theta_T(t) - theta(t - (total_delay - shift)).
//  RMSDE (eq. F.2): theta_T - theta_pred (the displayed pitch).
//  pct_desired / pct_adequate: percent of samples with |tracking error| within
//    the desired / adequate band (5 and 10 mil by default, Section 5.1.2).
//  overshoot: per task step, the largest excursion past the new command in
//    the step's direction before the next command change, as a percentage of
//    the step size; the maximum over the steps.
//  PIO flag: a sustained or divergent oscillation of the tracking error:
//    >= pio_half_cycles consecutive half-cycles (between zero crossings of the
//    error) each shorter than pio_max_half_period_s and with a peak of at
//    least pio_amplitude; or a run of >= 4 such half-cycles with growing
//    peaks; or a non-finite / runaway (|theta| > 90 deg) response.
#include <vector>

namespace reckon::sim {

struct MetricOptions {
  double desired_rad = 0.005;   // 5 mil
  double adequate_rad = 0.010;  // 10 mil
  double pio_amplitude_rad = 0.0174533;  // 1 deg
  int pio_half_cycles = 6;
  double pio_max_half_period_s = 2.0;  // half-cycles slower than this (< ~1.6 rad/s) are not PIO
  double start_s = 0.0;  // metrics window start
  void validate() const;
};

// The oscillation of the tracking error, in half-cycles between its zero
// crossings: a half-cycle "qualifies" when it is shorter than
// pio_max_half_period_s and peaks at pio_amplitude or more. The PIO flag is
// longest_run >= pio_half_cycles or longest_growing >= 4 (a run whose peaks
// each grow by more than 5 %).
struct OscillationSummary {
  int qualifying_half_cycles = 0;  // in the whole record
  int longest_run = 0;             // consecutive qualifying half-cycles
  int longest_growing = 0;         // consecutive qualifying, each peak > 1.05 x the previous
  double largest_peak_rad = 0;     // of the qualifying half-cycles
  double oscillating_s = 0;        // total length of the qualifying half-cycles (persistence)
  bool pio(const MetricOptions& opt) const { return longest_run >= opt.pio_half_cycles || longest_growing >= 4; }
};

struct RunMetrics {
  double rmste_rad = 0, rmsde_rad = 0;
  double pct_desired = 0, pct_adequate = 0;
  double overshoot_pct = 0;
  bool pio = false;
  bool diverged = false;
  int samples = 0;
  OscillationSummary oscillation;  // of the tracking error (empty when diverged)
};

struct StepInfo {
  double t_s, from_rad, to_rad;
};

// t: sample times; theta_T, tracking error e_T, display error e_D at them.
RunMetrics compute_metrics(const std::vector<double>& t, const std::vector<double>& theta_T,
                           const std::vector<double>& e_track, const std::vector<double>& e_display,
                           const std::vector<double>& theta_true, const std::vector<StepInfo>& steps,
                           const MetricOptions& opt, int n);

// The PIO detector alone on an error history sampled at dt_s.
bool detect_pio(const double* e, int n, double dt_s, const MetricOptions& opt);
// The half-cycle analysis behind it.
OscillationSummary analyse_oscillation(const double* e, int n, double dt_s, const MetricOptions& opt);

}  // namespace reckon::sim
