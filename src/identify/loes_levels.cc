#include "identify/loes_levels.h"

namespace reckon::identify {

int equivalent_delay_level(double tau_e_s) {
  if (tau_e_s <= 0.10) return 1;
  if (tau_e_s <= 0.20) return 2;
  if (tau_e_s <= 0.25) return 3;
  return 4;
}

int short_period_damping_level(double zeta_sp) {
  if (zeta_sp >= 0.35 && zeta_sp <= 1.30) return 1;
  if (zeta_sp >= 0.25 && zeta_sp <= 2.00) return 2;
  if (zeta_sp >= 0.15) return 3;
  return 4;
}

}  // namespace reckon::identify
