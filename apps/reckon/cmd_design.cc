// reckon design lead-lag|velocity|predictor|kalman-predictor|washout|sensitivity:
// the delay compensators of the compensate module (thesis Sections 2.5,
// 3.2-3.3, 4.2, 5.5). Every command prints readable text, or one JSON
// document with --json (the same values). Where a model is given the
// compensated, uncompensated and delay-free loops are graded by hq's
// Bandwidth criterion (the one implementation in reckon).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "compensate/kalman_predictor.h"
#include "compensate/lead_lag.h"
#include "compensate/spec.h"
#include "compensate/state_predictor.h"
#include "compensate/velocity_predictor.h"
#include "compensate/washout.h"
#include "hq/bandwidth.h"
#include "lti/discretise.h"
#include "lti/model_json.h"
#include "model_input.h"
#include "studies/hq_json.h"
#include "studies/sensitivity.h"
#include "studies/sensitivity_json.h"

namespace reckon::cli {

using nlohmann::json;
namespace cp = compensate;
using studies::bandwidth_json;
using studies::case_label;
using studies::CriteriaCase;
using studies::neal_smith_json;
using studies::SensitivityOptions;
using studies::SensitivityStudy;

namespace {

double checked_delay(double d, const char* field = "--delay") {
  if (!std::isfinite(d) || d < 0) throw InputError(field, format_number(d), "must be finite and >= 0 seconds");
  return d;
}

// hq's Bandwidth (Category A) of what the pilot sees.
json metrics_json(const lti::DelayedSystem& seen) { return bandwidth_json(hq::bandwidth(seen)); }

std::string scalar_text(const json& v) {
  if (v.is_null()) return "-";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v.get<double>());
  return b;
}

// A design document as text: "key: value" per scalar, a list inline, a
// matrix row by row, a nested object (or a list of them) indented below
// its key, in the document's order.
void print_text(const json& doc, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    const json& v = it.value();
    if (v.is_object()) {
      std::printf("%s%s:\n", pad.c_str(), it.key().c_str());
      print_text(v, indent + 2);
    } else if (v.is_array() && !v.empty() && v.front().is_array()) {
      std::printf("%s%s =\n", pad.c_str(), it.key().c_str());
      for (const auto& row : v) {
        std::printf("%s ", pad.c_str());
        for (const auto& x : row) std::printf(" %14.6g", x.is_number() ? x.get<double>() : NAN);
        std::printf("\n");
      }
    } else if (v.is_array() && !v.empty() && v.front().is_object()) {
      std::printf("%s%s:\n", pad.c_str(), it.key().c_str());
      for (std::size_t i = 0; i < v.size(); ++i) {
        std::printf("%s  [%zu]\n", pad.c_str(), i + 1);
        print_text(v[i], indent + 4);
      }
    } else if (v.is_array()) {
      std::string items;
      for (const auto& x : v) items += (items.empty() ? "" : ", ") + scalar_text(x);
      std::printf("%s%s: %s\n", pad.c_str(), it.key().c_str(), items.c_str());
    } else {
      std::printf("%s%s: %s\n", pad.c_str(), it.key().c_str(), scalar_text(v).c_str());
    }
  }
}

void emit(const json& doc, bool as_json) {
  if (as_json) return print_json(doc);
  print_text(doc, 0);
}

// Common flags: model, --delay, --json.
struct Common {
  ModelOptions model;
  double delay = 0.0;
  bool json_out = false;
  bool include_baseline = false;
};

void add_common(CLI::App* cmd, Common& c, bool model_required = true) {
  c.model.add_to(cmd, model_required);
  cmd->add_option("--delay", c.delay, "additional delay to compensate, s")->required();
  cmd->add_flag("--json", c.json_out, "print one JSON document");
}

json predictor_json(const cp::StatePredictor& p) {
  return {{"horizon_s", p.options().delay_s},
          {"predict", cp::to_string(p.options().predict)},
          {"integrates", p.integrates()},
          {"phi", lti::matrix_to_json(p.phi())},
          {"gamma", lti::matrix_to_json(p.gamma())},
          {"C_phi", lti::matrix_to_json(p.K_phi())},
          {"C_Phi_B_KG", p.K_gamma()},
          {"states", [&] {
             json a = json::array();
             for (const auto& s : p.model().states) a.push_back(s.name);
             return a;
           }()}};
}

