#include "hq/bandwidth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "hq/bandwidth_levels.h"
#include "hq/chr_regression.h"
#include "hq/response_walk.h"
#include "hq/root_finding.h"

namespace reckon::hq {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Index i of the last sample pair (i, i+1) with f(i) >= 0 > f(i+1) among
// samples below w_limit, or -1.
template <class F>
int last_downward_crossing(const std::vector<ResponseSample>& s, double w_limit, F f) {
  int found = -1;
  for (std::size_t i = 0; i + 1 < s.size() && s[i].w_rad_s < w_limit; ++i)
    if (f(s[i]) >= 0 && f(s[i + 1]) < 0) found = static_cast<int>(i);
  return found;
}

}  // namespace

std::string to_string(BandwidthLimit l) { return l == BandwidthLimit::gain ? "gain" : "phase"; }

BandwidthResult bandwidth(const lti::DelayedSystem& sys, const BandwidthOptions& opts) {
  return BandwidthSweep(sys, opts).at(0.0);
}

BandwidthSweep::BandwidthSweep(const lti::DelayedSystem& sys, const BandwidthOptions& opts) : opts_(opts) {
  if (!(opts.w_min_rad_s > 0) || !(opts.w_max_rad_s > opts.w_min_rad_s) || !std::isfinite(opts.w_max_rad_s))
    throw InputError("w_max_rad_s", format_number(opts.w_max_rad_s), "analysis range must satisfy 0 < w_min < w_max");
  require_nonzero_response(sys);
  if (!sys.is_stable(true))
    throw InputError("model", "unstable", "the Bandwidth criterion is undefined for a plant with right-half-plane "
                                          "poles (free integrators are allowed)");
  common_delay_s_ = min_path_delay_s(sys);
  g1_ = FactoredResponse(sys, FactoredResponse::Evaluation::partial_fractions).with_extra_delay(-common_delay_s_);
  const double w0 = opts.w_min_rad_s;
  const double anchor = sys.bode({w0}).phase_deg.at(0) + w0 * common_delay_s_ * kDeg;
  // The walk holds its own copy of G1 (not `this`): a sweep may be moved.
  walk_.emplace([g1 = g1_](double w) { return g1(w); }, w0, anchor, max_path_delay_s(sys) - common_delay_s_);
}

