#pragma once
// Cooper-Harper ratings from Bandwidth parameters, Mitchell, Aponso & Hoh
// (thesis eq. 2.15 and 2.16; criteria.md 7.1, single source).
namespace reckon::hq {

// Eq. 2.15, fixed-base simulation: R = 3.47 - 0.48 omega_BW + 7.2 tau_p.
double chr_fixed_base(double omega_bw_rad_s, double tau_p_s);
// Eq. 2.16, moving-base and in-flight: R = 3.8 - 0.27 omega_BW + 5.7 tau_p.
double chr_inflight(double omega_bw_rad_s, double tau_p_s);

}  // namespace reckon::hq
