#pragma once
// One pass of the station's session database (docs/record.md) as flight
// data, read through record's SessionReader. The sample table has one row
// per display frame (uniform in t_s, the pass clock), and its columns are
// in degrees already: t_s, elevator_deg (the elevator, body axes, positive
// trailing edge down: the plant's after limit and dead zone in a simulated
// pass, the commanded -K_G stick on a remote vehicle, which reports none),
// alpha_deg and q_deg_s (the telemetry the frame showed) and theta_D_deg
// (the delayed pitch the display showed, of the same telemetry sample, so
// it is taken as theta). The responses are therefore the downlink delay
// (and any added delay) older than the elevator: estimate input_delay.
// n_z is not recorded (the station would need the vehicle's normal
// accelerometer in its telemetry and a sample column for it).
#include <string>

#include "identify/flight_data.h"
#include "record/session_reader.h"

namespace reckon::identify {

// InputError("pass", ...) when the session has no such pass or the pass
// has no samples; the checks of flight_data.h (validate) otherwise.
FlightData flight_data_from_pass(const record::SessionReader& reader, record::PassId pass);
FlightData load_flight_data_from_session(const std::string& db_path, record::PassId pass);

}  // namespace reckon::identify
