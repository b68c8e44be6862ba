// reckon model list|show, reckon freq, reckon predictor.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "airframe/catalogue.h"
#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "lti/analysis.h"
#include "lti/frequency_response.h"
#include "lti/matrix_exponential.h"
#include "lti/model_json.h"
#include "lti/transfer_function.h"
#include "model_input.h"

namespace reckon::cli {

using nlohmann::json;

namespace {

json poles_json(const lti::StateSpace& sys) {
  json out = json::array();
  const Eigen::VectorXcd p = lti::poles(sys);
  for (Eigen::Index i = 0; i < p.size(); ++i) out.push_back({p(i).real(), p(i).imag()});
  return out;
}

json signal_names(const std::vector<lti::Signal>& v) {
  json a = json::array();
  for (const auto& s : v) a.push_back(s.unit.empty() ? s.name : s.name + "_" + s.unit);
  return a;
}

// Literal factors of a SISO pitch-attitude model
// K (s + 1/T_theta2) / (s (s^2 + 2 zeta omega s + omega^2)) read off its
// poles and zeros; nullopt when the model is not of that form. K_theta is
// the numerator's s coefficient in the model's own sign.
std::optional<json> pitch_literal_factors(const lti::StateSpace& sys) {
  if (sys.n_inputs() != 1 || sys.n_outputs() != 1 || sys.n_states() != 3) return std::nullopt;
  const lti::TransferFunction tf = lti::to_transfer_function(sys);
  if (tf.den.size() != 4 || std::abs(tf.den(3)) > 1e-9 * std::max(1.0, std::abs(tf.den(2)))) return std::nullopt;
  if (tf.num.size() != 2 || tf.num(0) == 0.0 || tf.num(1) == 0.0) return std::nullopt;
  const double w2 = tf.den(2), two_zw = tf.den(1);
  if (w2 <= 0) return std::nullopt;
  const double w = std::sqrt(w2);
  return json{{"omega_sp_rad_s", w}, {"zeta_sp", two_zw / (2 * w)}, {"T_theta2_s", tf.num(0) / tf.num(1)}, {"K_theta", tf.num(0)}};
}


double require_delay(double d, const char* field = "--delay") {
  if (!std::isfinite(d) || d < 0) throw InputError(field, format_number(d), "delay must be finite and >= 0 s");
  return d;
}

}  // namespace

void register_model_commands(CLI::App& app) {
  auto* model = app.add_subcommand("model", "the built-in aircraft catalogue and model inspection");
  model->require_subcommand(1);

  // reckon model list
  {
    auto* cmd = model->add_subcommand("list", "list the built-in aircraft");
    auto json_out = std::make_shared<bool>(false);
    cmd->add_flag("--json", *json_out, "print one JSON document");
    cmd->callback([json_out] {
      json list = json::array();
      for (const auto& name : airframe::catalogue_names()) {
        const airframe::Aircraft a = airframe::load_catalogue_aircraft(name);
        list.push_back({{"name", name}, {"description", a.description}, {"delay_s", a.delay_s}, {"modes", a.mode_names()}});
      }
      if (*json_out) {
        print_json({{"aircraft", list}});
        return;
      }
      for (const auto& a : list)
        std::printf("%-20s %s\n", a["name"].get<std::string>().c_str(), a["description"].get<std::string>().c_str());
    });
  }

  // reckon model show
  {
    auto* cmd = model->add_subcommand("show", "print a model: matrices, literal factors, poles");
    auto opts = std::make_shared<ModelOptions>();
    opts->as_written = true;  // a linear-systems tool: the model as written
    auto json_out = std::make_shared<bool>(false);
    opts->add_to(cmd);
    cmd->add_flag("--json", *json_out, "print one JSON document");
    cmd->callback([opts, json_out] {
      const LoadedModel m = load_model(*opts);
      json doc = {{"name", m.name},
                  {"states", signal_names(m.sys.states)},
                  {"inputs", signal_names(m.sys.inputs)},
                  {"outputs", signal_names(m.sys.outputs)},
                  {"A", lti::matrix_to_json(m.sys.A())},
                  {"B", lti::matrix_to_json(m.sys.B())},
                  {"C", lti::matrix_to_json(m.sys.C())},
                  {"D", lti::matrix_to_json(m.sys.D())},
                  {"delay_s", m.sys.delay_s()},
                  {"poles", poles_json(m.sys)}};
      if (m.aircraft) {
        const airframe::LiteralFactors lf = m.aircraft->literal_factors();
        doc["literal_factors"] = {{"omega_sp_rad_s", lf.omega_sp_rad_s},
                                  {"zeta_sp", lf.zeta_sp},
                                  {"T_theta2_s", lf.T_theta2_s},
                                  {"K_theta", lf.K_theta}};
        doc["description"] = m.aircraft->description;
        doc["mode"] = m.aircraft->mode;
        doc["stick_gain"] = m.aircraft->stick_gain;
        doc["elevator_deadband_deg"] = m.aircraft->elevator_deadband_rad * 180.0 / M_PI;
        doc["elevator_limit_deg"] = m.aircraft->elevator_limit_rad * 180.0 / M_PI;
      } else if (auto lf = pitch_literal_factors(m.sys)) {
        doc["literal_factors"] = *lf;
      } else {
        doc["literal_factors"] = nullptr;
      }
      if (*json_out) {
        print_json(doc);
        return;
      }
      std::printf("%s", m.name.c_str());
      if (m.aircraft) std::printf(": %s", m.aircraft->description.c_str());
      std::printf("\n  states: %s\n  input: %s  output: %s  baseline delay: %.3f s\n", doc["states"].dump().c_str(),
                  doc["inputs"].dump().c_str(), doc["outputs"].dump().c_str(), m.sys.delay_s());
      print_matrix("A", m.sys.A());
      print_matrix("B", m.sys.B());
      print_matrix("C", m.sys.C());
      print_matrix("D", m.sys.D());
      if (!doc["literal_factors"].is_null()) {
        const json& lf = doc["literal_factors"];
        std::printf("  short period: omega_sp = %.4g rad/s, zeta_sp = %.4g, T_theta2 = %.4g s, K_theta = %.4g\n",
                    lf["omega_sp_rad_s"].get<double>(), lf["zeta_sp"].get<double>(), lf["T_theta2_s"].get<double>(),
                    lf["K_theta"].get<double>());
      }
      std::printf("  poles:");
      for (const auto& p : doc["poles"]) std::printf(" %.4g%+.4gj", p[0].get<double>(), p[1].get<double>());
      std::printf("\n");
    });
  }

  // reckon freq
  {
    auto* cmd = app.add_subcommand("freq", "frequency response of output/input with the exact delay");
    auto opts = std::make_shared<ModelOptions>();
    opts->as_written = true;  // a linear-systems tool: the model as written
    auto delay = std::make_shared<double>(0.0);
    auto w_text = std::make_shared<std::string>();
    auto json_out = std::make_shared<bool>(false);
    opts->add_to(cmd);
    cmd->add_option("--delay", *delay, "additional delay on top of the model's own, s")->default_val(0.0);
    cmd->add_option("--w", *w_text, "frequencies W1,W2,... rad/s (increasing)")->required();
    cmd->add_flag("--json", *json_out, "print one JSON document");
    cmd->callback([=] {
      require_delay(*delay);
      const LoadedModel m = load_model(*opts);
      const std::vector<double> w = parse_number_list("--w", *w_text);
      for (double wk : w) check_range("--w", wk, limits::frequency_rad_s);
      const lti::Bode b = lti::bode(m.sys, w, *delay);
      json doc = {{"name", m.name},
                  {"w_rad_s", b.w_rad_s},
                  {"mag_db", b.mag_db},
                  {"phase_deg", b.phase_deg},
                  {"delay_s", *delay},
                  {"total_delay_s", m.sys.delay_s() + *delay}};
      require_finite(doc);
      if (*json_out) {
        print_json(doc);
        return;
      }
      std::printf("%s, total delay %.4g s (additional %.4g s)\n%12s %12s %12s\n", m.name.c_str(), m.sys.delay_s() + *delay,
                  *delay, "w_rad_s", "mag_db", "phase_deg");
      for (std::size_t k = 0; k < w.size(); ++k) std::printf("%12.6g %12.6g %12.6g\n", w[k], b.mag_db[k], b.phase_deg[k]);
    });
  }

  // reckon predictor
  {
    auto* cmd = app.add_subcommand("predictor", "state-predictor matrices phi = e^{A tau}, gamma = int_0^tau e^{As} ds B (eq. 4.11-4.12)");
    auto opts = std::make_shared<ModelOptions>();
    auto delay = std::make_shared<double>(0.0);
    auto json_out = std::make_shared<bool>(false);
    opts->add_to(cmd);
    cmd->add_option("--delay", *delay, "additional delay; the horizon is the model's own delay plus this, s")->default_val(0.0);
    cmd->add_flag("--json", *json_out, "print one JSON document");
    cmd->callback([=] {
      require_delay(*delay);
      const LoadedModel m = load_model(*opts);
      const double tau = m.sys.delay_s() + *delay;
      const lti::DelayIntegral d = lti::van_loan(m.sys.A(), m.sys.B(), tau);
      // Eq. 4.13 gains: y_pred = C phi x + C gamma u (gamma already holds B,
      // and for an aircraft also the stick gain K_G).
      json doc = {{"name", m.name},
                  {"delay_s", *delay},
                  {"total_delay_s", tau},
                  {"phi", lti::matrix_to_json(d.phi)},
                  {"gamma", lti::matrix_to_json(d.gamma)},
                  {"C_phi", lti::matrix_to_json(m.sys.C() * d.phi)},
                  {"C_gamma", lti::matrix_to_json(m.sys.C() * d.gamma)}};
      studies::add_sign_keys(doc, m.input_sign);
      require_finite(doc);
      if (*json_out) {
        print_json(doc);
        return;
      }
      std::printf("%s, prediction horizon %.4g s\n", m.name.c_str(), tau);
      print_matrix("phi", d.phi);
      print_matrix("gamma", d.gamma);
      print_matrix("C phi", m.sys.C() * d.phi);
      print_matrix("C gamma", m.sys.C() * d.gamma);
    });
  }
}

}  // namespace reckon::cli
