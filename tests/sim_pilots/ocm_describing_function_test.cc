// The time-domain OCM pilot (sim/ocm_pilot.h, stepped as z and w = p -
// z(t - tau)) against the OCM's describing function written directly from
// Kleinman's filter and predictor (the formula hq's crossover uses):
//   nu/y = -K M L e^{-s tau} / (1 + K M B e^{-s tau} + K F),  u = nu/(s + L_u),
//   M = e^{A tau} (sI - A + L C_y)^{-1},  F = (sI - A)^{-1} (I - e^{-s tau} e^{A tau}) B,
// with y = [1, s] e. A noise-free pilot is driven by a sinusoid; its
// steady-state gain and phase are read by least squares.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "hq/ocm.h"
#include "airframe/catalogue.h"
#include "lti/matrix_exponential.h"
#include "sim/ocm_pilot.h"

namespace reckon::sim {
namespace {

using cd = std::complex<double>;

cd kleinman(const lti::KalmanPredictorRegulator& p, double w) {
  const Eigen::Index n = p.A.rows();
  const Eigen::MatrixXcd A = p.A.cast<cd>(), B = p.B.cast<cd>(), C = p.C_y.cast<cd>(), L = p.L.cast<cd>(), K = p.K.cast<cd>();
  const Eigen::MatrixXcd Phi = lti::expm(p.A * p.delay_s).cast<cd>();
  const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(n, n);
  const cd s(0, w), d = std::exp(-s * p.delay_s);
  const Eigen::MatrixXcd M = Phi * (s * I - A + L * C).inverse();
  const Eigen::MatrixXcd F = (s * I - A).inverse() * (I - d * Phi) * B;
  const cd den = 1.0 + (K * M * B)(0, 0) * d + (K * F)(0, 0);
  const Eigen::MatrixXcd num = -(K * M * L) * d;
  return (num(0, 0) + num(0, 1) * s) / den / (s + p.neuromuscular_rate_rad_s);
}

TEST(OcmPilotDynamics, MatchesKleinmanDescribingFunction) {
  const airframe::Aircraft ac = airframe::load_catalogue_aircraft("utility-uav");
  const hq::OcmPilot hp = hq::ocm_pilot(lti::DelayedSystem(ac.pilot_model()), {});
  // The noise-free pilot: the same regulator with its remnant switched off below.
  auto m = std::make_shared<const lti::KalmanPredictorRegulator>(hp.regulator);
  const double dt = 1.0 / 2400;
  for (double w : {0.3, 1.0, 2.0, 4.0}) {
    OcmPilotDynamics pilot(m, dt, dt, 1.0, false);
    pilot.reset(1);
    const int n = static_cast<int>(std::lround(60.0 / dt));
    const int start = n / 2;
    // Least squares u_k ~ a sin(w t_k) + b cos(w t_k) over the second half.
    double ss = 0, sc = 0, cc = 0, us = 0, uc = 0;
    for (int k = 0; k < n; ++k) {
      const double t = k * dt;
      const double u = pilot.step(std::sin(w * t));
      if (k < start) continue;
      const double sn = std::sin(w * t), cs = std::cos(w * t);
      ss += sn * sn;
      sc += sn * cs;
      cc += cs * cs;
      us += u * sn;
      uc += u * cs;
    }
    const double det = ss * cc - sc * sc;
    const double a = (us * cc - uc * sc) / det, b = (uc * ss - us * sc) / det;
    const cd sim(a, b);  // Im{G e^{jwt}} = Re G sin + Im G cos
    const cd ref = kleinman(hp.regulator, w);
    // Discretisation at 2400 Hz: held inputs and the backward-difference
    // rate lag by about dt (w dt < 2e-3 rad at 4 rad/s).
    EXPECT_LT(std::abs(sim - ref), 5e-3 * std::abs(ref)) << "w " << w << ": sim " << sim << " vs " << ref;
  }
}

}  // namespace
}  // namespace reckon::sim
