#include "compensate/spec.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "airframe/aircraft_toml.h"
#include "common/error.h"
#include "compensate/kalman_predictor.h"
#include "compensate/lead_lag.h"
#include "compensate/observer_predictor.h"
#include "compensate/state_predictor.h"
#include "compensate/velocity_predictor.h"
#include "compensate/washout.h"
#include "lti/connect.h"
#include "lti/model_json.h"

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

// ---------------------------------------------------------------- parsing

using Keys = std::map<std::string, std::string>;

std::string fmt(double v) { return format_number(v); }

double number(const std::string& key, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(v))
    throw InputError("compensator." + key, text, "must be a finite number");
  return v;
}

bool on_off(const std::string& key, const std::string& text) {
  if (text == "on" || text == "true" || text == "1") return true;
  if (text == "off" || text == "false" || text == "0") return false;
  throw InputError("compensator." + key, text, "must be on or off");
}

std::optional<double> delay_key(const Keys& k) {
  auto it = k.find("delay");
  if (it == k.end() || it->second == "auto") return std::nullopt;
  const double d = number("delay", it->second);
  if (d < 0) throw InputError("compensator.delay", it->second, "must be >= 0 seconds (or auto)");
  return d;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

struct Stage {
  std::string kind;
  Keys keys;
};

Stage parse_stage(const std::string& text, const std::set<std::string>& allowed_kinds) {
  Stage st;
  const auto colon = text.find(':');
  st.kind = text.substr(0, colon);
  if (!allowed_kinds.count(st.kind)) {
    std::string known;
    for (const auto& k : allowed_kinds) known += (known.empty() ? "" : ", ") + k;
    throw InputError("compensator", text, "unknown compensator kind '" + st.kind + "'; known: " + known);
  }
  if (colon == std::string::npos) return st;
  for (const std::string& item : split(text.substr(colon + 1), ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw InputError("compensator", text, "'" + item + "' is not KEY=VALUE");
    const std::string key = item.substr(0, eq);
    if (st.keys.count(key)) throw InputError("compensator." + key, item.substr(eq + 1), "given twice");
    st.keys[key] = item.substr(eq + 1);
  }
  return st;
}

void allow_keys(const Stage& st, const std::set<std::string>& allowed) {
  for (const auto& [k, v] : st.keys)
    if (!allowed.count(k)) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      throw InputError("compensator." + k, v, "unknown key for " + st.kind + "; known: " + known);
    }
}

std::string delay_text(const std::optional<double>& d) { return d ? fmt(*d) : "auto"; }

// ---------------------------------------------------------------- discrete faces

// The StationFrame field each named state is read from, resolved once at
// construction (comparing the names every frame was about 15 % of the
// observer stage's instructions).
using FrameField = double StationFrame::*;
std::vector<FrameField> station_fields(const std::vector<std::string>& names) {
  std::vector<FrameField> fields;
  for (const auto& n : names) {
    if (n == "alpha")
      fields.push_back(&StationFrame::alpha_delayed_rad);
    else if (n == "q")
      fields.push_back(&StationFrame::q_delayed_rad_s);
    else if (n == "theta")
      fields.push_back(&StationFrame::theta_delayed_rad);
    else
      throw InputError("compensator model state", n, "the station receives only alpha, q and theta; use observer or kalman");
  }
  return fields;
}

class PassThrough : public DiscreteCompensator {
 public:
  double step(const StationFrame& f) override { return f.theta_delayed_rad; }
  void reset() override {}
};

class DiscreteLeadLagStage : public DiscreteCompensator {
 public:
  DiscreteLeadLagStage(const LeadLag& d, double dt) : f_(d, dt) {}
  double step(const StationFrame& f) override { return f_.step(f.theta_delayed_rad); }
  void reset() override { f_.reset(0.0); }

 private:
  DiscreteLeadLag f_;
};

class DiscreteVelocityStage : public DiscreteCompensator {
 public:
  explicit DiscreteVelocityStage(const VelocityPredictor& p) : f_(p) {}
  double step(const StationFrame& f) override { return f_.step(f.theta_delayed_rad, f.q_delayed_rad_s); }
  void reset() override { f_.reset(0.0); }

 private:
  DiscreteVelocityPredictor f_;
};

class DiscreteStateStage : public DiscreteCompensator {
 public:
  DiscreteStateStage(const StatePredictor& p, double dt) : f_(p, dt), x_(lti::Vector::Zero(p.model().n_states())) {
    std::vector<std::string> names;
    for (const auto& s : p.model().states) names.push_back(s.name);
    fields_ = station_fields(names);
  }
  double step(const StationFrame& f) override {
    // A stale frame: predict from the last good state (x_ keeps it).
    if (f.fresh)
      for (std::size_t i = 0; i < fields_.size(); ++i) x_(static_cast<Eigen::Index>(i)) = f.*fields_[i];
    return f_.step(x_, f.stick);
  }
  void reset() override {
    f_.reset(0.0);
    x_.setZero();
  }
  bool horizon_adjustable() const override { return true; }
  void allow_horizon_changes(double max_horizon_s) override { f_.allow_horizon_changes(max_horizon_s); }
  void set_horizon_s(double tau_s) override { f_.set_horizon_s(tau_s); }

 private:
  DiscreteStatePredictor f_;
  std::vector<FrameField> fields_;
  lti::Vector x_;
};

class DiscreteObserverStage : public DiscreteCompensator {
 public:
  DiscreteObserverStage(const ObserverPredictor& p, double dt)
      : f_(p, dt),
        fields_(station_fields(p.options().measured)),
        y_(lti::Vector::Zero(static_cast<Eigen::Index>(fields_.size()))) {}
  double step(const StationFrame& f) override {
    if (f.fresh)
      for (std::size_t i = 0; i < fields_.size(); ++i) y_(static_cast<Eigen::Index>(i)) = f.*fields_[i];
    return f_.step(y_, f.stick, f.fresh);
  }
  void reset() override { f_.reset(0.0); }
  bool horizon_adjustable() const override { return true; }
  void allow_horizon_changes(double max_horizon_s) override { f_.allow_horizon_changes(max_horizon_s); }
  void set_horizon_s(double tau_s) override { f_.set_horizon_s(tau_s); }

 private:
  DiscreteObserverPredictor f_;
  std::vector<FrameField> fields_;
  lti::Vector y_;
};

class DiscreteWashoutStage : public DiscreteCompensator {
 public:
  DiscreteWashoutStage(std::unique_ptr<DiscreteCompensator> inner, const Washout& w, double dt) : inner_(std::move(inner)), w_(w, dt) {}
  double step(const StationFrame& f) override {
    const double pred = inner_ ? inner_->step(f) : f.theta_delayed_rad;
    return f.theta_delayed_rad + w_.step(pred - f.theta_delayed_rad);  // eq. 4.15-4.17
  }
  void reset() override {
    if (inner_) inner_->reset();
    w_.reset(0.0);
  }
  bool horizon_adjustable() const override { return inner_ && inner_->horizon_adjustable(); }
  void allow_horizon_changes(double max_horizon_s) override {
    if (!inner_) DiscreteCompensator::allow_horizon_changes(max_horizon_s);
    inner_->allow_horizon_changes(max_horizon_s);
  }
  void set_horizon_s(double tau_s) override {
    if (!inner_) DiscreteCompensator::set_horizon_s(tau_s);
    inner_->set_horizon_s(tau_s);
  }

 private:
  std::unique_ptr<DiscreteCompensator> inner_;
  DiscreteWashout w_;
};

// ---------------------------------------------------------------- compensators

class NoCompensator : public Compensator {
 public:
  std::string spec() const override { return "none"; }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return lti::DelayedSystem(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double, double) const override { return std::make_unique<PassThrough>(); }
  double compensated_delay_s(double) const override { return 0.0; }
};

class LeadLagCompensator : public Compensator {
 public:
  LeadLagCompensator(LeadLagOptions o, std::optional<double> delay) : o_(o), delay_(delay) {
    if (delay_) design(0.0);  // check now
  }
  std::string spec() const override {
    std::string s = "leadlag:method=" + to_string(o_.method) + ",wc=" + fmt(o_.omega_c_rad_s) + ",delay=" + delay_text(delay_) +
                    ",pole_limit=" + fmt(o_.pole_limit_rad_s);
    if (o_.K_d) s += ",kd=" + fmt(*o_.K_d);
    return s;
  }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return design(add).pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override {
    return std::make_unique<DiscreteLeadLagStage>(design(add), dt);
  }
  double compensated_delay_s(double add) const override { return delay_ ? *delay_ : add; }

 private:
  LeadLag design(double add) const {
    LeadLagOptions o = o_;
    o.delay_s = compensated_delay_s(add);
    return LeadLag(o);
  }
  LeadLagOptions o_;
  std::optional<double> delay_;
};

class VelocityCompensator : public Compensator {
 public:
  VelocityCompensator(VelocityPredictorOptions o, std::optional<double> delay) : o_(o), delay_(delay) {
    if (delay_) design(0.0);
  }
  std::string spec() const override {
    return "velocity:delay=" + delay_text(delay_) + ",rate=" + fmt(o_.rate_hz) + ",tuning=" + fmt(o_.tuning_hz);
  }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return design(add).pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double, double add) const override {
    return std::make_unique<DiscreteVelocityStage>(design(add));
  }
  double compensated_delay_s(double add) const override { return delay_ ? *delay_ : add; }

 private:
  VelocityPredictor design(double add) const {
    VelocityPredictorOptions o = o_;
    o.delay_s = compensated_delay_s(add);
    return VelocityPredictor(o);
  }
  VelocityPredictorOptions o_;
  std::optional<double> delay_;
};

