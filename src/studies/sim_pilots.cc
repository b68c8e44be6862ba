#include "studies/sim_pilots.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "common/error.h"
#include "hq/category.h"
#include "hq/neal_smith.h"
#include "hq/ocm.h"
#include "lti/analysis.h"
#include "lti/connect.h"
#include "lti/transfer_function.h"

namespace reckon::studies {

namespace sm = reckon::sim;

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

// The distinct reasons (hq repeats one per empty field).
std::string reasons_text(const std::vector<std::pair<std::string, std::string>>& reasons) {
  std::vector<std::string> seen;
  std::string out;
  for (const auto& r : reasons) {
    if (std::find(seen.begin(), seen.end(), r.second) != seen.end()) continue;
    seen.push_back(r.second);
    out += (out.empty() ? "" : "; ") + r.second;
  }
  return out.empty() ? "no reason given" : out;
}

// The pilot-vehicle loop's margins over the band a pilot closes the loop in.
void add_margins(sm::PilotSpec& p, const lti::Margins& m) {
  if (m.gain_margin_db) p.report.emplace_back("gain_margin_db", *m.gain_margin_db);
  if (m.phase_crossover_rad_s) p.report.emplace_back("phase_crossover_rad_s", *m.phase_crossover_rad_s);
  if (m.phase_margin_deg) p.report.emplace_back("phase_margin_deg", *m.phase_margin_deg);
  if (m.gain_crossover_rad_s) p.report.emplace_back("crossover_rad_s", *m.gain_crossover_rad_s);
}

sm::PilotSpec neal_smith_pilot(const sm::PilotRequest& rq, const sm::LoopConfig& c, const lti::DelayedSystem& seen) {
  hq::NealSmithOptions o;
  o.variant = rq.variant;
  o.category = rq.category;
  if (rq.bandwidth_rad_s > 0) o.bandwidth_rad_s = rq.bandwidth_rad_s;
  o.droop_db = rq.droop_db;
  const hq::NealSmithResult r = hq::neal_smith(seen, o);
  if (!r.pilot_gain || !r.lead_s)
    throw InputError("pilot.from", "analysis", "the Neal-Smith analysis finds no pilot for this loop (" + reasons_text(r.reasons) + ")");
  sm::PilotSpec p = c.pilot;
  p.kind = sm::PilotKind::neal_smith;
  p.gain = *r.pilot_gain;
  p.lead_s = *r.lead_s;
  p.lag_s = r.lag_s.value_or(0.0);
  p.delay_s = r.pilot_delay_s;
  p.integrator = r.integrator_added;
  p.source = "hq Neal-Smith analysis (" + hq::to_string(r.variant) + ", bandwidth " + format_number(r.bandwidth_rad_s) +
             " rad/s) of the loop at total delay " + format_number(c.delays.total_s(c.rates.display_hz)) + " s" +
             (c.compensator.active() ? " seen through " + c.compensator.spec : "") + ", plus the fast pole " +
             format_number(p.fast_pole_rad_s) + "/(s+" + format_number(p.fast_pole_rad_s) + ") (thesis 3.2.2)";
  p.report.emplace_back("bandwidth_rad_s", r.bandwidth_rad_s);
  if (r.compensation_deg) p.report.emplace_back("neal_smith_compensation_deg", *r.compensation_deg);
  if (r.resonance_db) p.report.emplace_back("neal_smith_resonance_db", *r.resonance_db);
  if (r.droop_db) p.report.emplace_back("neal_smith_droop_db", *r.droop_db);
  if (r.phase_margin_deg) p.report.emplace_back("neal_smith_phase_margin_deg", *r.phase_margin_deg);
  if (r.level) p.report.emplace_back("neal_smith_level", *r.level);
  add_margins(p, lti::margins(pilot_vehicle_loop(p, seen), 1e-2, 1e2));
  return p;
}

sm::PilotSpec ocm_pilot(const sm::PilotRequest& rq, const sm::LoopConfig& c, const lti::DelayedSystem& seen) {
  hq::OcmOptions o;
  o.observation_delay_s = rq.observation_delay_s;
  o.observation_noise_ratio = rq.observation_noise_ratio;
  o.motor_noise_ratio = rq.motor_noise_ratio;
  o.neuromuscular_lag_s = rq.neuromuscular_lag_s;
  o.forcing_bandwidth_rad_s = rq.forcing_bandwidth_rad_s;
  o.pade_order = rq.pade_order;
  hq::OcmPilot op;
  try {
    op = hq::ocm_pilot(seen, o);
  } catch (const InputError& e) {
    throw InputError("pilot.model", "ocm", std::string("the OCM has no solution for this loop: ") + e.what());
  } catch (const NumericalError& e) {
    throw InputError("pilot.model", "ocm", std::string("the OCM has no solution for this loop: ") + e.what());
  }
  const lti::KalmanPredictorRegulator& k = op.regulator;
  sm::PilotSpec p = c.pilot;
  p.kind = sm::PilotKind::ocm;
  p.ocm = std::make_shared<const lti::KalmanPredictorRegulator>(k);
  p.delay_s = k.delay_s;
  p.source = "hq OCM solution (omega_w " + format_number(o.forcing_bandwidth_rad_s) + " rad/s, rho_y " +
             format_number(o.observation_noise_ratio) + ", rho_u " + format_number(o.motor_noise_ratio) + ", tau_N " +
             format_number(o.neuromuscular_lag_s) + " s, Pade " + std::to_string(o.pade_order) +
             ") of the loop at total delay " + format_number(c.delays.total_s(c.rates.display_hz)) + " s" +
             (c.compensator.active() ? " seen through " + c.compensator.spec : "");
  const hq::OcmResult& r = op.result;
  const double s = p.command_rms_rad;  // the OCM is linear in the command scale
  p.report.emplace_back("observation_noise_ratio", o.observation_noise_ratio);
  p.report.emplace_back("motor_noise_ratio", o.motor_noise_ratio);
  p.report.emplace_back("forcing_bandwidth_rad_s", o.forcing_bandwidth_rad_s);
  p.report.emplace_back("pade_order", o.pade_order);
  p.report.emplace_back("ocm_states", static_cast<double>(k.A.rows()));
  p.report.emplace_back("predicted_rms_error_deg", r.rms_error * s * kDeg);
  p.report.emplace_back("predicted_rms_stick", r.rms_control * s);
  p.report.emplace_back("cost_J", r.cost_J);
  p.report.emplace_back("hqr", r.hqr);
  p.report.emplace_back("control_rate_weight", r.control_rate_weight);
  p.report.emplace_back("neuromuscular_lag_s", r.neuromuscular_lag_s);
  p.report.emplace_back("iterations", r.iterations);
  p.report.emplace_back("observation_noise_e", k.observation_noise[0] * s * s);
  p.report.emplace_back("observation_noise_e_dot", k.observation_noise[1] * s * s);
  p.report.emplace_back("motor_noise", k.motor_noise * s * s);
  if (r.phase_margin_deg) p.report.emplace_back("phase_margin_deg", *r.phase_margin_deg);
  if (r.crossover_rad_s) p.report.emplace_back("crossover_rad_s", *r.crossover_rad_s);
  return p;
}

}  // namespace