BandwidthResult BandwidthSweep::at(double extra_delay_s) const {
  if (!(extra_delay_s >= 0) || !std::isfinite(extra_delay_s))
    throw InputError("delay_s", format_number(extra_delay_s), "must be finite and >= 0");
  const BandwidthOptions& opts = opts_;
  const double tau = common_delay_s_ + extra_delay_s;
  ResponseWalk& walk = *walk_;
  const std::vector<ResponseSample>& s = walk.samples();  // the vector itself: valid as the walk grows
  auto sample = [&](std::size_t i) -> const ResponseSample& {
    while (s.size() <= i) walk.step();
    return s[i];
  };
  // The exact-delay phase at a grid sample, and at any w continued from the
  // sample `from` below it (G1 turns by at most 2 deg across a step).
  auto phase = [&](std::size_t i) {
    const ResponseSample& x = sample(i);
    return x.phase_deg - x.w_rad_s * tau * kDeg;
  };
  auto phase_at = [&](std::size_t from, double w) {
    return s[from].phase_deg + std::arg(g1_(w) * std::conj(s[from].g)) * kDeg - w * tau * kDeg;
  };
  // With the delay's unit factor, as G itself is evaluated (the same rounding).
  auto mag_at = [&](double w) { return 10.0 * std::log10(std::norm(g1_(w) * std::polar(1.0, -w * tau))); };
  // Brent on ln w inside [a, b] (b within the step above sample `from`).
  auto refine = [](double a, double b, const auto& f) {
    return std::exp(brent_root([&](double lnw) { return f(std::exp(lnw)); }, std::log(a), std::log(b), 1e-14));
  };
  // The sample at or below w (w inside the grid).
  auto below = [&](double w) {
    auto it = std::upper_bound(s.begin(), s.end(), w, [](double x, const ResponseSample& y) { return x < y.w_rad_s; });
    return static_cast<std::size_t>(it - s.begin()) - 1;
  };

  BandwidthResult r;
  r.category = opts.category;
  auto why = [&r](const std::string& key, const std::string& text) { r.reasons.emplace_back(key, text); };
  const double phase_start = phase(0);

  // omega_180: the first downward crossing of -180 deg below w_max.
  int i180 = -1;
  if (phase_start > -180.0) {
    for (std::size_t i = 0; sample(i).w_rad_s < opts.w_max_rad_s; ++i)
      if (phase(i + 1) <= -180.0) {
        i180 = static_cast<int>(i);
        break;
      }
  }
  // The search range for the bandwidth crossings: below omega_180; the
  // range walked to w_max when the phase never reaches -180 deg; none when
  // it starts below.
  double w_limit = 0;
  std::size_t n_scan = 1;
  if (phase_start > -180.0 && i180 < 0) {
    std::size_t i_max = 0;  // the first sample at or above w_max
    while (sample(i_max).w_rad_s < opts.w_max_rad_s) ++i_max;
    w_limit = s[i_max].w_rad_s * 2;
    n_scan = i_max + 1;
  }
  if (i180 >= 0) {
    const auto a = static_cast<std::size_t>(i180);
    const double w180 = refine(s[a].w_rad_s, s[a + 1].w_rad_s, [&](double w) { return phase_at(a, w) + 180.0; });
    r.omega_180_rad_s = w180;
    w_limit = w180;
    walk.extend_to(2.0 * w180);
    n_scan = s.size();
    const double phi2 = phase_at(below(2.0 * w180), 2.0 * w180);
    r.tau_p_s = -(phi2 + 180.0) / (kDeg * 2.0 * w180);  // eq. 2.14

    // omega_BW_gain: 6 dB above the gain at omega_180, searched below omega_180.
    const double target_db = mag_at(w180) + 6.0;
    auto gain_minus = [target_db](const ResponseSample& x) { return x.mag_db - target_db; };
    const int ig = last_downward_crossing(s, w180, gain_minus);
    if (ig >= 0) {
      const auto g = static_cast<std::size_t>(ig);
      // Keep the bracket below omega_180.
      const double wb = std::min(s[g + 1].w_rad_s, w180);
      r.omega_bw_gain_rad_s = refine(s[g].w_rad_s, wb, [&](double w) { return mag_at(w) - target_db; });
    } else {
      why("omega_bw_gain_rad_s", "the gain never exceeds the gain at omega_180 by 6 dB above w_min");
    }
  } else if (phase_start <= -180.0) {
    why("omega_180_rad_s", "the phase is already below -180 deg at the lowest analysed frequency");
    why("tau_p_s", "omega_180 undefined");
    why("omega_bw_gain_rad_s", "omega_180 undefined");
  } else {
    why("omega_180_rad_s", "the phase never reaches -180 deg up to w_max = " + format_number(opts.w_max_rad_s) + " rad/s");
    why("tau_p_s", "omega_180 undefined (phase never reaches -180 deg)");
    why("omega_bw_gain_rad_s", "omega_180 undefined (no gain margin to read)");
  }

  // omega_BW_phase: the last downward crossing of -135 deg below omega_180.
  int ip = -1;
  for (std::size_t i = 0; i + 1 < n_scan && s[i].w_rad_s < w_limit; ++i)
    if (phase(i) + 135.0 >= 0 && phase(i + 1) + 135.0 < 0) ip = static_cast<int>(i);
  if (ip >= 0) {
    const auto a = static_cast<std::size_t>(ip);
    r.omega_bw_phase_rad_s = refine(s[a].w_rad_s, s[a + 1].w_rad_s, [&](double w) { return phase_at(a, w) + 135.0; });
  } else if (phase_start < -135.0) {
    why("omega_bw_phase_rad_s", "the phase is already below -135 deg at the lowest analysed frequency");
  } else {
    why("omega_bw_phase_rad_s", "the phase never reaches -135 deg in the analysed range: bandwidth above range");
  }

  if (r.omega_bw_gain_rad_s && r.omega_bw_phase_rad_s) {
    const bool gain = *r.omega_bw_gain_rad_s < *r.omega_bw_phase_rad_s;
    r.limited_by = gain ? BandwidthLimit::gain : BandwidthLimit::phase;
    r.omega_bw_rad_s = gain ? r.omega_bw_gain_rad_s : r.omega_bw_phase_rad_s;
  } else if (r.omega_bw_phase_rad_s) {
    r.limited_by = BandwidthLimit::phase;
    r.omega_bw_rad_s = r.omega_bw_phase_rad_s;
  } else if (r.omega_bw_gain_rad_s) {
    r.limited_by = BandwidthLimit::gain;
    r.omega_bw_rad_s = r.omega_bw_gain_rad_s;
  } else {
    why("omega_bw_rad_s", "neither the gain nor the phase bandwidth is defined");
  }

  if (r.omega_bw_rad_s && r.tau_p_s) {
    r.level = bandwidth_level(opts.category, *r.omega_bw_rad_s, *r.tau_p_s);
    r.chr_fixed_base = chr_fixed_base(*r.omega_bw_rad_s, *r.tau_p_s);
    r.chr_inflight = chr_inflight(*r.omega_bw_rad_s, *r.tau_p_s);
  } else {
    const std::string missing = r.omega_bw_rad_s ? "tau_p undefined" : "omega_BW undefined";
    why("level", missing);
    why("chr_fixed_base", missing);
    why("chr_inflight", missing);
    if (r.omega_bw_rad_s && phase_start > -180.0 && !r.omega_180_rad_s) {
      r.level_at_zero_tau_p = bandwidth_level(opts.category, *r.omega_bw_rad_s, 0.0);
    }
  }
  if (!r.level && !r.level_at_zero_tau_p)
    why("level_at_zero_tau_p", r.omega_bw_rad_s ? "the phase starts below -180 deg" : "omega_BW undefined");
  return r;
}

}  // namespace reckon::hq
