#pragma once
// The four predictor algorithms of thesis Section 5.5 (Figures 5.22-5.27):
//
//   alpha_q         (alpha, q) telemetered, 2-state model, predicted q
//                   integrated to pitch: the algorithm as flight tested.
//   alpha_q_theta   (alpha, q, theta) telemetered, 3-state model, theta
//                   predicted directly; no filtering.
//   theta_kalman    theta telemetered only; a Kalman filter on the model
//                   augmented with the turbulence states (eq. 5.6-5.7)
//                   estimates all states.
//   alpha_q_theta_kalman  (alpha, q, theta) telemetered and Kalman filtered.
//
// Kalman gain L = P C' R^{-1} with P from eq. 5.9; Q = diag(.01, .01)
// (eq. 5.10), R = diag(1/30, 1/20, 1/30) (eq. 5.11) for (alpha, q, theta),
// the rows of R for the measured states. R is read in the thesis' display
// units (deg) and converted to the model's radians: R_rad = R (pi/180)^2;
// Q is the intensity of the unit white noise that drives the forming filter
// (its scale sigma_w is in the filter, in m/s).
#include <optional>
#include <string>
#include <variant>

#include "airframe/aircraft.h"
#include "airframe/turbulence.h"
#include "compensate/observer_predictor.h"
#include "compensate/state_predictor.h"
#include "compensate/turbulence.h"

namespace reckon::compensate {

enum class KalmanVariant { alpha_q, alpha_q_theta, theta_kalman, alpha_q_theta_kalman };

// "alpha-q", "alpha-q-theta", "theta" (theta_kalman), "alpha-q-theta-kalman";
// InputError naming `field` and listing them otherwise.
KalmanVariant parse_kalman_variant(const std::string& field, const std::string& text);
KalmanVariant parse_kalman_variant(const std::string& text);  // field "measure"
std::string to_string(KalmanVariant v);
bool uses_kalman_filter(KalmanVariant v);

struct KalmanPredictorOptions {
  KalmanVariant variant = KalmanVariant::alpha_q_theta_kalman;
  double delay_s = 0.0;
  lti::Matrix Q = lti::Matrix::Identity(2, 2) * 0.01;  // eq. 5.10
  lti::Vector R_alpha_q_theta = (lti::Vector(3) << 1.0 / 30, 1.0 / 20, 1.0 / 30).finished();  // eq. 5.11, deg^2
  // Eq. 5.1 as the thesis prints it, L = 500 ft, sigma_w = 1 ft/s (not stated
  // by the thesis), at the aircraft's u0 unless an airspeed is given
  // (69.7 ft/s for the UAV).
  airframe::TurbulenceSpec turbulence{airframe::TurbulenceKind::von_karman_5_1_factored, 0.3048, 500 * 0.3048, 0.0};
  std::optional<double> turbulence_airspeed_m_s;
  InputModel input;
};

// The model the Section 5.5 predictors use for `ac`: the bare airframe
// (alpha, q, theta) per stick (pilot's sign, -K_G), with actuators and the
// active mode's feedback when the aircraft has them (pitch_model()), and the
// aircraft's baseline delay. For alpha_q: the (alpha, q) part only.
lti::StateSpace section55_model(const airframe::Aircraft& ac, KalmanVariant v);

struct KalmanDesign {
  lti::StateSpace augmented;  // eq. 5.6-5.7 model
  lti::Matrix G, Q, R, C;     // noise input, covariances (model units), measurement rows
  lti::Matrix L, P;           // eq. 5.8-5.9
};

// Eq. 5.6-5.9 for the measured states of the variant (throws for the
// unfiltered variants).
KalmanDesign design_kalman(const airframe::Aircraft& ac, const lti::StateSpace& model, const KalmanPredictorOptions& o);

// The predictor of the variant: a StatePredictor (unfiltered) or an
// ObserverPredictor with the Kalman gain on the augmented model.
using Section55Predictor = std::variant<StatePredictor, ObserverPredictor>;
Section55Predictor make_section55_predictor(const airframe::Aircraft& ac, const KalmanPredictorOptions& o);
// The same with an explicitly given predictor model (a perturbed one).
Section55Predictor make_section55_predictor(const airframe::Aircraft& ac, const lti::StateSpace& model,
                                            const KalmanPredictorOptions& o);

// The states the variant telemeters, in the order of its measurements.
MeasuredStates measured_station_states(KalmanVariant v);
// The same as names ("alpha", "q", "theta"), for reports.
std::vector<std::string> measured_states(KalmanVariant v);

}  // namespace reckon::compensate
