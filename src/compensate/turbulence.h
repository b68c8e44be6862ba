#pragma once
// The turbulence filter of thesis eq. 5.1 (the factored MIL-HDBK-1797
// "Von Karman (continuous)" vertical filter, /work criteria.md 4.3), and the
// way a vertical gust enters the short-period model.
//
//   w_g(s)/w(s) = k (s + .38 a)(s + 7.7 a)/((s + .48 a)(s + 1.22 a)(s + 11.1 a)),
//   a = V/L, k = 2.2079 a sigma sqrt(L/(pi V))
//
// (gain from the unfactored form, 0.3398/0.1539 = 2.2079). L = 500 ft and
// V = 69.7 ft/s in the thesis; sigma is not stated (default 1).
#include "airframe/aircraft.h"
#include "lti/state_space.h"

namespace reckon::compensate {

struct TurbulenceOptions {
  double airspeed_ft_s = 69.7;
  double scale_length_ft = 500.0;
  double sigma_ft_s = 1.0;
};

// White noise w -> vertical gust w_g (ft/s), three states z1..z3 (eq. 5.3-5.4
// with D_z = 0). InputError for non-positive V, L or sigma.
lti::StateSpace turbulence_filter(const TurbulenceOptions& o);

// B_g (eq. 5.2): the response of the model's states to a vertical gust of
// 1 ft/s, as an angle-of-attack change alpha_g = w_g / u0 acting through
// the bare airframe's alpha derivatives (Z_alpha/u0 on alpha, M_alpha +
// M_alpha_dot Z_alpha/u0 on q); zero on every other state. `model` must
// have states named alpha and q.
lti::Matrix gust_input(const airframe::Aircraft& ac, const lti::StateSpace& model);

// Eq. 5.6-5.7: [x; z]' = [[A, B_g C_z], [0, A_z]] [x; z] + [B; 0] u + G w
// with w = [turbulence noise; stick noise]: G = [[0, B], [B_z, 0]] (the
// thesis' Q is 2x2 but its G is not printed: the second noise is taken as
// noise on the stick input, see docs/compensate.md). States named as the
// model's plus z1..z3.
struct AugmentedModel {
  lti::StateSpace sys;  // u -> model outputs, states [x; z]
  lti::Matrix G;        // (n + 3) x 2
};
AugmentedModel augment_with_turbulence(const lti::StateSpace& model, const lti::Matrix& B_g, const lti::StateSpace& filter);

}  // namespace reckon::compensate
