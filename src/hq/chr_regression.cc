#include "hq/chr_regression.h"

namespace reckon::hq {

double chr_fixed_base(double omega_bw_rad_s, double tau_p_s) { return 3.47 - 0.48 * omega_bw_rad_s + 7.2 * tau_p_s; }
double chr_inflight(double omega_bw_rad_s, double tau_p_s) { return 3.8 - 0.27 * omega_bw_rad_s + 5.7 * tau_p_s; }

}  // namespace reckon::hq