// reckon design lead-lag
void register_lead_lag(CLI::App* design) {
  auto* cmd = design->add_subcommand("lead-lag", "Crane (eq. 2.21-2.24) or Franklin-Powell (eq. 3.1-3.4) lead/lag");
  auto c = std::make_shared<Common>();
  auto method = std::make_shared<std::string>("crane");
  auto wc = std::make_shared<double>(3.5);
  auto pole_limit = std::make_shared<double>(70.0);
  auto kd = std::make_shared<std::optional<double>>();
  add_common(cmd, *c, false);
  cmd->add_option("--method", *method, "crane | franklin-powell")->default_val("crane");
  cmd->add_option("--wc", *wc, "crossover (Crane) or maximum-lead (Franklin-Powell) frequency, rad/s")->default_val(3.5);
  cmd->add_option("--pole-limit", *pole_limit, "largest allowed |pole|, rad/s")->default_val(70.0);
  cmd->add_option("--kd", *kd, "gain K_d (default: unit gain at wc)");
  cmd->callback([=] {
    cp::LeadLagOptions o;
    o.method = cp::parse_lead_lag_method("--method", *method);
    o.omega_c_rad_s = *wc;
    o.delay_s = checked_delay(c->delay);
    o.pole_limit_rad_s = *pole_limit;
    o.K_d = *kd;
    const cp::LeadLag l(o);
    json doc = {{"method", cp::to_string(o.method)},
                {"wc_rad_s", *wc},
                {"delay_s", o.delay_s},
                {"K_d", l.K_d()},
                {"T_n_s", l.T_n_s()},
                {"T_d_s", l.T_d_s()},
                {"zero_rad_s", l.zero_rad_s()},
                {"pole_rad_s", l.pole_rad_s()},
                {"pole_limit_rad_s", *pole_limit},
                {"num", {l.K_d() * l.T_n_s(), l.K_d()}},
                {"den", {l.T_d_s(), 1.0}},
                {"phase_at_wc_deg", l.phase_rad(*wc) * 180 / M_PI},
                {"gain_at_wc", l.gain(*wc)}};
    if (!c->model.aircraft.empty() || !c->model.model_file.empty()) {
      const LoadedModel m = load_model(c->model);
      doc["name"] = m.name;
      studies::add_sign_keys(doc, m.input_sign);
      doc["total_delay_s"] = m.sys.delay_s() + o.delay_s;
      doc["compensated"] = metrics_json(l.pilot_view(m.sys, o.delay_s));
      doc["uncompensated"] = metrics_json(lti::DelayedSystem(m.sys, o.delay_s));
      doc["delay_free"] = metrics_json(lti::DelayedSystem(m.sys, 0.0));
    }
    emit(doc, c->json_out);
  });
}

// reckon design velocity
void register_velocity(CLI::App* design) {
  auto* cmd = design->add_subcommand("velocity", "McFarland velocity predictor (eq. 2.25)");
  auto c = std::make_shared<Common>();
  auto rate = std::make_shared<double>(30.0);
  auto tuning = std::make_shared<double>(2.5);
  add_common(cmd, *c, false);
  cmd->add_option("--rate", *rate, "update rate, Hz")->default_val(30.0);
  cmd->add_option("--tuning", *tuning, "tuning frequency, Hz")->default_val(2.5);
  cmd->callback([=] {
    cp::VelocityPredictorOptions o;
    o.delay_s = checked_delay(c->delay);
    o.rate_hz = *rate;
    o.tuning_hz = *tuning;
    const cp::VelocityPredictor v(o);
    const double wt = 2 * M_PI * *tuning;
    const auto p = v.response(wt);
    json doc = {{"delay_s", o.delay_s},
                {"rate_hz", *rate},
                {"tuning_hz", *tuning},
                {"b0", v.b()[0]},
                {"b1", v.b()[1]},
                {"b2", v.b()[2]},
                {"gain_at_tuning", std::abs(p)},
                {"phase_at_tuning_deg", std::arg(p) * 180 / M_PI},
                {"gain_at_nyquist", std::abs(v.response(M_PI * *rate))}};
    if (!c->model.aircraft.empty() || !c->model.model_file.empty()) {
      const LoadedModel m = load_model(c->model);
      doc["name"] = m.name;
      studies::add_sign_keys(doc, m.input_sign);
      doc["compensated"] = metrics_json(v.pilot_view(m.sys, o.delay_s));
      doc["uncompensated"] = metrics_json(lti::DelayedSystem(m.sys, o.delay_s));
    }
    emit(doc, c->json_out);
  });
}

