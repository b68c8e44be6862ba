#pragma once
// `reckon reproduce sim`: the Section 5.5 study (thesis Tables 5.2-5.5). Four
// predictor variants at additional delays of 1..6 display frames (33-200 ms)
// on the 183 ms baseline, eq. 5.1 turbulence plus a 4 ft/s 1 - cos gust,
// flown by a fixed pilot model on the synthetic tracking task; the published
// numbers side by side with ours. Results come from the physics; nothing is
// tuned to the table. Extra rows: a Cm_alpha sensitivity airframe, the
// prediction horizon with and without the 183 ms baseline, and a high-gain
// lead pilot on the compensated display (the instant stick-to-display path
// of eq. 4.10).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/monte_carlo.h"
#include "sim/pilot_request.h"

namespace reckon::sim {

struct ReproduceOptions {
  int runs = 20;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string task = "mil1797a-1a";
  double pilot_omega_c_rad_s = 1.5;  // crossover pilot (eq. 2.12)
  double pilot_delay_s = 0.25;
  double turbulence_sigma_ft_s = 1.0;
  double cm_alpha_sensitivity_per_deg = 0.0025;
  bool extras = true;  // sensitivity, horizon and lead-pilot rows
  // Another pilot than the crossover one: chosen by an analysis (Neal-Smith
  // or OCM, pilot_request.h) once on the uncompensated baseline loop and
  // held fixed across delays, like the crossover pilot. Needs the resolver.
  PilotRequest pilot_request;
  PilotResolver pilot_resolver;
};

struct ReproPoint {
  double additional_delay_ms = 0;  // nominal (published row)
  double effective_delay_ms = 0;   // N whole frames
  Summary uncompensated, compensated;  // RMSTE, deg
  Summary rmsde_compensated;
  int pio_uncompensated = 0, pio_compensated = 0;
  double published_uncompensated = NAN, published_compensated = NAN;
  std::string published_uncompensated_text, published_compensated_text;  // as printed (their precision)
};

struct ReproVariant {
  std::string name, feedback, spec, table;
  std::string note;
  std::vector<ReproPoint> points;
};

struct LoopMargins {
  double additional_delay_ms = 0;
  double gain_margin_db = NAN, phase_margin_deg = NAN, crossover_rad_s = NAN, phase_crossover_rad_s = NAN;
};

struct Reproduction {
  std::vector<ReproVariant> variants;  // the four tables
  std::vector<ReproVariant> extras;    // sensitivity, horizon, lead pilot
  PilotSpec pilot;
  std::vector<LoopMargins> margins;    // uncompensated loop Y_p Y_c e^{-s tau} (none for the OCM)
  std::string task_label;
  bool task_synthetic = false;
  std::vector<std::string> assumptions;
  int runs = 0;
  std::uint64_t seed = 0;
};

// The Section 5.5 loop (Appendix G airframe given by the caller): the
// aircraft's baseline split 150 ms up / 33 ms down (G.2), a crossover pilot
// (eq. 2.12), eq. 5.1 turbulence with L = 500 ft, the 4 ft/s 1 - cos gust at
// 20 s, eq. 5.11 sensor noise, the additional delay as whole display frames.
// Shared by reproduce sim and reproduce link (which moves the additional
// delay to an interpolated downlink so that it can vary).
LoopConfig section55_loop(const airframe::Aircraft& ac, const Task& task, double pilot_omega_c_rad_s, double pilot_delay_s,
                          double turbulence_sigma_ft_s);

Reproduction reproduce_section55(const ReproduceOptions& o, const std::filesystem::path& thesis_dir);

}  // namespace reckon::sim
