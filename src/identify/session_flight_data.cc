#include "identify/session_flight_data.h"

#include "common/error.h"

namespace reckon::identify {

namespace {
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
}

FlightData flight_data_from_pass(const record::SessionReader& reader, record::PassId pass) {
  record::require_pass(reader, pass);
  const std::vector<record::Sample> rows = reader.samples(pass);
  const std::string source = "pass " + std::to_string(pass);
  if (rows.empty()) throw InputError("pass", std::to_string(pass), "has no samples recorded");
  FlightData d;
  for (const record::Sample& s : rows) {
    d.t_s.push_back(s.t_s);
    d.elevator_rad.push_back(s.elevator_deg * kRadPerDeg);
    d.alpha_rad.push_back(s.alpha_deg * kRadPerDeg);
    d.q_rad_s.push_back(s.q_deg_s * kRadPerDeg);
    d.theta_rad.push_back(s.theta_D_deg * kRadPerDeg);
  }
  validate(d, source);
  return d;
}

FlightData load_flight_data_from_session(const std::string& db_path, record::PassId pass) {
  return flight_data_from_pass(*record::open_session_reader(db_path), pass);
}

}  // namespace reckon::identify
