#include "hq/bandwidth.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "hq/bandwidth_levels.h"
#include "hq/chr_regression.h"
#include "hq/response_walk.h"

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
  if (!sys.is_stable(true))
    throw InputError("model", "unstable", "the Bandwidth criterion is undefined for a plant with right-half-plane "
                                          "poles (free integrators are allowed)");
  if (!(opts.w_min_rad_s > 0) || !(opts.w_max_rad_s > opts.w_min_rad_s))
    throw InputError("w_max_rad_s", format_number(opts.w_max_rad_s), "analysis range must satisfy 0 < w_min < w_max");

  BandwidthResult r;
  r.category = opts.category;
  auto why = [&r](const std::string& key, const std::string& text) { r.reasons.emplace_back(key, text); };

  ResponseWalk walk(sys, opts.w_min_rad_s);
  const double phase_start = walk.last().phase_deg;

  // omega_180: the first downward crossing of -180 deg.
  int i180 = -1;
  if (phase_start > -180.0) {
    while (walk.last().w_rad_s < opts.w_max_rad_s) {
      walk.step();
      const auto& s = walk.samples();
      if (s.back().phase_deg <= -180.0) {
        i180 = static_cast<int>(s.size()) - 2;
        break;
      }
    }
  }
  auto phase_minus = [](double target) {
    return [target](const ResponseSample& x) { return x.phase_deg - target; };
  };
  double w_limit = walk.last().w_rad_s * 2;  // search range for the bandwidth crossings
  if (i180 >= 0) {
    const auto a = walk.samples()[i180], b = walk.samples()[i180 + 1];
    const double w180 = refine_crossing(walk, a, b, phase_minus(-180.0));
    r.omega_180_rad_s = w180;
    w_limit = w180;
    walk.extend_to(2.0 * w180);
    const double phi2 = walk.at(2.0 * w180).phase_deg;
    r.tau_p_s = -(phi2 + 180.0) / (kDeg * 2.0 * w180);  // eq. 2.14

    // omega_BW_gain: 6 dB above the gain at omega_180, searched below omega_180.
    const double target_db = walk.at(w180).mag_db + 6.0;
    auto gain_minus = [target_db](const ResponseSample& x) { return x.mag_db - target_db; };
    const int ig = last_downward_crossing(walk.samples(), w180, gain_minus);
    if (ig >= 0) {
      const auto ga = walk.samples()[ig];
      const auto gb = walk.samples()[ig + 1];
      // Keep the bracket below omega_180.
      const ResponseSample gb2 = gb.w_rad_s > w180 ? walk.at(ga, w180) : gb;
      r.omega_bw_gain_rad_s = refine_crossing(walk, ga, gb2, gain_minus);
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
  const int ip = last_downward_crossing(walk.samples(), w_limit, phase_minus(-135.0));
  if (ip >= 0) {
    const auto pa = walk.samples()[ip];
    const auto pb = walk.samples()[ip + 1];
    r.omega_bw_phase_rad_s = refine_crossing(walk, pa, pb, phase_minus(-135.0));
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