lti::DelayedSystem analysed_loop(const sm::LoopConfig& c) {
  lti::StateSpace plant = c.aircraft.pilot_model();
  plant.set_delay_s(c.delays.uplink_s + c.delays.downlink_s);
  const double additional = c.delays.additional_effective_s(c.rates.display_hz);
  if (c.compensator.active()) {
    if (!c.compensator.pilot_view)
      throw InputError("compensator.spec", c.compensator.spec, "has no linear face for the pilot analysis");
    return c.compensator.pilot_view(plant, additional);
  }
  return lti::DelayedSystem(plant, additional);
}

lti::DelayedSystem pilot_vehicle_loop(const sm::PilotSpec& pilot, const lti::DelayedSystem& seen) {
  lti::StateSpace yp = lti::to_state_space(sm::pilot_transfer_function(pilot, nullptr));
  yp.set_delay_s(0.0);
  std::vector<lti::DelayedTerm> terms;
  for (const lti::DelayedTerm& t : seen.terms()) terms.push_back({lti::series(yp, t.sys), t.delay_s + pilot.delay_s});
  return lti::DelayedSystem(terms);
}

sm::PilotSpec resolve_sim_pilot(const sm::PilotRequest& rq, const sm::LoopConfig& c) {
  const lti::DelayedSystem seen = analysed_loop(c);
  if (rq.kind == sm::PilotRequestKind::neal_smith_analysis) return neal_smith_pilot(rq, c, seen);
  if (rq.kind == sm::PilotRequestKind::ocm) return ocm_pilot(rq, c, seen);
  return c.pilot;
}

sm::PilotResolver sim_pilot_resolver() { return resolve_sim_pilot; }

}  // namespace reckon::studies
