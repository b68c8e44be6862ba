#pragma once
// SISO systems that are sums of delayed rational parts,
//   G(s) = sum_i G_i(s) e^{-s tau_i},
// the form a compensated loop takes: a state predictor shows the pilot
// C phi x(t - tau) + C Gamma u(t) (thesis eq. 3.9), an undelayed and a
// delayed path side by side, which is no longer one rational function times
// one delay. The frequency-domain criteria take this type.
#include <complex>
#include <vector>

#include "lti/frequency_response.h"
#include "lti/state_space.h"

namespace reckon::lti {

struct DelayedTerm {
  StateSpace sys;        // SISO; its own delay_s() is added to delay_s below
  double delay_s = 0.0;  // extra delay of this path
};

class DelayedSystem {
 public:
  DelayedSystem() = default;
  // One term: the system with its own delay plus extra_delay_s.
  explicit DelayedSystem(const StateSpace& sys, double extra_delay_s = 0.0);
  explicit DelayedSystem(std::vector<DelayedTerm> terms);

  const std::vector<DelayedTerm>& terms() const { return terms_; }
  // A copy with every path delayed by a further extra_delay_s (e.g. the
  // criteria's added transport delay in front of the whole system).
  DelayedSystem with_extra_delay(double extra_delay_s) const;
  // Series connection with a delay-free SISO block in front (e.g. a lead/lag).
  DelayedSystem after(const StateSpace& first) const;

  std::complex<double> response(double w_rad_s) const;
  // Magnitude and phase, the phase continued from low frequency: exact for a
  // single term (lti::bode), otherwise by tracking the principal argument
  // on an adaptively refined grid so that no step exceeds 20 degrees.
  Bode bode(const std::vector<double>& w_rad_s) const;
  // True when every term's rational part is stable (all poles Re < 0),
  // poles at the origin allowed when allow_integrator.
  bool is_stable(bool allow_integrator = true) const;
  // Number of free integrators of the sum G(s): the order of its pole at the
  // origin, with modes that cancel between paths removed.
  int integrators() const;

  // A delay-free state-space approximation with every delay replaced by an
  // order-`pade_order` Pade approximant (for time-domain and OCM use).
  StateSpace pade_state_space(int pade_order = 4) const;

 private:
  std::vector<DelayedTerm> terms_;
};

}  // namespace reckon::lti
