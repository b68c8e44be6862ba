#include "airframe/short_period.h"

#include "airframe/literal_factors.h"
#include "airframe/short_period_terms.h"

namespace reckon::airframe {

namespace {
const lti::Signal kAlpha{"alpha", "rad"};
const lti::Signal kQ{"q", "rad/s"};
const lti::Signal kTheta{"theta", "rad"};
const lti::Signal kElevator{"delta_e", "rad"};
}  // namespace

lti::StateSpace short_period_model(const DimensionalDerivatives& d) {
  validate(d);
  const DimensionalTerms<double> t{d.M_q_per_s, d.M_alpha_dot_per_s, d.Z_alpha_m_s2,
                                    d.M_alpha_per_s2, d.M_delta_e_per_s2, d.Z_delta_e_m_s2};
  double a[4], b[2];
  short_period_matrices(t, d.u0_m_s, a, b);
  lti::Matrix A(2, 2), B(2, 1), C(1, 2), D = lti::Matrix::Zero(1, 1);
  A << a[0], a[1], a[2], a[3];  // eq. 4.6
  B << b[0], b[1];              // eq. 4.7
  C << 0.0, 1.0;                // eq. 4.8
  lti::StateSpace sys(A, B, C, D);
  sys.name = "short period (alpha, q)";
  sys.states = {kAlpha, kQ};
  sys.inputs = {kElevator};
  sys.outputs = {kQ};
  return sys;
}

lti::StateSpace pitch_attitude_model(const DimensionalDerivatives& d) {
  const lti::StateSpace sp = short_period_model(d);
  lti::Matrix A = lti::Matrix::Zero(3, 3), B = lti::Matrix::Zero(3, 1);
  A.topLeftCorner(2, 2) = sp.A();
  A(2, 1) = 1.0;  // theta' = q
  B.topRows(2) = sp.B();
  lti::Matrix C = lti::Matrix::Zero(2, 3);
  C(0, 2) = 1.0;
  C(1, 1) = 1.0;
  lti::StateSpace sys(A, B, C, lti::Matrix::Zero(2, 1));
  sys.name = "pitch attitude (alpha, q, theta)";
  sys.states = {kAlpha, kQ, kTheta};
  sys.inputs = {kElevator};
  sys.outputs = {kTheta, kQ};
  return sys;
}

lti::TransferFunction q_per_elevator(const DimensionalDerivatives& d) {
  validate(d);
  const ShortPeriodPolynomials p = short_period_polynomials(d);
  lti::TransferFunction tf;
  tf.num = lti::Vector(2);
  tf.num << p.num_s1, p.num_s0;
  tf.den = lti::Vector(3);
  tf.den << 1.0, p.den_s1, p.den_s0;
  return tf;
}

lti::TransferFunction theta_per_elevator(const DimensionalDerivatives& d) {
  lti::TransferFunction tf = q_per_elevator(d);
  lti::Vector den(4);
  den << tf.den, 0.0;  // times s
  tf.den = den;
  return tf;
}

}  // namespace reckon::airframe
