// reckon identify loes|derivatives (src/identify, docs/identify.md).
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "airframe/catalogue.h"
#include "common/error.h"
#include "common/output_file.h"
#include "identify/fit_figures.h"
#include "identify/flight_test.h"
#include "identify/identified_aircraft.h"
#include "identify/loes.h"
#include "identify/loes_levels.h"
#include "identify/output_error.h"
#include "identify/flight_data_source.h"
#include "model_input.h"

namespace reckon::cli {

using nlohmann::json;

namespace {

// An infinite bound or undefined correlation (a singular information
// matrix: some combination of parameters does not move the outputs) is null.
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json plot_names(const std::vector<std::filesystem::path>& files) {
  json a = json::array();
  for (const auto& f : files) a.push_back(f.string());
  return a;
}

json frequency_points(const std::vector<identify::FrequencyPoint>& v) {
  json a = json::array();
  for (const auto& f : v) a.push_back({{"w_rad_s", f.w_rad_s}, {"gain_db", f.gain_db}, {"phase_deg", f.phase_deg}});
  return a;
}

void register_loes(CLI::App* identify) {
  struct Options {
    ModelOptions model;
    std::string form = "theta";
    identify::LoesOptions fit;
    std::string plot_dir;
    bool json_out = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = identify->add_subcommand(
      "loes", "fit a lower-order equivalent system and equivalent delay to the pilot-facing model");
  o->model.add_to(cmd);
  cmd->add_option("--form", o->form, "theta: theta/F_s (default), q: q/F_s");
  cmd->add_option("--w-min", o->fit.w_min_rad_s, "lowest fit frequency, rad/s (0.1)");
  cmd->add_option("--w-max", o->fit.w_max_rad_s, "highest fit frequency, rad/s (10)");
  cmd->add_option("--points", o->fit.points, "log-spaced fit frequencies (20)");
  cmd->add_option("--plot", o->plot_dir, "write loes.svg and loes.png (higher-order vs LOES gain and phase) here");
  cmd->add_flag("--json", o->json_out, "print one JSON document");
  cmd->callback([o] {
    const LoadedModel m = load_model(o->model);
    const identify::LoesForm form = identify::parse_loes_form(o->form, "--form");
    const identify::LoesFit fit = identify::fit_loes(m.sys, form, o->fit);
    const identify::Loes& l = fit.loes;
    const bool flagged = identify::mismatch_exceeds_limit(fit);
    std::vector<std::filesystem::path> plots;
    if (!o->plot_dir.empty()) {
      char title[160];
      std::snprintf(title, sizeof title, "%s: LOES (%s form), tau_e = %.3f s, M = %.2f", m.name.c_str(),
                    identify::to_string(form).c_str(), l.tau_e_s, fit.mismatch);
      plots = identify::write_loes_figure(o->plot_dir, title, fit);
    }
    if (o->json_out) {
      json doc{{"model", m.name},
               {"form", identify::to_string(form)},
               {"omega_sp_rad_s", l.omega_sp_rad_s},
               {"zeta_sp", l.zeta_sp},
               {"T_theta2_s", l.T_theta2_s},
               {"K", l.K},
               {"tau_e_s", l.tau_e_s},
               {"mismatch", fit.mismatch},
               {"mismatch_limit", identify::kMismatchLimit},
               {"mismatch_exceeds_limit", flagged},
               {"tau_e_level", identify::equivalent_delay_level(l.tau_e_s)},
               {"zeta_sp_level", identify::short_period_damping_level(l.zeta_sp)},
               {"model_delay_s", m.sys.delay_s()},
               {"converged", fit.converged},
               {"higher_order", frequency_points(fit.higher_order)},
               {"lower_order", frequency_points(fit.lower_order)}};
      if (!plots.empty()) doc["plots"] = plot_names(plots);
      studies::add_sign_keys(doc, m.input_sign);
      print_json(doc);
      return;
    }
    std::printf("%s: LOES (%s form) over %g-%g rad/s, %d points\n", m.name.c_str(), identify::to_string(form).c_str(),
                o->fit.w_min_rad_s, o->fit.w_max_rad_s, o->fit.points);
    std::printf("  omega_sp = %.4f rad/s  zeta_sp = %.4f  T_theta2 = %.4f s  K = %.5g\n", l.omega_sp_rad_s, l.zeta_sp,
                l.T_theta2_s, l.K);
    std::printf("  tau_e = %.4f s (Level %d; model's own delay %.3f s)\n", l.tau_e_s,
                identify::equivalent_delay_level(l.tau_e_s), m.sys.delay_s());
    std::printf("  mismatch = %.3f%s\n", fit.mismatch,
                flagged ? "  ABOVE the limit of 10: the LOES does not describe this system" : "");
    for (const auto& f : plots) std::printf("  wrote %s\n", f.string().c_str());
  });
}

constexpr double kDeg = 180.0 / 3.14159265358979323846;

// The aircraft an estimation starts from: mass, geometry, flight condition
// and starting values; InputError unless it is an aircraft (not a JSON model).
airframe::Aircraft starting_aircraft(const LoadedModel& m) {
  if (!m.aircraft) throw InputError("--model", m.name, "needs an aircraft TOML (stability derivatives), not a state-space model");
  return *m.aircraft;
}

void register_derivatives(CLI::App* identify) {
  struct Options {
    ModelOptions model;
    std::string data, db, pass, estimate, write_aircraft, plot_dir;
    bool json_out = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = identify->add_subcommand(
      "derivatives", "estimate the short-period stability derivatives from flight data (output error)");
  cmd->add_option("--data", o->data, "CSV: t_s, elevator_deg, alpha_deg, q_deg_s[, theta_deg][, nz_g]");
  cmd->add_option("--db", o->db, "the station's session database (with --pass), instead of --data");
  cmd->add_option("--pass", o->pass, "the pass of --db to identify from (its id, as `record list` shows)");
  o->model.add_to(cmd);
  cmd->add_option("--estimate", o->estimate,
                  "comma list (default: CL_alpha,CL_delta_e,Cm_alpha,Cm_q,Cm_delta_e and the biases; e.g. default,input_delay)");
  cmd->add_option("--write-aircraft", o->write_aircraft, "write the identified aircraft TOML here");
  cmd->add_option("--plot", o->plot_dir, "write identification.svg and .png (measured vs identified model) here");
  cmd->add_flag("--json", o->json_out, "print one JSON document");
  cmd->callback([o] {
    const LoadedModel m = load_model(o->model);
    const airframe::Aircraft start = starting_aircraft(m);
    // Every argument is checked before anything is read or written.
    const identify::FlightDataSource from = identify::flight_data_source(o->data, o->db, o->pass);
    const identify::FlightData data = identify::load_flight_data(from);
    const std::string source = identify::source_name(from);
    identify::OutputErrorOptions opts;
    opts.estimate = identify::parse_parameter_list(o->estimate.empty() ? identify::default_estimate_text(from) : o->estimate,
                                                   "--estimate", data.has_theta(), data.has_nz());
    const identify::OutputErrorResult r = identify::estimate_output_error(start, data, opts);
    std::vector<std::filesystem::path> plots;
    if (!o->plot_dir.empty())
      plots = identify::write_identification_figure(o->plot_dir, start.name + ": identified from " + source, data,
                                                    identify::fitted_response(start, data, r));

    if (!o->write_aircraft.empty()) {
      const std::filesystem::path toml =
          o->model.model_file.empty()
              ? airframe::catalogue_dir() / (o->model.aircraft.substr(0, o->model.aircraft.find(':')) + ".toml")
              : std::filesystem::path(o->model.model_file);
      write_output_file("--write-aircraft", o->write_aircraft,
                        identify::identified_aircraft_toml(toml, r, start.name + "-identified", source));
    }
    if (o->json_out) {
      json params = json::array(), names = json::array();
      for (const auto& p : r.parameters)
        params.push_back({{"name", identify::parameter_name(p.parameter)},
                          {"unit", identify::parameter_unit(p.parameter)},
                          {"value", p.value},
                          {"cramer_rao_sd", p.estimated ? finite_or_null(p.cramer_rao_sd) : json(nullptr)},
                          {"start", p.start},
                          {"estimated", p.estimated}});
      for (auto p : r.estimated) names.push_back(identify::parameter_name(p));
      json corr = json::array();
      for (Eigen::Index i = 0; i < r.correlation.rows(); ++i) {
        json row = json::array();
        for (Eigen::Index j = 0; j < r.correlation.cols(); ++j) row.push_back(finite_or_null(r.correlation(i, j)));
        corr.push_back(row);
      }
      json rms{{"alpha_deg", r.residual_rms_alpha_rad * kDeg}, {"q_deg_s", r.residual_rms_q_rad_s * kDeg}};
      if (data.has_theta()) rms["theta_deg"] = r.residual_rms_theta_rad * kDeg;
      if (data.has_nz()) rms["nz_g"] = r.residual_rms_nz_g;
      json doc{{"aircraft", start.name},
                  {"samples", data.t_s.size()},
                  {"dt_s", data.dt_s()},
                  {"parameters", params},
                  {"correlation_order", names},
                  {"correlation", corr},
                  {"residual_rms", rms},
                  {"iterations", r.iterations},
                  {"noise_updates", r.noise_updates},
                  {"converged", r.converged}};
      if (!from.db_path.empty()) doc["source"] = {{"db", from.db_path}, {"pass", from.pass}};
      if (!plots.empty()) doc["plots"] = plot_names(plots);
      print_json(doc);
      return;
    }
    std::printf("%s from %s: %zu samples at %.4g s, %d iterations, %d noise updates\n", start.name.c_str(),
                source.c_str(), data.t_s.size(), data.dt_s(), r.iterations, r.noise_updates);
    std::printf("  %-14s %14s %14s %14s\n", "parameter", "value", "cramer_rao_sd", "start");
    for (const auto& p : r.parameters) {
      char sd[32] = "(held)";
      if (p.estimated) std::snprintf(sd, sizeof sd, "%.4g", p.cramer_rao_sd);
      std::printf("  %-14s %14.6g %14s %14.6g  %s\n", identify::parameter_name(p.parameter).c_str(), p.value, sd, p.start,
                  identify::parameter_unit(p.parameter).c_str());
    }
    std::printf("  residual rms: alpha %.4g deg, q %.4g deg/s\n", r.residual_rms_alpha_rad * kDeg,
                r.residual_rms_q_rad_s * kDeg);
    if (data.has_nz()) std::printf("  residual rms: n_z %.4g g\n", r.residual_rms_nz_g);
    for (const auto& f : plots) std::printf("  wrote %s\n", f.string().c_str());
  });
}

// A simulated identification flight to CSV, for checking an estimator or a
// test plan before flying.
void register_fly(CLI::App* identify) {
  struct Options {
    ModelOptions model;
    std::string input = "doublet", csv;
    double amplitude_deg = 2.0, pulse_width_s = 0.5, start_s = 1.0;
    identify::SimulatedFlight flight;
    double noise_alpha_deg = 0, noise_q_deg_s = 0, noise_theta_deg = 0, sigma_w_ft_s = 0;
    bool json_out = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = identify->add_subcommand("fly", "fly a doublet or 3-2-1-1 on the elevator of a simulated aircraft and write the CSV");
  o->model.add_to(cmd);
  cmd->add_option("--input", o->input, "doublet | 3211");
  cmd->add_option("--amplitude-deg", o->amplitude_deg, "elevator pulse amplitude, deg (body axes), default 2");
  cmd->add_option("--pulse-width-s", o->pulse_width_s, "width of one unit pulse, s (0.5)");
  cmd->add_option("--start-s", o->start_s, "when the input starts, s (1)");
  cmd->add_option("--duration-s", o->flight.duration_s, "record length, s (10)");
  cmd->add_option("--rate-hz", o->flight.sample_hz, "sample rate, Hz (50)");
  cmd->add_option("--noise-alpha-deg", o->noise_alpha_deg, "sensor noise sd, deg");
  cmd->add_option("--noise-q-deg-s", o->noise_q_deg_s, "sensor noise sd, deg/s");
  cmd->add_option("--noise-theta-deg", o->noise_theta_deg, "sensor noise sd, deg");
  cmd->add_option("--turbulence-sigma-ft-s", o->sigma_w_ft_s, "Dryden vertical turbulence sd, ft/s");
  cmd->add_option("--seed", o->flight.seed, "random seed (1)");
  cmd->add_option("--csv", o->csv, "output CSV")->required();
  cmd->callback([o] {
    const LoadedModel m = load_model(o->model);
    identify::SimulatedFlight f = o->flight;
    f.input = {sim::parse_input_shape(o->input, "--input"), o->amplitude_deg / kDeg, o->pulse_width_s, o->start_s};
    // The noise, turbulence, duration and rate flags are range-checked where they enter (option_ranges).
    f.noise_alpha_rad = o->noise_alpha_deg / kDeg;
    f.noise_q_rad_s = o->noise_q_deg_s / kDeg;
    f.noise_theta_rad = o->noise_theta_deg / kDeg;
    if (o->sigma_w_ft_s > 0) {
      f.turbulence.kind = airframe::TurbulenceKind::dryden;
      f.turbulence.sigma_w_m_s = o->sigma_w_ft_s * 0.3048;
    }
    const identify::FlightData d = identify::fly_identification_input(starting_aircraft(m), f);
    identify::write_flight_data_csv(o->csv, d);
    if (o->json_out) print_json({{"csv", o->csv}, {"samples", d.t_s.size()}, {"input", sim::to_string(f.input.shape)}});
  });
  cmd->add_flag("--json", o->json_out, "print one JSON document");
}

}  // namespace

void register_identify_commands(CLI::App& app) {
  auto* identify = app.add_subcommand("identify", "identification: LOES and equivalent delay, derivatives from flight data");
  identify->require_subcommand(1);
  register_loes(identify);
  register_derivatives(identify);
  register_fly(identify);
}

}  // namespace reckon::cli
