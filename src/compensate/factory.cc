#include "compensate/factory.h"

#include <type_traits>

#include "airframe/aircraft_toml.h"
#include "common/error.h"
#include "compensate/discrete_stages.h"
#include "compensate/display_law.h"
#include "compensate/kalman_predictor.h"
#include "compensate/lead_lag.h"
#include "compensate/observer_predictor.h"
#include "compensate/series_block.h"
#include "compensate/spec_grammar.h"
#include "compensate/state_predictor.h"
#include "compensate/velocity_predictor.h"
#include "compensate/washout.h"
#include "lti/model_json.h"
#include "lti/transfer_function.h"

namespace reckon::compensate {

LoadedPredictorModel load_predictor_model(const std::filesystem::path& path, const std::string& field) {
  if (!std::filesystem::exists(path)) throw InputError(field, path.string(), "no such file");
  const std::string ext = path.extension().string();
  if (ext == ".toml") {
    airframe::Aircraft ac = airframe::load_aircraft_toml(path);
    return {ac.pilot_model(), ac};
  }
  if (ext == ".json") return {lti::load_state_space_json(path), std::nullopt};
  throw InputError(field, path.string(), "must be an aircraft .toml or a state-space .json");
}

namespace {

// A built compensator: its canonical text is the spec's (spec_grammar.h).
class Built : public Compensator {
 public:
  explicit Built(std::string text) : text_(std::move(text)) {}
  std::string spec() const override { return text_; }

 private:
  std::string text_;
};

double chosen_delay(const CompensatedDelay& d, double additional_s) { return d ? *d : additional_s; }

class NoCompensator final : public Built {
 public:
  NoCompensator() : Built("none") {}
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return lti::DelayedSystem(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double, double) const override { return make_pass_through_stage(); }
  double compensated_delay_s(double) const override { return 0.0; }
};

class LeadLagCompensator final : public Built {
 public:
  explicit LeadLagCompensator(const LeadLagSpec& s) : Built(to_text(s)), s_(s) {
    if (s_.delay_s) design(0.0);  // check now
  }
  // G_c in front of the plant here; the discrete stage filters the display.
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return design(add).pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override { return make_lead_lag_stage(design(add), dt); }
  double compensated_delay_s(double add) const override { return chosen_delay(s_.delay_s, add); }

 private:
  LeadLag design(double add) const {
    LeadLagOptions o;
    o.method = s_.method;
    o.omega_c_rad_s = s_.wc_rad_s;
    o.delay_s = compensated_delay_s(add);
    o.pole_limit_rad_s = s_.pole_limit_rad_s;
    o.K_d = s_.kd;
    return LeadLag(o);
  }
  LeadLagSpec s_;
};

class VelocityCompensator final : public Built {
 public:
  explicit VelocityCompensator(const VelocitySpec& s) : Built(to_text(s)), s_(s) {
    if (s_.delay_s) design(0.0);
  }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return design(add).pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double, double add) const override { return make_velocity_stage(design(add)); }
  double compensated_delay_s(double add) const override { return chosen_delay(s_.delay_s, add); }

