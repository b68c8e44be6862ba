#include "identify/flight_test.h"

#include <cmath>

#include "common/error.h"
#include "sim/plant.h"
#include "sim/turbulence.h"

namespace reckon::identify {

FlightData fly_identification_input(const airframe::Aircraft& aircraft, const SimulatedFlight& f) {
  f.input.validate();
  if (!(f.sample_hz > 0.0) || !std::isfinite(f.sample_hz))
    throw InputError("flight.sample_hz", format_number(f.sample_hz), "must be positive and finite");
  if (!(f.duration_s > 0.0) || !std::isfinite(f.duration_s))
    throw InputError("flight.duration_s", format_number(f.duration_s), "must be positive and finite");
  const double dt = 1.0 / f.sample_hz;
  sim::PlantOptions po;
  po.deadband = f.deadband;
  po.limits = f.deadband;
  po.noise_alpha_rad = f.noise_alpha_rad;
  po.noise_q_rad_s = f.noise_q_rad_s;
  po.noise_theta_rad = f.noise_theta_rad;
  sim::Plant plant(aircraft, po, dt, {1});
  plant.reset();
  sim::Rng rng(f.seed);
  sim::DiscreteTurbulence turbulence;
  if (f.turbulence.kind != airframe::TurbulenceKind::none) {
    turbulence = sim::DiscreteTurbulence(f.turbulence, aircraft.flight_condition.airspeed_m_s, dt);
    turbulence.reset(rng);
  }
  const int step = plant.prepared_index(1);
  const auto n = static_cast<std::size_t>(std::floor(f.duration_s * f.sample_hz + 1e-9)) + 1;
  FlightData d;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    plant.set_elevator_command(f.input.value(t));
    plant.set_gust(turbulence.active() ? turbulence.output() : 0.0);
    double y[3];
    plant.measure(rng, y);
    d.t_s.push_back(t);
    d.elevator_rad.push_back(plant.elevator_rad());
    d.alpha_rad.push_back(y[0]);
    d.q_rad_s.push_back(y[1]);
    d.theta_rad.push_back(y[2]);
    plant.advance_prepared(step);
    if (turbulence.active()) turbulence.advance(rng);
  }
  return d;
}

}  // namespace reckon::identify
