#include "compensate/state_predictor.h"

#include <cmath>

#include "common/error.h"
#include "lti/connect.h"
#include "lti/matrix_exponential.h"

namespace reckon::compensate {

lti::Matrix state_row(const lti::StateSpace& sys, const std::string& name, const std::string& field) {
  for (int i = 0; i < sys.n_states(); ++i)
    if (sys.states[i].name == name) {
      lti::Matrix r = lti::Matrix::Zero(1, sys.n_states());
      r(0, i) = 1.0;
      return r;
    }
  std::string known;
  for (const auto& s : sys.states) known += (known.empty() ? "" : ", ") + s.name;
  throw InputError(field, name, "the model has no such state (states: " + known + ")");
}

std::string to_string(PredictedState p) { return p == PredictedState::q ? "q" : "theta"; }

PredictedState parse_predicted_state(const std::string& field, const std::string& text) {
  if (text == "theta") return PredictedState::theta;
  if (text == "q") return PredictedState::q;
  throw InputError(field, text, "must be theta (predicted directly) or q (predicted pitch rate, integrated)");
}

namespace {
bool has_state(const lti::StateSpace& s, const std::string& name) {
  for (const auto& st : s.states)
    if (st.name == name) return true;
  return false;
}

bool default_names(const lti::StateSpace& s) {
  for (int i = 0; i < s.n_states(); ++i)
    if (s.states[i].name != "x" + std::to_string(i + 1)) return false;
  return true;
}
}  // namespace

lti::Matrix state_selection(const lti::StateSpace& model, const lti::StateSpace& plant) {
  lti::Matrix S = lti::Matrix::Zero(model.n_states(), plant.n_states());
  if (default_names(model) || default_names(plant)) {
    if (model.n_states() > plant.n_states())
      throw InputError("predictor model", std::to_string(model.n_states()) + " states",
                       "has more states than the aircraft it compensates (" + std::to_string(plant.n_states()) + ")");
    for (int i = 0; i < model.n_states(); ++i) S(i, i) = 1.0;
    return S;
  }
  for (int i = 0; i < model.n_states(); ++i) S.row(i) = state_row(plant, model.states[i].name, "predictor model state");
  return S;
}

lti::StateSpace static_gain(double g) {
  return lti::StateSpace(lti::Matrix(0, 0), lti::Matrix(0, 1), lti::Matrix(1, 0), lti::Matrix::Constant(1, 1, g));
}

lti::StateSpace integrator() {
  lti::StateSpace s(lti::Matrix::Zero(1, 1), lti::Matrix::Ones(1, 1), lti::Matrix::Ones(1, 1), lti::Matrix::Zero(1, 1));
  s.states = {{"theta_pred", "rad"}};
  return s;
}

StatePredictor::StatePredictor(const lti::StateSpace& model, const StatePredictorOptions& o) : model_(model), options_(o) {
  if (model.n_inputs() != 1) throw InputError("predictor model inputs", std::to_string(model.n_inputs()), "must be 1 (the stick)");
  if (!std::isfinite(o.delay_s) || o.delay_s < 0) throw InputError("delay", format_number(o.delay_s), "must be finite and >= 0");
  o.input.validate();
  integrate_ = o.predict == PredictedState::q;
  if (o.predict == PredictedState::theta && !has_state(model, "theta") && model.n_outputs() == 1) {
    // A state-space model without a state named theta (a JSON file with
    // default names): predict its output, theta by the model contract --
    // eq. 3.8 as printed, z = C phi x + C Phi B u.
    if (model.D().norm() != 0)
      throw InputError("predict", "theta", "the model has no state named theta and its output has a direct feedthrough D");
    K_ = model.C();
  } else {
    K_ = state_row(model, to_string(o.predict), "predict");
  }
  const lti::DelayIntegral d = lti::van_loan(model.A(), model.B(), o.delay_s);  // eq. 4.11-4.12
  phi_ = d.phi;
  gamma_ = d.gamma;
}

lti::DelayedSystem StatePredictor::pilot_view(const lti::StateSpace& plant, double additional_delay_s) const {
  const lti::Matrix S = state_selection(model_, plant);
  lti::StateSpace delayed(plant.A(), plant.B(), K_ * phi_ * S, lti::Matrix::Zero(1, 1), plant.delay_s());
  lti::StateSpace now = static_gain(K_gamma());
  if (integrate_) {
    delayed = lti::series(delayed, integrator());
    delayed.set_delay_s(plant.delay_s());
    now = lti::series(now, integrator());
  }
  return lti::DelayedSystem({{delayed, additional_delay_s}, {now, 0.0}});
}

DiscreteStatePredictor::DiscreteStatePredictor(const StatePredictor& p, double dt_s)
    : A_(p.model().A()),
      B_(p.model().B()),
      K_(p.K()),
      tau_s_(p.options().delay_s),
      K_phi_(p.K_phi()), K_gamma_(p.K_gamma()), input_(p.options().input), integrate_(p.integrates()), dt_s_(dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0) throw InputError("dt_s", format_number(dt_s), "must be finite and > 0");
}

double DiscreteStatePredictor::step(const lti::Vector& x, double stick) {
  const double z = K_phi_.row(0).dot(x) + K_gamma_ * input_.apply(stick);
  if (!integrate_) return z;
  theta_ += dt_s_ * z;
  return theta_;
}

void DiscreteStatePredictor::reset(double theta0) { theta_ = theta0; }

void DiscreteStatePredictor::allow_horizon_changes(double max_horizon_s) {
  gains_ = HorizonGains(A_, B_, K_, max_horizon_s);
}

void DiscreteStatePredictor::set_horizon_s(double tau_s) {
  if (gains_.empty()) throw InputError("horizon_s", format_number(tau_s), "call allow_horizon_changes() first (it builds the gains table)");
  K_gamma_ = gains_.evaluate(tau_s, K_phi_);
  tau_s_ = tau_s;
}

}  // namespace reckon::compensate
