#pragma once
// The Section 5.5 Kalman design's model with turbulence states (eq. 5.6-5.7).
// The forming filter (eq. 5.1) and the gust input B_g (eq. 5.2) are
// airframe's (airframe/turbulence.h, airframe/gust.h), the same the
// simulation flies; here they are joined to the predictor's model.
#include "lti/state_space.h"

namespace reckon::compensate {

// Eq. 5.6-5.7: [x; z]' = [[A, B_g C_z], [0, A_z]] [x; z] + [B; 0] u + G w
// with w = [turbulence noise; stick noise]: G = [[0, B], [B_z, 0]] (the
// thesis' Q is 2x2 but its G is not printed: the second noise is taken as
// noise on the stick input, see docs/compensate.md). B_g per unit of the
// filter's output (m/s). States named as the model's plus the filter's.
struct AugmentedModel {
  lti::StateSpace sys;  // u -> model outputs, states [x; z]
  lti::Matrix G;        // (n + n_z) x 2
};
AugmentedModel augment_with_turbulence(const lti::StateSpace& model, const lti::Matrix& B_g, const lti::StateSpace& filter);

}  // namespace reckon::compensate
