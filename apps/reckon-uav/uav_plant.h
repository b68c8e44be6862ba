#pragma once
// The simulated aircraft inside reckon-uav: an airframe's pitch model
// (elevator command -> [alpha, q, theta, ...]) discretised with a zero-order
// hold, behind the elevator travel limit and dead zone, with a first-order
// (Markov) vertical gust entering as angle of attack, and Gaussian sensor
// noise on what it reports. Everything is a perturbation from trim, SI units.
#include <Eigen/Dense>
#include <random>
#include <string>

#include "airframe/aircraft.h"
#include "lti/discretise.h"

namespace reckon::uav {

// Vertical-gust intensity at low altitude (MIL-F-8785C: sigma_w = 0.1 W20
// with W20 = 15/30/45 kt for light/moderate/severe), scale length = altitude.
struct Turbulence {
  double sigma_w_m_s = 0.0;
  double scale_length_m = 152.4;  // 500 ft
};
// "none", "light", "moderate", "severe"; InputError otherwise.
Turbulence turbulence_level(const std::string& field, const std::string& name);

struct SensorNoise {
  double pitch_rad = 0.0;       // standard deviations
  double pitch_rate_rad_s = 0.0;
  double alpha_rad = 0.0;
};

struct Telemetry {
  double alpha_rad, q_rad_s, theta_rad;        // measured (with noise)
  double true_alpha_rad, true_q_rad_s, true_theta_rad;
  double elevator_rad;                         // after limit and dead zone, body sign
};

class UavPlant {
 public:
  // Throws InputError for a non-positive rate or an aircraft whose pitch
  // model does not start with the states alpha, q, theta.
  UavPlant(const airframe::Aircraft& aircraft, double rate_hz, Turbulence turbulence, SensorNoise noise,
           std::uint64_t seed);

  // Stick as a fraction of full travel, positive AFT (pull), in [-1, 1]
  // (values beyond are saturated by the elevator limit, as a real stick
  // cannot command more than full travel).
  void set_stick(double stick_aft);
  // Advances one sample period.
  void step();
  Telemetry telemetry();

  double dt_s() const { return plant_.dt_s; }
  double elevator_command_rad() const;  // before limit and dead zone
  double elevator_rad() const;          // what the airframe sees

 private:
  airframe::Aircraft aircraft_;
  lti::DiscreteStateSpace plant_;  // inputs [elevator, gust alpha]
  Eigen::VectorXd x_, x_next_;
  double stick_ = 0.0, gust_alpha_ = 0.0, gust_pole_ = 0.0, gust_sigma_alpha_ = 0.0;
  SensorNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace reckon::uav
