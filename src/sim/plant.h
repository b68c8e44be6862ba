#pragma once
// The aircraft as the simulation flies it (issue 5 item 2; thesis Figure
// 5.21): elevator command (rad, body sign: delta_e_cmd = -K_G x_s) ->
// travel limit -> dead zone -> actuators + airframe (+ SAS) from
// Aircraft::pitch_model(), with the vertical gust w_g entering as a gust
// angle of attack w_g/V through the bare airframe's alpha derivatives
// (eq. 5.2, airframe::gust_alpha_input, shared with compensate's Kalman design).
// Integrated exactly by zero-order hold: for every distinct interval length
// the engine uses, (e^{A h}, integral e^{As} ds [B, B_g]) is precomputed at
// construction, so stepping is a fixed-size matrix-vector product.
//
// Stick prefilters (the control mode's, e.g. ISAS 50/(s+50)) are part of the
// exactly integrated state: command -> limit -> dead zone -> prefilters ->
// pitch_model(). The limit and dead zone thus act on the command that enters
// the flight-control system, as they do on the SAS loop's input without a
// prefilter (a prefilter after them keeps the whole linear path exact).
//
// Sensors: alpha, q, theta (states 0, 1, 2 of pitch_model) plus optional
// white Gaussian noise with a standard deviation per sample and channel.
#include <string>
#include <vector>

#include "airframe/aircraft.h"
#include "lti/discretise.h"
#include "sim/random.h"
#include "sim/types.h"

namespace reckon::sim {

struct PlantOptions {
  bool deadband = true;  // the aircraft's elevator_deadband_rad
  bool limits = true;    // the aircraft's elevator_limit_rad
  // Sensor noise, standard deviation per telemetry sample (rad, rad/s, rad).
  double noise_alpha_rad = 0.0, noise_q_rad_s = 0.0, noise_theta_rad = 0.0;
  void validate() const;
};

// Dead zone of half-width d (Simulink: 0 inside, u - d sign(u) outside).
inline double dead_zone(double u, double d) { return u > d ? u - d : (u < -d ? u + d : 0.0); }

class Plant {
 public:
  // `dt_ticks`: every interval length (in ticks of tick_s) the engine will
  // ask for. InputError when the aircraft's pitch model does not start with
  // alpha, q, theta, or is too large.
  Plant(const airframe::Aircraft& aircraft, const PlantOptions& options, double tick_s,
        const std::vector<int>& dt_ticks);

  void reset();  // trim: all states zero
  // Elevator command (rad, body sign) through limit and dead zone; held until
  // the next call.
  void set_elevator_command(double delta_e_cmd_rad);
  void set_gust(double w_g_m_s) { gust_alpha_ = w_g_m_s / V_; }
  // Advances by `ticks` ticks with the held inputs (must be one of dt_ticks).
  void advance(int ticks) { advance_prepared(prepared_index(ticks)); }
  // The same in two halves, for a caller that steps by a fixed pattern of
  // intervals: the index of an interval (InputError when it was not
  // prepared), looked up once, and the step by it (inline: 10 800 steps a run).
  int prepared_index(int ticks) const;
  void advance_prepared(int index);

  double alpha() const { return x_(0); }
  double q() const { return x_(1); }
  double theta() const { return x_(2); }
  double elevator_rad() const { return elevator_; }  // after limit and dead zone
  // An elevator command through the travel limit and dead zone (what
  // set_elevator_command holds).
  double limited_elevator(double delta_e_cmd_rad) const;
  // Normal load factor now, g, positive up (airframe/short_period_terms.h:
  // (u0/g)(q - alpha_dot), alpha_dot from the plant's own model with the held
  // elevator and gust), or with the given elevator (after limits) and gust
  // angle of attack w_g/V held instead.
  double normal_load_factor_g() const { return normal_load_factor_g(elevator_, gust_alpha_); }
  double normal_load_factor_g(double elevator_rad, double gust_alpha_rad) const;
  double airspeed_m_s() const { return V_; }
  const VecX& state() const { return x_; }
  // Measured (alpha, q, theta) with sensor noise drawn from rng.
  void measure(Rng& rng, double out[3]) const;

  int n_states() const { return n_; }
  const lti::StateSpace& model() const { return model_; }  // inputs [delta_e, alpha_gust]

 private:
  struct Step {
    MatX Ad;
    MatXin Bd;
  };
  lti::StateSpace model_;
  PlantOptions options_;
  double deadband_ = 0, limit_ = 0, V_ = 1;
  int n_ = 0;
  std::vector<int> index_;  // ticks -> steps_ index, -1 = not prepared
  std::vector<Step> steps_;
  VecX x_;
  double elevator_ = 0, gust_alpha_ = 0;
};

inline void Plant::advance_prepared(int index) {
  const Step& s = steps_[static_cast<std::size_t>(index)];
  with_state_count(n_, [&](auto size) {
    constexpr int N = decltype(size)::value;
    const int n = N > 0 ? N : n_;
    double t[N > 0 ? N : kMaxStates];
    double* x = x_.data();
    small_matvec_sized<N>(s.Ad.data(), n, x, t);
    const double* b0 = s.Bd.data();
    const double* b1 = b0 + n;
    const double e = elevator_, g = gust_alpha_;
    for_each_state<N>(n, [&](int k) { x[k] = t[k] + b0[k] * e + b1[k] * g; });
  });
}

}  // namespace reckon::sim
