#include "compensate/kalman_predictor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "airframe/gust.h"
#include "common/error.h"
#include "lti/connect.h"
#include "lti/riccati.h"

namespace reckon::compensate {

KalmanVariant parse_kalman_variant(const std::string& t) { return parse_kalman_variant("measure", t); }

KalmanVariant parse_kalman_variant(const std::string& field, const std::string& t) {
  if (t == "alpha-q") return KalmanVariant::alpha_q;
  if (t == "alpha-q-theta") return KalmanVariant::alpha_q_theta;
  if (t == "theta" || t == "theta-kalman") return KalmanVariant::theta_kalman;
  if (t == "alpha-q-theta-kalman") return KalmanVariant::alpha_q_theta_kalman;
  throw InputError(field, t, "unknown Section 5.5 variant; known: alpha-q, alpha-q-theta, theta, alpha-q-theta-kalman");
}

std::string to_string(KalmanVariant v) {
  switch (v) {
    case KalmanVariant::alpha_q: return "alpha-q";
    case KalmanVariant::alpha_q_theta: return "alpha-q-theta";
    case KalmanVariant::theta_kalman: return "theta";
    case KalmanVariant::alpha_q_theta_kalman: return "alpha-q-theta-kalman";
  }
  return "?";
}

bool uses_kalman_filter(KalmanVariant v) {
  return v == KalmanVariant::theta_kalman || v == KalmanVariant::alpha_q_theta_kalman;
}

MeasuredStates measured_station_states(KalmanVariant v) {
  using S = StationState;
  switch (v) {
    case KalmanVariant::alpha_q: return {S::alpha, S::q};
    case KalmanVariant::theta_kalman: return {S::theta};
    default: return {S::alpha, S::q, S::theta};
  }
}

std::vector<std::string> measured_states(KalmanVariant v) {
  std::vector<std::string> names;
  for (StationState s : measured_station_states(v)) names.push_back(to_string(s));
  return names;
}

lti::StateSpace section55_model(const airframe::Aircraft& ac, KalmanVariant v) {
  lti::StateSpace m = ac.pilot_model();
  if (v != KalmanVariant::alpha_q) return m;
  // (alpha, q): the short period of eq. 4.4-4.9 per stick, y = q.
  const lti::StateSpace sp = ac.short_period();
  lti::StateSpace out(sp.A(), -ac.stick_gain * sp.B(), sp.C(), sp.D(), ac.delay_s);
  out.states = {{"alpha", "rad"}, {"q", "rad/s"}};
  out.inputs = {{"stick", ac.stick_unit}};
  out.outputs = {{"q", "rad/s"}};
  out.name = ac.name + " (alpha, q) per stick";
  return out;
}

KalmanDesign design_kalman(const airframe::Aircraft& ac, const lti::StateSpace& model, const KalmanPredictorOptions& o) {
  if (!uses_kalman_filter(o.variant)) throw InputError("measure", to_string(o.variant), "this variant has no Kalman filter");
  const lti::StateSpace filter =
      airframe::turbulence_filter(o.turbulence, o.turbulence_airspeed_m_s.value_or(ac.derivatives.u0_m_s));
  const AugmentedModel aug = augment_with_turbulence(model, airframe::gust_input(ac, model, "gust input"), filter);
  KalmanDesign d;
  d.augmented = aug.sys;
  d.G = aug.G;
  if (o.Q.rows() != 2 || o.Q.cols() != 2) throw InputError("Q", std::to_string(o.Q.rows()) + "x" + std::to_string(o.Q.cols()), "must be 2x2 (eq. 5.10)");
  d.Q = o.Q;
  const MeasuredStates measured = measured_station_states(o.variant);
  const double deg2 = std::pow(std::numbers::pi / 180.0, 2);
  const auto m = static_cast<Eigen::Index>(measured.size());
  d.R = lti::Matrix::Zero(m, m);
  d.C = lti::Matrix(m, aug.sys.n_states());
  for (Eigen::Index i = 0; i < m; ++i) {
    const StationState s = measured[static_cast<std::size_t>(i)];
    const auto k = static_cast<Eigen::Index>(s);  // R_alpha_q_theta is in StationState order
    if (!(o.R_alpha_q_theta(k) > 0)) throw InputError("R", format_number(o.R_alpha_q_theta(k)), "measurement noise densities must be > 0");
    d.R(i, i) = o.R_alpha_q_theta(k) * deg2;
    d.C.row(i) = state_row(aug.sys, to_string(s), "measure");
  }
  const lti::KalmanResult k = lti::kalman_continuous(d.augmented.A(), d.G, d.C, d.Q, d.R);
  d.L = k.L;
  d.P = k.P;
  return d;
}

Section55Predictor make_section55_predictor(const airframe::Aircraft& ac, const KalmanPredictorOptions& o) {
  return make_section55_predictor(ac, section55_model(ac, o.variant), o);
}

Section55Predictor make_section55_predictor(const airframe::Aircraft& ac, const lti::StateSpace& model, const KalmanPredictorOptions& o) {
  const PredictedState predict = o.variant == KalmanVariant::alpha_q ? PredictedState::q : PredictedState::theta;
  if (!uses_kalman_filter(o.variant)) {
    StatePredictorOptions p;
    p.delay_s = o.delay_s;
    p.predict = predict;
    p.input = o.input;
    return StatePredictor(model, p);
  }
  const KalmanDesign d = design_kalman(ac, model, o);
  ObserverPredictorOptions p;
  p.delay_s = o.delay_s;
  p.predict = predict;
  p.measured = measured_station_states(o.variant);
  p.input = o.input;
  return ObserverPredictor(d.augmented, d.L, p);
}

}  // namespace reckon::compensate