 private:
  VelocityPredictor design(double add) const {
    VelocityPredictorOptions o;
    o.delay_s = compensated_delay_s(add);
    o.rate_hz = s_.rate_hz;
    o.tuning_hz = s_.tuning_hz;
    return VelocityPredictor(o);
  }
  VelocitySpec s_;
};

// The predictor's model and input nonlinearities, resolved from the spec
// and the context: model=FILE over SpecContext::predictor_model over the plant.
struct PredictorModel {
  lti::StateSpace model;
  std::optional<airframe::Aircraft> aircraft;  // the model's aircraft (gust, deadband)
  std::string shown;                          // model=... in the canonical text; empty: the plant
  InputModel input;
};

PredictorModel predictor_model(const ModelPredictorSpec& s, const SpecContext& ctx) {
  PredictorModel m{ctx.plant, ctx.aircraft, "", {}};
  if (ctx.predictor_model) {
    m.model = ctx.predictor_model->sys;
    if (ctx.predictor_model->aircraft) m.aircraft = ctx.predictor_model->aircraft;
    m.shown = "<" + ctx.predictor_model_label + ">";
  }
  if (!s.model.empty()) {
    std::filesystem::path p(s.model);
    if (p.is_relative() && !ctx.base_dir.empty()) p = ctx.base_dir / p;
    LoadedPredictorModel lm = load_predictor_model(p, "compensator.model");
    m.model = lm.sys;
    if (lm.aircraft) m.aircraft = lm.aircraft;
    m.shown = s.model;
  }
  if ((s.deadband || s.limits) && !m.aircraft)
    throw InputError("compensator.deadband", s.deadband ? "on" : "off", "deadband and limits need an aircraft (they come from its elevator)");
  if (m.aircraft) m.input = input_model_from_aircraft(*m.aircraft, s.deadband, s.limits);
  return m;
}

class PredictorCompensator final : public Built {
 public:
  PredictorCompensator(const PredictorSpec& s, PredictorModel m, std::string text) : Built(std::move(text)), s_(s), m_(std::move(m)) {
    if (s_.delay_s) design(0.0);
  }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return design(add).pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override { return make_state_stage(design(add), dt); }
  double compensated_delay_s(double add) const override { return chosen_delay(s_.delay_s, add); }

 private:
  StatePredictor design(double add) const {
    StatePredictorOptions o;
    o.delay_s = compensated_delay_s(add);
    o.predict = s_.predict;
    o.input = m_.input;
    return StatePredictor(m_.model, o);
  }
  PredictorSpec s_;
  PredictorModel m_;
};

class ObserverCompensator final : public Built {
 public:
  ObserverCompensator(const ObserverSpec& s, PredictorModel m, std::string text) : Built(std::move(text)), s_(s), m_(std::move(m)) {
    const lti::Matrix c = state_row(m_.model, to_string(s_.measure[0]), "compensator.measure");
    L_ = luenberger_gain(m_.model.A(), c, default_observer_poles(m_.model.A(), s_.speed));
    design(0.0);
  }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return design(add).pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override { return make_observer_stage(design(add), dt); }
  double compensated_delay_s(double add) const override { return chosen_delay(s_.delay_s, add); }

 private:
  ObserverPredictor design(double add) const {
    ObserverPredictorOptions o;
    o.delay_s = compensated_delay_s(add);
    o.measured = s_.measure;
    o.input = m_.input;
    return ObserverPredictor(m_.model, L_, o);
  }
  ObserverSpec s_;
  PredictorModel m_;
  lti::Matrix L_;
};

class KalmanCompensator final : public Built {
 public:
  KalmanCompensator(const KalmanSpec& s, PredictorModel m, std::string text) : Built(std::move(text)), s_(s), m_(std::move(m)) {
    if (!m_.aircraft) throw InputError("compensator", "kalman", "needs an aircraft (--aircraft or an aircraft TOML) for the gust input");
    // Section 5.5's own model unless another is given (the (alpha, q)
    // variant always uses its two-state model).
    model_ = m_.shown.empty() || s_.measure == KalmanVariant::alpha_q ? section55_model(*m_.aircraft, s_.measure) : m_.model;
    design(0.0);
  }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override {
    return std::visit([&](const auto& p) { return p.pilot_view(plant, add); }, design(add));
  }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override {
    const Section55Predictor p = design(add);
    if (const auto* s = std::get_if<StatePredictor>(&p)) return make_state_stage(*s, dt);
    return make_observer_stage(std::get<ObserverPredictor>(p), dt);
  }
  double compensated_delay_s(double add) const override { return chosen_delay(s_.delay_s, add); }

 private:
  Section55Predictor design(double add) const {
    KalmanPredictorOptions o;
    o.variant = s_.measure;
    o.delay_s = compensated_delay_s(add);
    o.Q = lti::Matrix::Identity(2, 2) * s_.q;
    for (int i = 0; i < 3; ++i) o.R_alpha_q_theta(i) = s_.r_deg2[static_cast<std::size_t>(i)];
    o.input = m_.input;
    return make_section55_predictor(*m_.aircraft, model_, o);
  }
  KalmanSpec s_;
  PredictorModel m_;
  lti::StateSpace model_;
};

// The display law (display_law.h) after a predictor, or alone.
class WashoutCompensator final : public Built {
 public:
  WashoutCompensator(std::unique_ptr<Compensator> inner, double tau_s, std::string text)
      : Built(std::move(text)), inner_(std::move(inner)), w_(tau_s) {}
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override {
    if (!inner_) return lti::DelayedSystem(plant, add);
    return washed_out_view(inner_->pilot_view(plant, add), plant, add, w_);
  }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override {
    return make_washout_stage(inner_ ? inner_->discretise(dt, add) : nullptr, w_, dt);
  }
  double compensated_delay_s(double add) const override { return inner_ ? inner_->compensated_delay_s(add) : 0.0; }

