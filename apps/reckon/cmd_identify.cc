// reckon identify loes|derivatives (src/identify, docs/identify.md).
#include <cstdio>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "identify/loes.h"
#include "identify/loes_levels.h"
#include "model_input.h"

namespace reckon::cli {

using nlohmann::json;

namespace {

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
  cmd->add_flag("--json", o->json_out, "print one JSON document");
  cmd->callback([o] {
    const LoadedModel m = load_model(o->model);
    const identify::LoesForm form = identify::parse_loes_form(o->form, "--form");
    const identify::LoesFit fit = identify::fit_loes(m.sys, form, o->fit);
    const identify::Loes& l = fit.loes;
    const bool flagged = identify::mismatch_exceeds_limit(fit);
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
  });
}

}  // namespace

void register_identify_commands(CLI::App& app) {
  auto* identify = app.add_subcommand("identify", "identification: LOES and equivalent delay, derivatives from flight data");
  identify->require_subcommand(1);
  register_loes(identify);
}

}  // namespace reckon::cli