// Settings shared by predictor, observer and kalman.
struct ModelSettings {
  std::optional<double> delay;
  lti::StateSpace model;                      // predictor's model
  std::optional<airframe::Aircraft> aircraft;  // the model's aircraft (gust, deadband)
  std::string model_file;                     // for spec()
  bool deadband = false, limits = false;
  InputModel input;
};

std::string model_keys(const ModelSettings& m) {
  std::string s = "delay=" + delay_text(m.delay);
  if (!m.model_file.empty()) s += ",model=" + m.model_file;
  s += std::string(",deadband=") + (m.deadband ? "on" : "off") + ",limits=" + (m.limits ? "on" : "off");
  return s;
}

class PredictorCompensator : public Compensator {
 public:
  PredictorCompensator(ModelSettings m, std::string predict) : m_(std::move(m)), predict_(std::move(predict)) {
    if (m_.delay) design(0.0);
  }
  std::string spec() const override { return "predictor:" + model_keys(m_) + ",predict=" + predict_; }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return design(add).pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override {
    return std::make_unique<DiscreteStateStage>(design(add), dt);
  }
  double compensated_delay_s(double add) const override { return m_.delay ? *m_.delay : add; }

 private:
  StatePredictor design(double add) const {
    StatePredictorOptions o;
    o.delay_s = compensated_delay_s(add);
    o.predict = predict_;
    o.input = m_.input;
    return StatePredictor(m_.model, o);
  }
  ModelSettings m_;
  std::string predict_;
};