 private:
  std::unique_ptr<Compensator> inner_;
  Washout w_;
};

// tf:/ss: (series_block.h). The canonical text is the spec's: ss:FILE keeps
// the path as given.
class SeriesBlockCompensator final : public Built {
 public:
  SeriesBlockCompensator(const lti::StateSpace& block, const std::string& field, std::string text)
      : Built(std::move(text)), block_(block, field) {}
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return block_.pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double) const override { return make_series_block_stage(block_, dt); }
  double compensated_delay_s(double) const override { return 0.0; }

 private:
  SeriesBlock block_;
};

lti::StateSpace transfer_function_block(const TransferFunctionSpec& s) {
  lti::TransferFunction tf;
  tf.num = Eigen::Map<const Eigen::VectorXd>(s.num.data(), static_cast<Eigen::Index>(s.num.size()));
  tf.den = Eigen::Map<const Eigen::VectorXd>(s.den.data(), static_cast<Eigen::Index>(s.den.size()));
  return lti::to_state_space(tf);
}

struct Build {
  const SpecContext& ctx;
  std::unique_ptr<Compensator> operator()(const NoneSpec&) const { return std::make_unique<NoCompensator>(); }
  std::unique_ptr<Compensator> operator()(const LeadLagSpec& s) const { return std::make_unique<LeadLagCompensator>(s); }
  std::unique_ptr<Compensator> operator()(const VelocitySpec& s) const { return std::make_unique<VelocityCompensator>(s); }
  std::unique_ptr<Compensator> operator()(const PredictorSpec& s) const { return predictor<PredictorCompensator>(s); }
  std::unique_ptr<Compensator> operator()(const ObserverSpec& s) const { return predictor<ObserverCompensator>(s); }
  std::unique_ptr<Compensator> operator()(const KalmanSpec& s) const { return predictor<KalmanCompensator>(s); }
  std::unique_ptr<Compensator> operator()(const WashoutSpec& s) const {
    return std::make_unique<WashoutCompensator>(nullptr, s.tau_s, to_text(s));
  }
  std::unique_ptr<Compensator> operator()(const TransferFunctionSpec& s) const {
    return std::make_unique<SeriesBlockCompensator>(transfer_function_block(s), "compensator.num", to_text(s));
  }
  std::unique_ptr<Compensator> operator()(const StateSpaceBlockSpec& s) const {
    std::filesystem::path p(s.file);
    if (p.is_relative() && !ctx.base_dir.empty()) p = ctx.base_dir / p;
    if (!std::filesystem::exists(p)) throw InputError("compensator.file", p.string(), "no such file");
    return std::make_unique<SeriesBlockCompensator>(lti::load_state_space_json(p), "compensator.file", to_text(s));
  }

  // A predictor, then the display washout when the spec has one. The
  // canonical text shows the model as resolved (a file or <label>).
  template <class C, class Spec>
  std::unique_ptr<Compensator> predictor(const Spec& s) const {
    PredictorModel m = predictor_model(s, ctx);
    Spec shown = s;
    shown.model = m.shown;
    Spec bare = shown;
    bare.washout_tau_s.reset();
    auto c = std::make_unique<C>(s, std::move(m), to_text(bare));
    if (!s.washout_tau_s) return c;
    return std::make_unique<WashoutCompensator>(std::move(c), *s.washout_tau_s, to_text(shown));
  }
};

}  // namespace

std::unique_ptr<Compensator> make_compensator(const CompensatorSpec& spec, const SpecContext& context) {
  validate(spec);
  return std::visit(Build{context}, spec);
}

}  // namespace reckon::compensate
