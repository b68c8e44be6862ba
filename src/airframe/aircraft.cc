#include "airframe/aircraft.h"

#include <algorithm>

#include "airframe/short_period.h"
#include "airframe/validate.h"
#include "common/error.h"
#include "lti/connect.h"

namespace reckon::airframe {

namespace {

const lti::Signal kElevatorCommand{"delta_e_cmd", "rad"};

// Chain of SISO blocks, each realised with its states named after it.
lti::StateSpace chain(const std::vector<Block>& blocks, const lti::Signal& signal, lti::StateSpace sys) {
  for (const Block& b : blocks) sys = lti::series(sys, realise(b, signal));
  return sys;
}

lti::StateSpace identity(const lti::Signal& signal) {
  lti::StateSpace s = lti::gain(lti::Matrix::Identity(1, 1));
  s.inputs = {signal};
  s.outputs = {signal};
  return s;
}

// Put alpha, q, theta first (in that order), the other states after them in
// their present order.
lti::StateSpace airframe_states_first(const lti::StateSpace& sys) {
  std::vector<int> order;
  for (const char* name : {"alpha", "q", "theta"})
    for (int i = 0; i < sys.n_states(); ++i)
      if (sys.states[i].name == name) order.push_back(i);
  for (int i = 0; i < sys.n_states(); ++i)
    if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
  const lti::StateSpace p = permute_states(sys, order);
  // x + 0.0 turns the -0.0 of products like 0 * (-K_G) into +0.0, so files
  // and JSON do not show "-0.0".
  lti::StateSpace out(p.A().array() + 0.0, p.B().array() + 0.0, p.C().array() + 0.0, p.D().array() + 0.0, p.delay_s());
  out.name = p.name;
  out.inputs = p.inputs;
  out.outputs = p.outputs;
  out.states = p.states;
  return out;
}

}  // namespace

lti::StateSpace Aircraft::short_period() const {
  lti::StateSpace sys = short_period_model(derivatives);
  sys.name = name + " short period";
  return sys;
}

lti::StateSpace Aircraft::pitch_model() const {
  // Elevator command -> actuators -> airframe (outputs theta, q).
  lti::StateSpace forward = chain(actuators, {"delta_e", "rad"}, identity(kElevatorCommand));
  forward = lti::series(forward, pitch_attitude_model(derivatives));
  const ControlMode* m = active_mode();
  if (m && m->pitch_rate_feedback) {
    // delta_e_cmd = delta_e_pilot + K_q W(s) q (blocks.h): positive feedback
    // of a block whose sign already opposes the rate.
    forward = lti::feedback(forward, pitch_rate_feedback_block(*m->pitch_rate_feedback), +1);
  }
  // Keep the theta output only.
  lti::Matrix pick(1, 2);
  pick << 1.0, 0.0;
  lti::StateSpace select = lti::gain(pick);
  select.inputs = forward.outputs;
  select.outputs = {{"theta", "rad"}};
  lti::StateSpace sys = lti::series(forward, select);
  sys.inputs = {kElevatorCommand};
  sys = airframe_states_first(sys);
  sys.name = name + " pitch model (elevator command -> theta)";
  return sys;
}

lti::StateSpace Aircraft::pilot_model() const {
  // x_s (positive aft) -> delta_e_cmd = -K_G x_s (trailing edge up) -> prefilters.
  lti::StateSpace stick = lti::gain(lti::Matrix::Constant(1, 1, -stick_gain));
  stick.inputs = {{"stick", stick_unit}};
  stick.outputs = {kElevatorCommand};
  const ControlMode* m = active_mode();
  lti::StateSpace sys = m ? chain(m->prefilters, kElevatorCommand, stick) : stick;
  sys = lti::series(sys, pitch_model());
  sys.inputs = {{"stick", stick_unit}};
  sys.outputs = {{"theta", "rad"}};
  sys = airframe_states_first(sys);
  sys.set_delay_s(delay_s);
  sys.name = name + (m ? " (" + m->name + ")" : "") + " theta per aft stick";
  return sys;
}

LiteralFactors Aircraft::literal_factors() const { return airframe::literal_factors(derivatives); }

const ControlMode* Aircraft::active_mode() const {
  for (const ControlMode& m : modes)
    if (m.name == mode) return &m;
  return nullptr;
}

std::vector<std::string> Aircraft::mode_names() const {
  std::vector<std::string> out;
  for (const ControlMode& m : modes) out.push_back(m.name);
  return out;
}

Aircraft Aircraft::with_mode(const std::string& mode_name) const {
  for (const ControlMode& m : modes)
    if (m.name == mode_name) {
      Aircraft copy = *this;
      copy.mode = mode_name;
      return copy;
    }
  std::string known;
  for (const ControlMode& m : modes) known += (known.empty() ? "" : ", ") + m.name;
  throw InputError("mode", mode_name,
                   "unknown control mode of " + name + (known.empty() ? " (it has none)" : "; known: " + known));
}

void Aircraft::validate() const {
  airframe::validate(derivatives, "derivatives");
  require_non_negative(delay_s, "delay_s");
  require_non_negative(elevator_deadband_rad, "elevator_deadband");
  require_positive(elevator_limit_rad, "elevator_limit");
  require_positive(stick_gain, "stick_gain");
  for (size_t i = 0; i < actuators.size(); ++i) airframe::validate(actuators[i], "actuators[" + std::to_string(i) + "]");
  for (const ControlMode& m : modes) {
    for (size_t i = 0; i < m.prefilters.size(); ++i)
      airframe::validate(m.prefilters[i], "modes." + m.name + ".prefilters[" + std::to_string(i) + "]");
    if (m.pitch_rate_feedback) airframe::validate(*m.pitch_rate_feedback, "modes." + m.name + ".pitch_rate_feedback");
  }
  if (!modes.empty() && !active_mode()) throw InputError("default_mode", mode, "is not one of the aircraft's modes");
  if (modes.empty() && !mode.empty()) throw InputError("default_mode", mode, "the aircraft has no modes");
}

}  // namespace reckon::airframe
