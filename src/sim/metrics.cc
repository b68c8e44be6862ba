#include "sim/metrics.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace reckon::sim {

void MetricOptions::validate() const {
  if (!(desired_rad > 0)) throw InputError("metrics.desired_mil", format_number(desired_rad * 1000), "must be > 0");
  if (!(adequate_rad >= desired_rad))
    throw InputError("metrics.adequate_mil", format_number(adequate_rad * 1000), "must be >= desired_mil");
  if (!(pio_amplitude_rad > 0))
    throw InputError("metrics.pio_amplitude_deg", format_number(pio_amplitude_rad * 57.29577951308232), "must be > 0");
  if (pio_half_cycles < 2) throw InputError("metrics.pio_half_cycles", std::to_string(pio_half_cycles), "must be >= 2");
  if (!(pio_max_half_period_s > 0))
    throw InputError("metrics.pio_max_half_period_s", format_number(pio_max_half_period_s), "must be > 0");
  if (!(start_s >= 0)) throw InputError("metrics.start_s", format_number(start_s), "must be >= 0");
}

OscillationSummary analyse_oscillation(const double* e, int n, double dt, const MetricOptions& opt) {
  OscillationSummary o;
  int run = 0, growing = 0;
  double prev_peak = 0;
  int last_cross = -1;
  double peak = 0;
  for (int i = 1; i < n; ++i) {
    peak = std::max(peak, std::abs(e[i]));
    const bool cross = (e[i - 1] < 0) != (e[i] < 0);
    if (!cross) continue;
    if (last_cross >= 0) {
      const double half = (i - last_cross) * dt;
      if (half <= opt.pio_max_half_period_s && peak >= opt.pio_amplitude_rad) {
        ++run;
        growing = (peak > prev_peak * 1.05 && run > 1) ? growing + 1 : 1;
        ++o.qualifying_half_cycles;
        o.longest_run = std::max(o.longest_run, run);
        o.longest_growing = std::max(o.longest_growing, growing);
        o.largest_peak_rad = std::max(o.largest_peak_rad, peak);
        o.oscillating_s += half;
      } else {
        run = 0;
        growing = 0;
      }
      prev_peak = peak;
    }
    last_cross = i;
    peak = 0;
  }
  return o;
}

bool detect_pio(const double* e, int n, double dt, const MetricOptions& opt) {
  return analyse_oscillation(e, n, dt, opt).pio(opt);
}

RunMetrics compute_metrics(const std::vector<double>& t, const std::vector<double>& theta_T,
                           const std::vector<double>& e_track, const std::vector<double>& e_display,
                           const std::vector<double>& theta_true, const std::vector<StepInfo>& steps,
                           const MetricOptions& opt, int n) {
  RunMetrics m;
  double s2t = 0, s2d = 0;
  int in_d = 0, in_a = 0, count = 0, first = -1;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(e_track[i]) || !std::isfinite(e_display[i]) || std::abs(theta_true[i]) > 1.5707963) {
      m.diverged = true;
      m.pio = true;
    }
    if (t[i] < opt.start_s) continue;
    if (first < 0) first = i;
    ++count;
    s2t += e_track[i] * e_track[i];
    s2d += e_display[i] * e_display[i];
    const double a = std::abs(e_track[i]);
    if (a <= opt.desired_rad) ++in_d;
    if (a <= opt.adequate_rad) ++in_a;
  }
  m.samples = count;
  if (count > 0) {
    m.rmste_rad = std::sqrt(s2t / count);
    m.rmsde_rad = std::sqrt(s2d / count);
    m.pct_desired = 100.0 * in_d / count;
    m.pct_adequate = 100.0 * in_a / count;
  }
  if (m.diverged) {
    m.rmste_rad = std::isfinite(m.rmste_rad) ? m.rmste_rad : INFINITY;
    return m;
  }
  // Overshoot per step: excursion of theta_T - e_track (the adjusted pitch)
  // past the new command until the next step.
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const double size = steps[k].to_rad - steps[k].from_rad;
    if (size == 0) continue;
    const double t_end = k + 1 < steps.size() ? steps[k + 1].t_s : (n > 0 ? t[n - 1] : 0.0);
    double worst = 0;
    // t is increasing: the step's first sample by bisection, not a scan from 0.
    const auto i0 = static_cast<int>(std::lower_bound(t.begin(), t.begin() + n, steps[k].t_s) - t.begin());
    for (int i = i0; i < n; ++i) {
      if (t[i] >= t_end || std::abs(theta_T[i] - steps[k].to_rad) > 1e-9) break;
      const double pitch = theta_T[i] - e_track[i];
      worst = std::max(worst, (pitch - steps[k].to_rad) / size);
    }
    m.overshoot_pct = std::max(m.overshoot_pct, 100.0 * worst);
  }
  if (first >= 0 && n > first + 1) {
    m.oscillation = analyse_oscillation(e_track.data() + first, n - first, t[first + 1] - t[first], opt);
    m.pio = m.oscillation.pio(opt);
  }
  return m;
}

}  // namespace reckon::sim
