#pragma once
// Atmospheric disturbances as the simulation steps them (issue 5 item 2;
// criteria.md section 4). The forming filters, their normalisation and the
// 1 - cos discrete gust are airframe's (airframe/turbulence.h,
// airframe/gust.h: one implementation shared with compensate's Kalman
// design); here a filter is stepped exactly in discrete time: the state is
// propagated by e^{A dt} and the noise enters with the exact integrated
// covariance Qd = integral_0^dt e^{As} B W B' e^{A's} ds (Van Loan), so the
// sample variance equals the continuous one at any rate.
#include <cstdint>
#include <string>

#include "airframe/gust.h"
#include "airframe/turbulence.h"
#include "lti/state_space.h"
#include "sim/random.h"
#include "sim/types.h"

namespace reckon::sim {

using airframe::GustShape;
using airframe::GustSpec;
using airframe::gust_shape_from_string;
using airframe::TurbulenceKind;
using airframe::TurbulenceSpec;
using airframe::noise_intensity;
using airframe::to_string;
using airframe::turbulence_filter;
using airframe::turbulence_kind_from_string;
using airframe::turbulence_variance;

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

}  // namespace reckon::sim