// reckon design predictor
void register_predictor(CLI::App* design) {
  auto* cmd = design->add_subcommand("predictor", "full-state predictor phi, Gamma and the eq. 4.13 gains C phi, C Phi B K_G");
  auto c = std::make_shared<Common>();
  auto predict = std::make_shared<std::string>("theta");
  auto pmodel = std::make_shared<std::string>();
  auto rate = std::make_shared<double>(0.0);
  add_common(cmd, *c);
  cmd->add_option("--predict", *predict, "theta | q (predicted pitch rate, integrated)")->default_val("theta");
  cmd->add_option("--predictor-model", *pmodel, "build the predictor from this model (aircraft TOML or state-space JSON)");
  cmd->add_flag("--include-baseline", c->include_baseline, "predict over the model's own delay too");
  cmd->add_option("--rate", *rate, "also print the ZOH-discretised model at this rate, Hz");
  cmd->callback([=] {
    const LoadedModel m = load_model(c->model);
    const double add = checked_delay(c->delay);
    lti::StateSpace model = m.sys;
    if (!pmodel->empty()) model = cp::load_predictor_model(*pmodel, "--predictor-model").sys;
    cp::StatePredictorOptions o;
    o.delay_s = add + (c->include_baseline ? m.sys.delay_s() : 0.0);
    o.predict = cp::parse_predicted_state("--predict", *predict);
    const cp::StatePredictor p(model, o);
    json doc = predictor_json(p);
    doc["name"] = m.name;
    studies::add_sign_keys(doc, m.input_sign);
    doc["delay_s"] = add;
    doc["total_delay_s"] = m.sys.delay_s() + add;
    doc["compensated"] = metrics_json(p.pilot_view(m.sys, add));
    doc["uncompensated"] = metrics_json(lti::DelayedSystem(m.sys, add));
    doc["delay_free"] = metrics_json(lti::DelayedSystem(m.sys, 0.0));
    if (*rate > 0) {
      const auto d = lti::c2d_zoh(model, 1.0 / *rate);
      doc["discrete"] = {{"rate_hz", *rate}, {"Ad", lti::matrix_to_json(d.Ad)}, {"Bd", lti::matrix_to_json(d.Bd)}};
    }
    emit(doc, c->json_out);
  });
}

// reckon design kalman-predictor
void register_kalman_predictor(CLI::App* design) {
  auto* cmd = design->add_subcommand("kalman-predictor", "Section 5.5 predictors with turbulence states and a Kalman filter (eq. 5.1-5.11)");
  auto c = std::make_shared<Common>();
  auto measure = std::make_shared<std::string>("theta");
  add_common(cmd, *c);
  cmd->add_option("--measure", *measure, "alpha-q | alpha-q-theta | theta | alpha-q-theta-kalman")->default_val("theta");
  cmd->callback([=] {
    const LoadedModel m = load_model(c->model);
    if (!m.aircraft) throw InputError("--model", c->model.model_file, "the Kalman predictor needs an aircraft (TOML or --aircraft) for the gust input");
    cp::KalmanPredictorOptions o;
    o.variant = cp::parse_kalman_variant(*measure);
    o.delay_s = checked_delay(c->delay);
    const cp::Section55Predictor p = cp::make_section55_predictor(*m.aircraft, o);
    json doc = {{"name", m.name}, {"measure", cp::to_string(o.variant)}, {"delay_s", o.delay_s},
                {"total_delay_s", m.sys.delay_s() + o.delay_s}, {"measured_states", cp::measured_states(o.variant)}};
    studies::add_sign_keys(doc, m.input_sign);
    if (const auto* s = std::get_if<cp::StatePredictor>(&p)) {
      doc["predictor"] = predictor_json(*s);
    } else {
      const auto& op = std::get<cp::ObserverPredictor>(p);
      const cp::KalmanDesign k = cp::design_kalman(*m.aircraft, cp::section55_model(*m.aircraft, o.variant), o);
      doc["predictor"] = predictor_json(op.predictor());
      doc["kalman"] = {{"A", lti::matrix_to_json(k.augmented.A())}, {"B", lti::matrix_to_json(k.augmented.B())},
                       {"G", lti::matrix_to_json(k.G)},           {"C", lti::matrix_to_json(k.C)},
                       {"Q", lti::matrix_to_json(k.Q)},           {"R_rad2", lti::matrix_to_json(k.R)},
                       {"L", lti::matrix_to_json(k.L)},           {"P", lti::matrix_to_json(k.P)}};
      json st = json::array();
      for (const auto& sig : k.augmented.states) st.push_back(sig.name);
      doc["kalman"]["states"] = st;
    }
    const lti::DelayedSystem view = std::visit([&](const auto& x) { return x.pilot_view(m.sys, o.delay_s); }, p);
    doc["compensated"] = metrics_json(view);
    doc["uncompensated"] = metrics_json(lti::DelayedSystem(m.sys, o.delay_s));
    doc["delay_free"] = metrics_json(lti::DelayedSystem(m.sys, 0.0));
    emit(doc, c->json_out);
  });
}

