#pragma once
// A simulated identification flight: the input (sim/identification_input.h) on the
// elevator of sim's Plant (the aircraft as every simulation flies it), with
// vertical turbulence and sensor noise, sampled at a fixed rate into
// FlightData. What a test or a user checking an estimator before a real
// flight would generate.
#include <cstdint>

#include "airframe/aircraft.h"
#include "airframe/turbulence.h"
#include "identify/flight_data.h"
#include "sim/identification_input.h"

namespace reckon::identify {

// The generators live in sim (experiments, reckon-uav and the station fly
// them too); identify names them as before.
using sim::InputDesign;
using sim::InputShape;
using sim::parse_input_shape;

struct SimulatedFlight {
  InputDesign input;  // amplitude in rad of elevator, body axes
  double duration_s = 10.0;
  double sample_hz = 50.0;
  airframe::TurbulenceSpec turbulence;  // none by default
  double noise_alpha_rad = 0.0, noise_q_rad_s = 0.0, noise_theta_rad = 0.0;  // per sample
  std::uint64_t seed = 1;
  // The aircraft's dead zone and travel limit are left out by default: the
  // estimator's model is linear (a real flight holds the input above them).
  bool deadband = false;
};

FlightData fly_identification_input(const airframe::Aircraft& aircraft, const SimulatedFlight& flight);

}  // namespace reckon::identify
