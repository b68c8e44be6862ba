#pragma once
// The full-state predictor (thesis Sections 2.5.3, 3.3 and 4.2).
//
// With the input held constant over the delay interval tau (eq. 4.10),
//
//   x(t0 + tau) = phi x(t0) + Gamma u(t0),   phi = e^{A tau},
//   Gamma = Phi B = int_0^tau e^{A s} ds B                       (eq. 4.11-4.12)
//
// computed by the Van Loan block exponential (valid for singular A, which
// eq. 4.11's A^{-1} is not). The predicted output is
//
//   z_pred = K phi x + K Gamma u      (eq. 3.8, 4.13 with K = C: C phi, C Phi B K_G)
//
// where x is the telemetered (delayed) state and u the pilot's current
// stick: stick units with the pilot's sign, so B already carries -K_G and
// K Gamma is eq. 4.13's C Phi B K_G. When K picks the pitch rate (the
// flight-tested (alpha, q) algorithm) the prediction is integrated to pitch
// (Section 4.2); with theta a model state it is predicted directly.
//
// The predictor's model may differ from the aircraft it compensates (a
// perturbed model, Section 3.3.3.1): it reads the aircraft's states through
// a selection by state name (alpha, q, theta, ...).
#include <string>
#include <vector>

#include "compensate/horizon_gains.h"
#include "compensate/input_model.h"
#include "lti/delayed_system.h"
#include "lti/state_space.h"

namespace reckon::compensate {

// The model state whose prediction is shown: theta (predicted directly) or
// q (the predicted pitch rate, integrated to pitch; Section 4.2).
enum class PredictedState { theta, q };
std::string to_string(PredictedState p);  // "theta", "q": also the model state names
// InputError naming `field` for anything but theta or q.
PredictedState parse_predicted_state(const std::string& field, const std::string& text);

struct StatePredictorOptions {
  double delay_s = 0.0;                           // tau, the delay compensated
  PredictedState predict = PredictedState::theta;  // shown state (q: then integrated)
  InputModel input;              // deadband / limits in the predictor's model (discrete face only)
};

// Row picking the named state of `sys`; InputError if it has no such state.
lti::Matrix state_row(const lti::StateSpace& sys, const std::string& state_name, const std::string& field);
// Selection S (n_model x n_plant) with x_model = S x_plant, matching states
// by name; falls back to position when the names are the defaults x1, x2...
// InputError naming the model state the plant lacks.
lti::Matrix state_selection(const lti::StateSpace& model, const lti::StateSpace& plant);

class StatePredictor {
 public:
  // `model`: SISO, stick -> (any output), states named. InputError for a
  // negative delay, a non-SISO model or a model without the `predict` state.
  // predict = theta on a model without a state named theta predicts the
  // model's output (K = C, eq. 3.8), which must then have D = 0.
  StatePredictor(const lti::StateSpace& model, const StatePredictorOptions& options);

  const lti::StateSpace& model() const { return model_; }
  const StatePredictorOptions& options() const { return options_; }
  const lti::Matrix& phi() const { return phi_; }      // e^{A tau}
  const lti::Matrix& gamma() const { return gamma_; }  // Phi B (n x 1)
  const lti::Matrix& K() const { return K_; }          // 1 x n
  bool integrates() const { return integrate_; }
  // Eq. 4.13 gains: K phi (1 x n) and K Phi B K_G (scalar, per stick unit).
  lti::Matrix K_phi() const { return K_ * phi_; }
  double K_gamma() const { return (K_ * gamma_)(0, 0); }

  // Linear face (eq. 3.9): what the pilot sees per unit stick when the
  // aircraft `plant` (its own delay kept) is seen additional_delay_s later:
  //   K phi S x(t - D - tau_a) [delayed path] + K Gamma u(t) [undelayed path],
  // both integrated when predicting q.
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double additional_delay_s) const;

 private:
  lti::StateSpace model_;
  StatePredictorOptions options_;
  lti::Matrix phi_, gamma_, K_;
  bool integrate_ = false;
};

// Discrete face: one step per frame. `measured_state` is the telemetered
// model state (delayed, trim removed), model state order; `stick` the
// current stick. Returns predicted pitch (rad; integrated from theta0 when
// predicting q, Euler at dt). Preallocated, no allocation per step.
class DiscreteStatePredictor {
 public:
  DiscreteStatePredictor(const StatePredictor& p, double dt_s);
  double step(const lti::Vector& measured_state, double stick);
  void reset(double theta0_rad = 0.0);
  int n_states() const { return static_cast<int>(K_phi_.cols()); }
  // Run-time horizon (compensator.h): the gains table is built here.
  void allow_horizon_changes(double max_horizon_s);
  void set_horizon_s(double tau_s);  // InputError before allow_horizon_changes or outside its range
  double horizon_s() const { return tau_s_; }
  const lti::Matrix& K_phi() const { return K_phi_; }
  double K_gamma() const { return K_gamma_; }

 private:
  lti::Matrix A_, B_, K_;  // the model, kept for the horizon table
  HorizonGains gains_;
  double tau_s_;
  lti::Matrix K_phi_;  // 1 x n
  double K_gamma_;
  InputModel input_;
  bool integrate_;
  double dt_s_, theta_ = 0.0;
};

// Shared helpers for the linear faces.
lti::StateSpace static_gain(double g);
lti::StateSpace integrator();

}  // namespace reckon::compensate
