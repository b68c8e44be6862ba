#pragma once
// Flight-test time histories for output-error estimation: the elevator and
// the measured response on one uniform time base, SI and radians inside.
// The CSV form has a header row with the columns reckon writes (t_s,
// elevator_deg, alpha_deg, q_deg_s, theta_deg, nz_g; other columns, and lines
// starting with '#', are ignored). The elevator is in body axes (positive
// trailing edge down), as airframe's derivatives are.
#include <istream>
#include <string>
#include <vector>

namespace reckon::identify {

struct FlightData {
  std::vector<double> t_s;
  std::vector<double> elevator_rad;
  std::vector<double> alpha_rad;
  std::vector<double> q_rad_s;
  std::vector<double> theta_rad;  // empty when not measured
  // Normal load factor, g, positive up (airframe/short_period_terms.h);
  // empty when not measured. Its trim value (1 g in level flight, or 0 as
  // reckon simulate writes the change from trim) goes into its bias.
  std::vector<double> nz_g;
  double dt_s() const { return t_s.size() > 1 ? (t_s.back() - t_s.front()) / static_cast<double>(t_s.size() - 1) : 0.0; }
  bool has_theta() const { return !theta_rad.empty(); }
  bool has_nz() const { return !nz_g.empty(); }
};

inline constexpr int kMinSamples = 50;        // fewer cannot fix five derivatives and biases
inline constexpr double kMinDuration_s = 2.0;  // at least a few short-period time constants

// Throws InputError naming the column: missing (t_s, elevator_deg,
// alpha_deg, q_deg_s), a cell that is not a finite number (with its row),
// time not increasing uniformly (t_s), too short (fewer than kMinSamples
// samples or kMinDuration_s), no excitation (an elevator that does not move).
FlightData read_flight_data_csv(std::istream& in, const std::string& source);
FlightData load_flight_data_csv(const std::string& path);
// The same columns (theta_deg, nz_g when measured); InputError "flight_data.csv" when the
// file cannot be written.
void write_flight_data_csv(const std::string& path, const FlightData& data);

// The checks above on data already in memory (`source` names it).
void validate(const FlightData& data, const std::string& source);

}  // namespace reckon::identify
