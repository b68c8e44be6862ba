#include "studies/hq_json.h"

#include <optional>

#include "studies/json.h"

namespace reckon::studies {

using nlohmann::json;

json bandwidth_json(const hq::BandwidthResult& r) {
  json p{{"omega_180_rad_s", opt(r.omega_180_rad_s)},
         {"omega_bw_phase_rad_s", opt(r.omega_bw_phase_rad_s)},
         {"omega_bw_gain_rad_s", opt(r.omega_bw_gain_rad_s)},
         {"omega_bw_rad_s", opt(r.omega_bw_rad_s)},
         {"limited_by", r.limited_by ? json(hq::to_string(*r.limited_by)) : json(nullptr)},
         {"tau_p_s", opt(r.tau_p_s)},
         {"level", opt(r.level)},
         {"level_at_zero_tau_p", opt(r.level_at_zero_tau_p)},
         {"chr_fixed_base", opt(r.chr_fixed_base)},
         {"chr_inflight", opt(r.chr_inflight)},
         {"category", hq::to_string(r.category)}};
  if (!r.reasons.empty()) p["reasons"] = reasons_json(r.reasons);
  return p;
}

json neal_smith_json(const hq::NealSmithResult& r) {
  json p{{"variant", hq::to_string(r.variant)},
         {"bandwidth_rad_s", r.bandwidth_rad_s},
         {"pilot_delay_s", r.pilot_delay_s},
         {"integrator_added", r.integrator_added},
         {"stability_pole_rad_s", r.stability_pole_rad_s},
         {"pilot_gain", opt(r.pilot_gain)},
         {"lead_s", opt(r.lead_s)},
         {"lag_s", opt(r.lag_s)},
         {"compensation_deg", opt(r.compensation_deg)},
         {"resonance_db", opt(r.resonance_db)},
         {"resonance_rad_s", opt(r.resonance_rad_s)},
         {"droop_db", opt(r.droop_db)},
         {"phase_margin_deg", opt(r.phase_margin_deg)},
         {"closed_loop_damping", opt(r.closed_loop_damping)},
         {"level", opt(r.level)},
         {"relaxed_2db", r.relaxed_2db}};
  if (!r.reasons.empty()) p["reasons"] = reasons_json(r.reasons);
  return p;
}

json ocm_json(const hq::OcmResult& r) {
  json p{{"cost_J", r.cost_J},
         {"rms_error", r.rms_error},
         {"rms_control", r.rms_control},
         {"crossover_rad_s", opt(r.crossover_rad_s)},
         {"phase_margin_deg", opt(r.phase_margin_deg)},
         {"hqr", r.hqr},
         {"control_rate_weight", r.control_rate_weight},
         {"neuromuscular_lag_s", r.neuromuscular_lag_s},
         {"iterations", r.iterations},
         {"bacon_schmidt", {{"resonance_db", opt(r.bacon_schmidt_resonance_db)},
                            {"compensation_deg", opt(r.bacon_schmidt_compensation_deg)},
                            {"level", opt(r.bacon_schmidt_level)}}}};
  if (!r.reasons.empty()) p["reasons"] = reasons_json(r.reasons);
  return p;
}

}  // namespace reckon::studies
