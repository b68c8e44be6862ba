#pragma once
// Output-feedback state predictors: an observer reconstructs the predictor
// model's state from the telemetered outputs, and phi, Gamma act on the
// estimate (thesis Section 3.3.4, eq. 3.12-3.13; Section 5.5 with a Kalman
// gain). The observer runs on the delayed data, so it is driven by the
// stick delayed by the same amount (tau + the model's own delay), which
// the ground station knows:
//
//   xhat' = A xhat + B u(t - tau - D) + L (y - Cm xhat),   y = M x_plant(t - D - tau_a)
//   z_pred = K phi xhat + K Gamma u(t)                      (eq. 3.13)
//
// The linear face is the observer system of eq. 3.12 with its two delays:
//   K phi (sI - A + L Cm)^{-1} B e^{-s(tau + D)}
// + K phi (sI - A + L Cm)^{-1} L M (sI - A_p)^{-1} B_p e^{-s(D_p + tau_a)}
// + K Gamma.
// With a matched model and tau_a = tau the first two add up to the
// full-state predictor's K phi (sI - A_p)^{-1} B_p e^{-s(D + tau)}.
#include <string>
#include <vector>

#include "compensate/input_model.h"
#include "compensate/state_predictor.h"
#include "compensate/station_state.h"
#include "lti/delayed_system.h"
#include "lti/discretise.h"
#include "lti/state_space.h"

namespace reckon::compensate {

// Luenberger gain placing the eigenvalues of A - L c at `poles` (single
// output c, Ackermann's formula). Complex poles must come in conjugate
// pairs. InputError when (A, c) is not observable or the poles are not a
// real polynomial's roots.
lti::Matrix luenberger_gain(const lti::Matrix& A, const lti::Matrix& c, const Eigen::VectorXcd& poles);
// Default observer poles: each model pole p moved to speed * p, a pole
// slower than 0.5 rad/s (integrators) placed at -speed rad/s instead.
Eigen::VectorXcd default_observer_poles(const lti::Matrix& A, double speed);

struct ObserverPredictorOptions {
  double delay_s = 0.0;
  PredictedState predict = PredictedState::theta;  // as StatePredictorOptions
  MeasuredStates measured;                          // model states telemetered: y = those states
  InputModel input;                      // discrete face only
};

class ObserverPredictor {
 public:
  // `model`: stick -> anything, states named; L: n x p observer gain for
  // the measured states. InputError for shape mismatches.
  ObserverPredictor(const lti::StateSpace& model, const lti::Matrix& L, const ObserverPredictorOptions& options);

  const StatePredictor& predictor() const { return predictor_; }
  const lti::StateSpace& model() const { return predictor_.model(); }
  const ObserverPredictorOptions& options() const { return options_; }
  const lti::Matrix& L() const { return L_; }
  const lti::Matrix& Cm() const { return Cm_; }  // p x n, the measured states of the model
  // A - L Cm, the observer's dynamics.
  lti::Matrix observer_A() const;
  // Delay of the stick that drives the observer: tau + the model's delay.
  double observer_input_delay_s() const;

  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double additional_delay_s) const;

 private:
  StatePredictor predictor_;
  ObserverPredictorOptions options_;
  lti::Matrix L_, Cm_;
};

// Discrete face: xhat[k+1] = Ad xhat + Bd u[k - N] + Ld (y[k] - Cm xhat)
// with the model's zero-order hold (Ad, Bd) and Ld the ZOH image of L, the
// stick delayed in a preallocated ring buffer of N = round(observer input
// delay / dt) frames. No allocation per step.
//
// A frame without fresh telemetry (a dropout) gets the time update alone,
// xhat[k+1] = Ad xhat + Bd u[k - N]: the estimate of the delayed state keeps
// moving with the stick the aircraft received, and the prediction is made
// from it; no innovation is formed from a stale sample.
class DiscreteObserverPredictor {
 public:
  DiscreteObserverPredictor(const ObserverPredictor& p, double dt_s);
  // y: telemetered measured states (delayed, trim removed), in options().measured order.
  double step(const lti::Vector& y, double stick, bool fresh = true);
  void reset(double theta0_rad = 0.0);
  // Steady state for a constant measurement y and stick: the estimate is
  // the fixed point xhat = (I - Ad + Ld Cm)^{-1} (Bd u + Ld y) (the error
  // dynamics are stable, so it exists) and the stick history holds u.
  // theta0_rad starts the integrated pitch when predicting q. No allocation.
  void reset(const lti::Vector& y, double stick, double theta0_rad);
  const lti::Vector& estimate() const { return xhat_; }
  int delay_frames() const { return N_; }
  // Ad - Ld Cm: the estimation-error dynamics per frame.
  const lti::Matrix& error_dynamics() const { return Ad_; }
  // Run-time horizon (compensator.h): tau changes K phi, K Gamma and the
  // frames N the observer's stick is delayed by (tau + the model's delay).
  void allow_horizon_changes(double max_horizon_s);
  void set_horizon_s(double tau_s);
  double horizon_s() const { return tau_s_; }
  const lti::Matrix& K_phi() const { return K_phi_; }
  double K_gamma() const { return K_gamma_; }

 private:
  lti::Matrix Ad_, Aopen_, Bu_, By_, Ld_, Cm_, K_phi_;  // Ad_ = Ad - Ld Cm, Aopen_ = Ad
  double K_gamma_;
  InputModel input_;
  bool integrate_;
  double dt_s_, theta_ = 0.0;
  double tau_s_, model_delay_s_;
  HorizonGains gains_;
  lti::Matrix A_, B_, K_;  // continuous model, for the horizon table
  lti::Matrix rest_;  // (I - Ad_)^{-1}, for the steady-state reset (empty if singular)
  lti::Vector xhat_, next_;
  std::vector<double> ring_;  // stick history: capacity >= N + 1
  std::size_t head_ = 0;
  int N_ = 0;
};

}  // namespace reckon::compensate
