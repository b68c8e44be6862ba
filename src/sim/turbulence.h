#pragma once
// Atmospheric disturbances (issue 5 item 2; criteria.md section 4).
//
// A turbulence model is a SISO forming filter H(s) from white noise to the
// vertical gust w_g (m/s). It is stepped exactly in discrete time: the state
// is propagated by e^{A dt} and the noise enters with the exact integrated
// covariance Qd = integral_0^dt e^{As} B W B' e^{A's} ds (Van Loan), so the
// sample variance equals the continuous one at any rate.
//
// Normalisation (criteria.md 4, MIL-F-8785C): the filters are written so that
// sigma^2 = integral_0^inf |H(jw)|^2 dw, i.e. they are driven by white noise of
// two-sided intensity W = pi (E[n(t) n(t+tau)] = pi delta(tau)).
//
//  - von_karman_5_1: thesis eq. 5.1, the factored MIL-HDBK-1797 rational
//    von Karman approximation, T = L/V:
//      H = sigma sqrt(L/(pi V)) (1 + 2.7478 T s + 0.3398 T^2 s^2)
//                               / (1 + 2.9958 T s + 1.9754 T^2 s^2 + 0.1539 T^3 s^3)
//  - dryden: H = sigma sqrt(L/(pi V)) (1 + sqrt(3) T s)/(1 + T s)^2.
//  - thesis_monic_5_1: eq. 5.1 exactly as printed (monic, no sigma) driven by
//    white noise of intensity `intensity` (the Kalman design's Q = 0.01,
//    eq. 5.10, read as the simulation's noise intensity).
//
// The 1 - cos discrete gust (MIL-F-8785C 3.7.3; thesis 3.2.2 and 5.5.2):
//   w = (peak/2)(1 - cos(omega (t - start))) for start <= t <= start + T,
// T = pi/omega for shape "ramp" (then held at the peak) and 2 pi/omega for
// shape "bump" (back to zero).
#include <cstdint>
#include <string>

#include "lti/state_space.h"
#include "sim/random.h"
#include "sim/types.h"

namespace reckon::sim {

enum class TurbulenceKind { none, von_karman_5_1, dryden, thesis_monic_5_1 };
std::string to_string(TurbulenceKind k);
TurbulenceKind turbulence_kind_from_string(const std::string& field, const std::string& s);

struct TurbulenceSpec {
  TurbulenceKind kind = TurbulenceKind::none;
  double sigma_w_m_s = 0.0;      // von_karman_5_1, dryden
  double scale_length_m = 152.4; // L (500 ft)
  double intensity = 0.01;       // thesis_monic_5_1: white-noise intensity (m/s)^2 s... see header
  void validate() const;
};

// The forming filter (input: unit white noise of intensity noise_intensity()).
lti::StateSpace turbulence_filter(const TurbulenceSpec& spec, double airspeed_m_s);
// Two-sided intensity of the white noise that drives turbulence_filter().
double noise_intensity(const TurbulenceSpec& spec);
// Stationary variance of w_g: C P C' with A P + P A' + W B B' = 0.
double turbulence_variance(const TurbulenceSpec& spec, double airspeed_m_s);

// Exact discrete stepping of a forming filter driven by white noise.
class DiscreteTurbulence {
 public:
  DiscreteTurbulence() = default;
  DiscreteTurbulence(const TurbulenceSpec& spec, double airspeed_m_s, double dt_s);
  bool active() const { return n_ > 0; }
  // Starts from a draw of the stationary distribution.
  void reset(Rng& rng);
  // Output at the current sample, then advances one step.
  double output() const;
  void advance(Rng& rng);
  double dt_s() const { return dt_; }

 private:
  int n_ = 0;
  double dt_ = 0.0;
  MatX Ad_, Lq_, Lp_;  // Lq: chol(Qd), Lp: chol(P stationary)
  VecX c_, z_;
};

struct GustSpec {
  double peak_m_s = 0.0;  // 0: none
  double start_s = 0.0;
  double omega_rad_s = 3.5;
  std::string shape = "bump";  // "bump" | "ramp"
  void validate() const;
  double value(double t_s) const;
};

// Solves A P + P A' + Q = 0 (small dense systems, Kronecker form).
lti::Matrix lyapunov(const lti::Matrix& A, const lti::Matrix& Q);

}  // namespace reckon::sim