// reckon design washout
void register_washout(CLI::App* design) {
  auto* cmd = design->add_subcommand("washout", "washout filter K_B s/(s+a) and its difference equation (eq. 4.16-4.17)");
  auto tau = std::make_shared<double>(1.0);
  auto rate = std::make_shared<double>(30.0);
  auto json_out = std::make_shared<bool>(false);
  cmd->add_option("--tau", *tau, "time constant 1/a, s")->default_val(1.0);
  cmd->add_option("--rate", *rate, "frame rate, Hz")->default_val(30.0);
  cmd->add_flag("--json", *json_out, "print one JSON document");
  cmd->callback([=] {
    const cp::Washout w(*tau);
    const double frame = cp::thesis_frame_s(*rate);
    emit({{"tau_s", *tau},
          {"a_rad_s", w.a_rad_s()},
          {"K_B", w.K_B()},
          {"rate_hz", *rate},
          {"frame_s", frame},
          {"A", w.discrete_pole(frame)},
          {"A_exact_period", w.discrete_pole(1.0 / *rate)},
          {"note", "A = exp(-frame/tau) with the frame 1/rate truncated to whole ms (thesis: .96754 at 30 Hz); "
                   "A_exact_period uses 1/rate"}},
         *json_out);
  });
}

// reckon design sensitivity
void register_sensitivity(CLI::App* design) {
  auto* cmd = design->add_subcommand(
      "sensitivity", "predictor robustness through Bandwidth and Neal-Smith: perturbed model (Section 3.3.3.1, Table D.4), wrong delay (Table D.5)");
  auto c = std::make_shared<Common>();
  auto o = std::make_shared<SensitivityOptions>();
  auto category = std::make_shared<std::string>("A");
  auto variant = std::make_shared<std::string>("original");
  add_common(cmd, *c);
  cmd->add_option("--literal-fraction", o->literal_fraction, "omega_sp, zeta_sp, T_theta2, K_theta perturbation")->default_val(0.5);
  cmd->add_option("--derivative-fraction", o->derivative_fraction, "Cm_alpha, Cm_q, Cm_delta_e perturbation")->default_val(0.2);
  cmd->add_option("--delay-fraction", o->delay_fraction, "compensated-delay error, (0, 1]")->default_val(0.33);
  cmd->add_option("--predict", o->predict, "theta | q (predicted pitch rate, integrated)")->default_val("theta");
  cmd->add_option("--category", *category, "A|B|C: Bandwidth level boundaries and the Neal-Smith bandwidth (Table 2.1)")->default_val("A");
  cmd->add_option("--variant", *variant, "Neal-Smith original | milstd")->default_val("original");
  cmd->callback([=] {
    const LoadedModel m = load_model(c->model);
    o->delay_s = checked_delay(c->delay);
    o->bandwidth.category = hq::parse_category(*category);
    o->neal_smith.category = o->bandwidth.category;
    o->neal_smith.variant = hq::parse_neal_smith_variant(*variant);
    const SensitivityStudy st = studies::run_sensitivity(m, *o);
    emit(studies::sensitivity_json(m, *o, st), c->json_out);
  });
}

}  // namespace

void register_design_commands(CLI::App& app) {
  auto* design = app.add_subcommand("design", "delay compensators: lead/lag, velocity predictor, state and Kalman predictors, washout");
  design->require_subcommand(1);
  register_lead_lag(design);
  register_velocity(design);
  register_predictor(design);
  register_kalman_predictor(design);
  register_washout(design);
  register_sensitivity(design);
}

}  // namespace reckon::cli
