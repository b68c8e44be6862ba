#pragma once
// Single-stage lead/lag compensators G_c(s) = K_d (T_n s + 1)/(T_d s + 1)
// that buy phase lead omega tau_d for a transport delay tau_d at one
// frequency (thesis Sections 2.5.1 and 3.2.1).
//
//   Crane (eq. 2.21-2.24): zero at the task crossover omega_c (T_n = 1/omega_c),
//     T_d from  omega_c tau_d = atan(omega_c T_n) - atan(omega_c T_d), and
//     K_d so that |G_c(j omega_c)| = 1.
//   Franklin-Powell (eq. 3.1-3.4): G_c = K_d (T s + 1)/(alpha T s + 1) with the
//     maximum lead phi_max = omega_max tau_d at omega_max:
//     alpha = (1 - sin phi_max)/(1 + sin phi_max), omega_max = 1/(T sqrt(alpha)).
//     K_d defaults to sqrt(alpha), unit gain at omega_max (as Crane's).
//
// Both refuse a design whose pole would lie beyond the pole limit (default
// s = -70 rad/s, the thesis' MATLAB code) or in the right half plane: one
// stage cannot give the lead (Crane at 3.5 rad/s reaches about 0.21 s).
#include <optional>
#include <string>

#include "lti/delayed_system.h"
#include "lti/state_space.h"

namespace reckon::compensate {

enum class LeadLagMethod { crane, franklin_powell };

struct LeadLagOptions {
  LeadLagMethod method = LeadLagMethod::crane;
  double omega_c_rad_s = 3.5;            // Crane's omega_c or Franklin-Powell's omega_max
  double delay_s = 0.0;                  // tau_d to compensate
  double pole_limit_rad_s = 70.0;        // |pole| <= this
  std::optional<double> K_d;             // override of the unit-gain K_d
};

class LeadLag {
 public:
  // Throws InputError naming the field: non-positive omega_c or pole limit,
  // negative delay, or a delay that needs more lead than one stage gives.
  explicit LeadLag(const LeadLagOptions& options);

  const LeadLagOptions& options() const { return options_; }
  double K_d() const { return K_d_; }
  double T_n_s() const { return T_n_; }
  double T_d_s() const { return T_d_; }
  double zero_rad_s() const { return -1.0 / T_n_; }
  double pole_rad_s() const { return -1.0 / T_d_; }

  // G_c(s) as a one-state system (stick -> stick, or signal -> signal).
  lti::StateSpace state_space() const;
  // Phase lead (rad) and gain of G_c(j w).
  double phase_rad(double w_rad_s) const;
  double gain(double w_rad_s) const;

  // Linear face: what the pilot sees per unit of his output when G_c is put
  // in front of `plant` (its own delay kept) with additional_delay_s more.
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double additional_delay_s) const;

 private:
  LeadLagOptions options_;
  double K_d_ = 1.0, T_n_ = 0.0, T_d_ = 0.0;
};

// The discrete face: G_c discretised by zero-order hold at dt_s, stepping on a
// scalar signal (the displayed pitch at the station). No allocation per step.
// The two faces put G_c in different places: pilot_view() in front of the
// plant (on the pilot's output, as the thesis' figures draw it), this one on
// the display; for a linear single-loop G_c the loop transfer is the same.
class DiscreteLeadLag {
 public:
  DiscreteLeadLag(const LeadLag& design, double dt_s);
  double step(double input);
  void reset(double input = 0.0);  // steady state for a constant input
  double ad() const { return ad_; }
  double bd() const { return bd_; }

 private:
  double ad_ = 0, bd_ = 0, c_ = 0, d_ = 0, x_ = 0;
};

// "crane", "franklin-powell": the method names of the spec grammar and of
// `reckon design lead-lag --method`.
std::string to_string(LeadLagMethod m);
// crane, franklin-powell or fp; InputError naming `field` otherwise.
LeadLagMethod parse_lead_lag_method(const std::string& field, const std::string& text);

}  // namespace reckon::compensate
