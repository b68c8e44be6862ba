#pragma once
// TOML experiment files (issue 5 item 6). Every field is optional except
// the aircraft and the pilot (or an [input] in its place); unknown keys are errors naming the key (a
// typo must not silently change a study), except inside [meta]. Units are in
// the key names (SI inside the library).
//
//   name = "baseline 1A"
//   aircraft = "utility-uav"        # catalogue name[:mode], or
//   # aircraft_file = "my.toml"     # an aircraft TOML (relative to this file)
//   seed = 1
//   runs = 20
//   duration_s = 45                 # default: the task's length
//   [delays]   additional_ms = 100 (or additional_s), uplink_s = 0.150,
//              downlink_s = 0.033 (default: baseline - 33 ms, 33 ms),
//              mode = "frames" | "interpolated", interpolation = "linear" | "hold"
//   [rates]    stick_hz = 120, telemetry_hz = 130, display_hz = 30, plant_hz = 120
//   [pilot]    model = "neal_smith": gain, lead_s, lag_s, delay_s (0.3),
//                fast_pole_rad_s (20), integrator (false), stick_limit (1)
//              model = "neal_smith", from = "analysis": the pilot hq's Neal-Smith
//                analysis finds for this loop (aircraft + total delay, or the
//                compensator's pilot_view): variant ("original" | "milstd"),
//                category ("A" | "B" | "C") or bandwidth_rad_s, droop_db (-3),
//                fast_pole_rad_s (20), stick_limit; gain, lead_s, lag_s, delay_s and
//                integrator are the analysis' (giving one is an error)
//              model = "crossover": omega_c_rad_s, lead_s, lag_s, neuromuscular_s, delay_s
//              model = "ocm": the OCM pilot with remnant (hq's solution for this
//                loop): delay_s (tau, 0.2), observation_noise_ratio (0.01),
//                motor_noise_ratio (0.003), neuromuscular_s (0.1),
//                forcing_bandwidth_rad_s (the task's, else 1), pade_order (2),
//                remnant (true), command_rms_deg (default: the task's RMS
//                command; the remnant scales with it), rate_window_s (one
//                display frame), stick_limit
//   [input]    kind = "doublet" | "3211", amplitude_deg (of elevator, body
//              axes, either sign), pulse_s (0.5), start_s (1): an
//              identification input flown open loop in place of the pilot's
//              stick for the whole run (no [pilot] then; identification_input.h)
//   [task]     name = "mil1797a-1a" (a file in data/tasks) | "smoothed_step"
//                (amplitude_deg 10, omega_rad_s 3.5, start_s 1, duration_s 10)
//                | "gust_rejection" (duration_s) | "sum_of_sines" (amplitudes_deg,
//                omegas_rad_s, duration_s) | "ocm_forcing" (sigma_deg 1,
//                bandwidth_rad_s 1, duration_s 60); or file = "path.csv"
//   [turbulence] model = "none" | "von_karman_5_1" | "dryden" | "thesis_monic_5_1",
//                sigma_w_ft_s (or sigma_w_m_s), scale_length_ft (500) (or _m), intensity
//   [gust]     peak_ft_s (or peak_m_s), start_s, omega_rad_s (3.5), shape = "bump" | "ramp"
//   [sensor_noise] alpha_deg, q_deg_s, theta_deg (standard deviation per sample)
//   [plant]    deadband = true, limits = true
//   [compensator] spec = "kalman:measure=theta" (compensate/spec.h grammar)
//   [link]     delay_points_s = [[0, 0.1], [45, 0.4]] (added downlink delay,
//              piecewise linear, a repeated time is a jump), dropouts_s =
//              [[20, 22]], horizon = "fixed" | "tracking" | "oracle",
//              fixed_horizon_s, horizon_offset_s (0), timeout_s (0.3),
//              latency_noise_s (0.002), tracking_gain (1/16); needs
//              delays.mode = "interpolated" (sim/link_conditions.h)
//   [metrics]  desired_mil (5), adequate_mil (10), pio_amplitude_deg (1),
//              pio_half_cycles (6), pio_max_half_period_s (2), start_s (0)
#include <cstdint>
#include <filesystem>
#include <string>

#include "compensate/factory.h"
#include "sim/engine.h"
#include "sim/pilot_request.h"

namespace reckon::sim {

struct Experiment {
  std::string name;
  std::filesystem::path file;
  std::string aircraft_name;
  std::uint64_t seed = 1;
  int runs = 1;
  std::string compensator_spec;  // empty: none
  LoopConfig config;             // with config.delays.additional_s from the file
  PilotRequest pilot_request;    // kind none: the file gave the pilot itself
  PilotResolver pilot_resolver;  // set when pilot_request asks for an analysis
};

// InputError naming the field ("pilot.gain", "delays.additional_ms", ...)
// and the value for anything malformed.
// `resolver` fills pilots chosen by an analysis (pilot_request.h); without
// one such a pilot is an InputError naming pilot.model.
Experiment load_experiment(const std::filesystem::path& path, const PilotResolver& resolver = {});
Experiment parse_experiment(const std::string& toml_text, const std::filesystem::path& base_dir,
                            const std::string& source_name = "experiment", const PilotResolver& resolver = {});

// The experiment's loop at another additional delay (the compensator is
// rebuilt for it; a pilot chosen by an analysis is chosen again).
LoopConfig config_at_delay(const Experiment& e, double additional_s);

// Compensator hook from a spec (compensate/spec.h), for `aircraft`;
// InputError naming compensator.spec for a bad spec.
CompensatorHook make_compensator_hook(const std::string& spec, const airframe::Aircraft& aircraft,
                                      const std::filesystem::path& base_dir);
// The same with the predictor built from another model (a perturbed one,
// Table D.4), as compensate::SpecContext::predictor_model takes it.
CompensatorHook make_compensator_hook(const std::string& spec, const airframe::Aircraft& aircraft,
                                      const std::filesystem::path& base_dir,
                                      const compensate::LoadedPredictorModel& predictor_model,
                                      const std::string& predictor_model_label);

// An analysed pilot for `loop`: fills the task- and rate-dependent defaults
// (OCM: command RMS, rate window, forcing bandwidth), asks the resolver,
// validates. `loop.pilot` carries the options already given.
PilotSpec resolve_requested_pilot(PilotRequest request, const PilotResolver& resolver, LoopConfig loop);

// The RMS of the task's command over its duration (table and forcing), rad.
double task_command_rms_rad(const Task& task, double duration_s, int stick_hz);

}  // namespace reckon::sim