class ObserverCompensator : public Compensator {
 public:
  ObserverCompensator(ModelSettings m, std::vector<std::string> measured, double speed)
      : m_(std::move(m)), measured_(std::move(measured)), speed_(speed) {
    if (measured_.size() != 1) throw InputError("compensator.measure", std::to_string(measured_.size()) + " states", "a Luenberger observer takes one measured state (use kalman for several)");
    const lti::Matrix c = state_row(m_.model, measured_[0], "compensator.measure");
    L_ = luenberger_gain(m_.model.A(), c, default_observer_poles(m_.model.A(), speed_));
    design(0.0);
  }
  std::string spec() const override {
    return "observer:" + model_keys(m_) + ",measure=" + measured_[0] + ",speed=" + fmt(speed_);
  }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override { return design(add).pilot_view(plant, add); }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override {
    return std::make_unique<DiscreteObserverStage>(design(add), dt);
  }
  double compensated_delay_s(double add) const override { return m_.delay ? *m_.delay : add; }

 private:
  ObserverPredictor design(double add) const {
    ObserverPredictorOptions o;
    o.delay_s = compensated_delay_s(add);
    o.measured = measured_;
    o.input = m_.input;
    return ObserverPredictor(m_.model, L_, o);
  }
  ModelSettings m_;
  std::vector<std::string> measured_;
  double speed_;
  lti::Matrix L_;
};

class KalmanCompensator : public Compensator {
 public:
  KalmanCompensator(ModelSettings m, KalmanPredictorOptions o) : m_(std::move(m)), o_(std::move(o)) {
    if (!m_.aircraft) throw InputError("compensator", "kalman", "needs an aircraft (--aircraft or an aircraft TOML) for the gust input");
    model_ = m_.model_file.empty() || o_.variant == KalmanVariant::alpha_q ? section55_model(*m_.aircraft, o_.variant) : m_.model;
    design(0.0);
  }
  std::string spec() const override {
    return "kalman:measure=" + to_string(o_.variant) + "," + model_keys(m_) + ",q=" + fmt(o_.Q(0, 0)) + ",r=" + fmt(o_.R_alpha_q_theta(0)) +
           "/" + fmt(o_.R_alpha_q_theta(1)) + "/" + fmt(o_.R_alpha_q_theta(2));
  }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override {
    return std::visit([&](const auto& p) { return p.pilot_view(plant, add); }, design(add));
  }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override {
    const Section55Predictor p = design(add);
    if (const auto* s = std::get_if<StatePredictor>(&p)) return std::make_unique<DiscreteStateStage>(*s, dt);
    return std::make_unique<DiscreteObserverStage>(std::get<ObserverPredictor>(p), dt);
  }
  double compensated_delay_s(double add) const override { return m_.delay ? *m_.delay : add; }

 private:
  Section55Predictor design(double add) const {
    KalmanPredictorOptions o = o_;
    o.delay_s = compensated_delay_s(add);
    o.input = m_.input;
    return make_section55_predictor(*m_.aircraft, model_, o);
  }
  ModelSettings m_;
  KalmanPredictorOptions o_;
  lti::StateSpace model_;
};

class WashoutCompensator : public Compensator {
 public:
  WashoutCompensator(std::unique_ptr<Compensator> inner, double tau) : inner_(std::move(inner)), w_(tau) {}
  std::string spec() const override {
    return inner_ ? inner_->spec() + "+washout:tau=" + fmt(w_.tau_s()) : "washout:tau=" + fmt(w_.tau_s());
  }
  // theta_seen = theta_D + W (theta_pred - theta_D) = (1 - W) theta_D + W theta_pred.
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double add) const override {
    if (!inner_) return lti::DelayedSystem(plant, add);
    std::vector<lti::DelayedTerm> terms;
    const lti::DelayedSystem inner = inner_->pilot_view(plant, add);
    for (const auto& t : inner.terms()) terms.push_back({lti::series(t.sys, w_.state_space()), t.delay_s});
    terms.push_back({lti::series(plant, w_.complement_state_space()), add});
    return lti::DelayedSystem(std::move(terms));
  }
  std::unique_ptr<DiscreteCompensator> discretise(double dt, double add) const override {
    return std::make_unique<DiscreteWashoutStage>(inner_ ? inner_->discretise(dt, add) : nullptr, w_, dt);
  }
  double compensated_delay_s(double add) const override { return inner_ ? inner_->compensated_delay_s(add) : 0.0; }

 private:
  std::unique_ptr<Compensator> inner_;
  Washout w_;
};

// ---------------------------------------------------------------- builders

ModelSettings model_settings(const Stage& st, const SpecContext& ctx) {
  ModelSettings m;
  m.delay = delay_key(st.keys);
  m.model = ctx.plant;
  m.aircraft = ctx.aircraft;
  if (ctx.predictor_model) {
    m.model = ctx.predictor_model->sys;
    if (ctx.predictor_model->aircraft) m.aircraft = ctx.predictor_model->aircraft;
    m.model_file = "<" + ctx.predictor_model_label + ">";
  }
  if (auto it = st.keys.find("model"); it != st.keys.end()) {
    std::filesystem::path p(it->second);
    if (p.is_relative() && !ctx.base_dir.empty()) p = ctx.base_dir / p;
    LoadedPredictorModel lm = load_predictor_model(p, "compensator.model");
    m.model = lm.sys;
    if (lm.aircraft) m.aircraft = lm.aircraft;
    m.model_file = it->second;
  }
  if (auto it = st.keys.find("deadband"); it != st.keys.end()) m.deadband = on_off("deadband", it->second);
  if (auto it = st.keys.find("limits"); it != st.keys.end()) m.limits = on_off("limits", it->second);
  if ((m.deadband || m.limits) && !m.aircraft)
    throw InputError("compensator.deadband", m.deadband ? "on" : "off", "deadband and limits need an aircraft (they come from its elevator)");
  if (m.aircraft) m.input = input_model_from_aircraft(*m.aircraft, m.deadband, m.limits);
  return m;
}

std::unique_ptr<Compensator> build_stage(const Stage& st, const SpecContext& ctx, std::optional<double>& washout_tau) {
  const std::set<std::string> model_common = {"delay", "model", "deadband", "limits", "washout"};
  auto with = [&](std::set<std::string> extra) {
    extra.insert(model_common.begin(), model_common.end());
    return extra;
  };
  if (st.kind == "none") {
    allow_keys(st, {});
    return std::make_unique<NoCompensator>();
  }
  if (st.kind == "leadlag") {
    allow_keys(st, {"method", "wc", "delay", "pole_limit", "kd"});
    LeadLagOptions o;
    if (auto it = st.keys.find("method"); it != st.keys.end()) {
      if (it->second == "crane") o.method = LeadLagMethod::crane;
      else if (it->second == "franklin-powell" || it->second == "fp") o.method = LeadLagMethod::franklin_powell;
      else throw InputError("compensator.method", it->second, "must be crane or franklin-powell (fp)");
    }
    if (auto it = st.keys.find("wc"); it != st.keys.end()) o.omega_c_rad_s = number("wc", it->second);
    if (auto it = st.keys.find("pole_limit"); it != st.keys.end()) o.pole_limit_rad_s = number("pole_limit", it->second);
    if (auto it = st.keys.find("kd"); it != st.keys.end()) o.K_d = number("kd", it->second);
    return std::make_unique<LeadLagCompensator>(o, delay_key(st.keys));
  }
  if (st.kind == "velocity") {
    allow_keys(st, {"delay", "rate", "tuning"});
    VelocityPredictorOptions o;
    if (auto it = st.keys.find("rate"); it != st.keys.end()) o.rate_hz = number("rate", it->second);
    if (auto it = st.keys.find("tuning"); it != st.keys.end()) o.tuning_hz = number("tuning", it->second);
    return std::make_unique<VelocityCompensator>(o, delay_key(st.keys));
  }
  if (auto it = st.keys.find("washout"); it != st.keys.end()) washout_tau = number("washout", it->second);
  if (st.kind == "predictor") {
    allow_keys(st, with({"predict"}));
    const auto it = st.keys.find("predict");
    return std::make_unique<PredictorCompensator>(model_settings(st, ctx), it == st.keys.end() ? "theta" : it->second);
  }
  if (st.kind == "observer") {
    allow_keys(st, with({"measure", "speed"}));
    const auto im = st.keys.find("measure");
    const auto is = st.keys.find("speed");
    return std::make_unique<ObserverCompensator>(model_settings(st, ctx), split(im == st.keys.end() ? "theta" : im->second, '/'),
                                                 is == st.keys.end() ? 4.0 : number("speed", is->second));
  }
  if (st.kind == "kalman") {
    allow_keys(st, with({"measure", "q", "r"}));
    KalmanPredictorOptions o;
    o.variant = KalmanVariant::theta_kalman;
    if (auto it = st.keys.find("measure"); it != st.keys.end()) o.variant = parse_kalman_variant(it->second);
    if (auto it = st.keys.find("q"); it != st.keys.end()) {
      const double q = number("q", it->second);
      if (q <= 0) throw InputError("compensator.q", it->second, "must be > 0");
      o.Q = lti::Matrix::Identity(2, 2) * q;
    }
    if (auto it = st.keys.find("r"); it != st.keys.end()) {
      const auto parts = split(it->second, '/');
      if (parts.size() != 3) throw InputError("compensator.r", it->second, "must be three values R_alpha/R_q/R_theta (deg^2)");
      for (int i = 0; i < 3; ++i) o.R_alpha_q_theta(i) = number("r", parts[static_cast<std::size_t>(i)]);
    }
    return std::make_unique<KalmanCompensator>(model_settings(st, ctx), o);
  }
  // washout alone
  allow_keys(st, {"tau"});
  const auto it = st.keys.find("tau");
  washout_tau = it == st.keys.end() ? 1.0 : number("tau", it->second);
  return nullptr;
}

}  // namespace

std::unique_ptr<Compensator> parse_compensator_spec(const std::string& text, const SpecContext& ctx) {
  if (text.empty()) throw InputError("compensator", "\"\"", "empty spec; e.g. predictor:delay=0.2 or none");
  const auto parts = split(text, '+');
  if (parts.size() > 2) throw InputError("compensator", text, "at most one '+washout:tau=S' may follow the compensator");
  std::optional<double> tau;
  const std::set<std::string> kinds = {"none", "leadlag", "velocity", "predictor", "observer", "kalman", "washout"};
  std::unique_ptr<Compensator> c = build_stage(parse_stage(parts[0], kinds), ctx, tau);
  if (parts.size() == 2) {
    if (tau) throw InputError("compensator", text, "washout given twice");
    const Stage w = parse_stage(parts[1], {"washout"});
    allow_keys(w, {"tau"});
    const auto it = w.keys.find("tau");
    tau = it == w.keys.end() ? 1.0 : number("tau", it->second);
  }
  if (tau) {
    if (c && !dynamic_cast<PredictorCompensator*>(c.get()) && !dynamic_cast<ObserverCompensator*>(c.get()) &&
        !dynamic_cast<KalmanCompensator*>(c.get()))
      throw InputError("compensator", text, "a washout follows a predictor (predictor, observer or kalman)");
    if (!(*tau > 0)) throw InputError("compensator.washout", fmt(*tau), "must be > 0 seconds");
    return std::make_unique<WashoutCompensator>(std::move(c), *tau);
  }
  return c;
}

}  // namespace reckon::compensate
