#include "compensate/spec_grammar.h"

#include <map>
#include <set>
#include <sstream>
#include <type_traits>

#include "common/error.h"
#include "common/limits.h"
#include "common/number.h"

namespace reckon::compensate {

namespace {

using Keys = std::map<std::string, std::string>;

struct Stage {
  std::string kind;
  Keys keys;
};

std::string fmt(double v) { return format_number(v); }

std::string field(const std::string& key) { return "compensator." + key; }

double number(const std::string& key, const std::string& text) {
  const std::optional<double> v = to_finite_number(text);
  if (!v) throw InputError(field(key), text, "must be a finite number");
  return *v;
}

// A number with its documented range (common/limits.h), named by the key:
// a 1e308 horizon or a 1e-300 s washout is refused here, before any matrix
// exponential of it is attempted.
double number(const std::string& key, const std::string& text, const Range& range) {
  const double v = number(key, text);
  const std::string why = range_violation(v, range);
  if (!why.empty()) throw InputError(field(key), text, why);
  return v;
}

constexpr Range kWashoutTau{1e-3, 1e4, false, "s", "a washout time constant"};

bool on_off(const std::string& key, const std::string& text) {
  if (text == "on" || text == "true" || text == "1") return true;
  if (text == "off" || text == "false" || text == "0") return false;
  throw InputError(field(key), text, "must be on or off");
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

std::string join(const std::set<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

const std::set<std::string> kStageKinds = {"none", "leadlag", "velocity", "predictor", "observer", "kalman", "washout"};

Stage parse_stage(const std::string& text, const std::set<std::string>& allowed_kinds) {
  Stage st;
  const auto colon = text.find(':');
  st.kind = text.substr(0, colon);
  if (!allowed_kinds.count(st.kind)) {
    std::set<std::string> known = allowed_kinds;
    if (allowed_kinds == kStageKinds) known.insert({"tf", "ss"});
    throw InputError("compensator", text, "unknown compensator kind '" + st.kind + "'; known: " + join(known));
  }
  if (colon == std::string::npos) return st;
  for (const std::string& item : split(text.substr(colon + 1), ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw InputError("compensator", text, "'" + item + "' is not KEY=VALUE");
    const std::string key = item.substr(0, eq);
    if (st.keys.count(key)) throw InputError(field(key), item.substr(eq + 1), "given twice");
    st.keys[key] = item.substr(eq + 1);
  }
  return st;
}

void allow_keys(const Stage& st, const std::set<std::string>& allowed) {
  for (const auto& [k, v] : st.keys)
    if (!allowed.count(k)) throw InputError(field(k), v, "unknown key for " + st.kind + "; known: " + join(allowed));
}

const std::string* find(const Stage& st, const std::string& key) {
  const auto it = st.keys.find(key);
  return it == st.keys.end() ? nullptr : &it->second;
}

CompensatedDelay delay_key(const Stage& st) {
  const std::string* d = find(st, "delay");
  if (!d || *d == "auto") return std::nullopt;
  return number("delay", *d, limits::delay_s);
}

// The keys predictor, observer and kalman share.
void model_keys(const Stage& st, ModelPredictorSpec& m) {
  m.delay_s = delay_key(st);
  if (const auto* v = find(st, "model")) m.model = *v;
  if (const auto* v = find(st, "deadband")) m.deadband = on_off("deadband", *v);
  if (const auto* v = find(st, "limits")) m.limits = on_off("limits", *v);
  if (const auto* v = find(st, "washout")) m.washout_tau_s = number("washout", *v, kWashoutTau);
}

std::set<std::string> with_model_keys(std::set<std::string> extra) {
  extra.insert({"delay", "model", "deadband", "limits", "washout"});
  return extra;
}

double washout_tau(const Stage& st) {
  allow_keys(st, {"tau"});
  const std::string* t = find(st, "tau");
  return t ? number("washout", *t, kWashoutTau) : 1.0;
}

CompensatorSpec stage_spec(const Stage& st) {
  if (st.kind == "none") {
    allow_keys(st, {});
    return NoneSpec{};
  }
  if (st.kind == "leadlag") {
    allow_keys(st, {"method", "wc", "delay", "pole_limit", "kd"});
    LeadLagSpec s;
    if (const auto* v = find(st, "method")) s.method = parse_lead_lag_method(field("method"), *v);
    if (const auto* v = find(st, "wc")) s.wc_rad_s = number("wc", *v, limits::frequency_rad_s);
    if (const auto* v = find(st, "pole_limit")) s.pole_limit_rad_s = number("pole_limit", *v, limits::frequency_rad_s);
    if (const auto* v = find(st, "kd")) s.kd = number("kd", *v);
    s.delay_s = delay_key(st);
    return s;
  }
  if (st.kind == "velocity") {
    allow_keys(st, {"delay", "rate", "tuning"});
    VelocitySpec s;
    if (const auto* v = find(st, "rate")) s.rate_hz = number("rate", *v, limits::rate_hz);
    if (const auto* v = find(st, "tuning")) s.tuning_hz = number("tuning", *v, limits::rate_hz);
    s.delay_s = delay_key(st);
    return s;
  }
  if (st.kind == "predictor") {
    allow_keys(st, with_model_keys({"predict"}));
    PredictorSpec s;
    model_keys(st, s);
    if (const auto* v = find(st, "predict")) s.predict = parse_predicted_state(field("predict"), *v);
    return s;
  }
  if (st.kind == "observer") {
    allow_keys(st, with_model_keys({"measure", "speed"}));
    ObserverSpec s;
    model_keys(st, s);
    if (const auto* v = find(st, "measure")) {
      s.measure.clear();
      for (const std::string& name : split(*v, '/')) s.measure.push_back(parse_station_state(field("measure"), name));
    }
    if (const auto* v = find(st, "speed")) s.speed = number("speed", *v);
    return s;
  }
  if (st.kind == "kalman") {
    allow_keys(st, with_model_keys({"measure", "q", "r"}));
    KalmanSpec s;
    model_keys(st, s);
    if (const auto* v = find(st, "measure")) s.measure = parse_kalman_variant(field("measure"), *v);
    if (const auto* v = find(st, "q")) s.q = number("q", *v);
    if (const auto* v = find(st, "r")) {
      const auto parts = split(*v, '/');
      if (parts.size() != 3) throw InputError(field("r"), *v, "must be three values R_alpha/R_q/R_theta (deg^2)");
      for (std::size_t i = 0; i < 3; ++i) s.r_deg2[i] = number("r", parts[i]);
    }
    return s;
  }
  return WashoutSpec{washout_tau(st)};  // parse_stage allowed nothing else
}

// tf:num=B0,B1,..;den=A0,A1,..
TransferFunctionSpec tf_spec(const std::string& text) {
  const std::string usage = "expected tf:num=B0,B1,..;den=A0,A1,.. (descending powers of s)";
  TransferFunctionSpec s;
  bool have_num = false, have_den = false;
  for (const std::string& item : split(text.substr(3), ';')) {
    const auto eq = item.find('=');
    const std::string key = eq == std::string::npos ? item : item.substr(0, eq);
    if (eq == std::string::npos || (key != "num" && key != "den")) throw InputError("compensator", text, usage);
    bool& have = key == "num" ? have_num : have_den;
    if (have) throw InputError(field(key), item.substr(eq + 1), "given twice");
    have = true;
    (key == "num" ? s.num : s.den) = parse_number_list(field(key), item.substr(eq + 1));
  }
  if (!have_num || !have_den) throw InputError("compensator", text, usage);
  return s;
}

}  // namespace

CompensatorSpec parse_spec(const std::string& text) {
  if (text.empty()) throw InputError("compensator", "\"\"", "empty spec; e.g. predictor:delay=0.2 or none");
  CompensatorSpec spec;
  if (text.rfind("ss:", 0) == 0) {
    spec = StateSpaceBlockSpec{text.substr(3)};
  } else if (text.rfind("tf:", 0) == 0) {
    spec = tf_spec(text);
  } else {
    const auto parts = split(text, '+');
    if (parts.size() > 2) throw InputError("compensator", text, "at most one '+washout:tau=S' may follow the compensator");
    spec = stage_spec(parse_stage(parts[0], kStageKinds));
    if (parts.size() == 2) {
      const double tau = washout_tau(parse_stage(parts[1], {"washout"}));
      if (std::holds_alternative<WashoutSpec>(spec)) throw InputError("compensator", text, "washout given twice");
      auto* m = std::visit([](auto& s) -> ModelPredictorSpec* {
        if constexpr (std::is_base_of_v<ModelPredictorSpec, std::decay_t<decltype(s)>>) return &s;
        return nullptr;
      }, spec);
      if (!m) throw InputError("compensator", text, "a washout follows a predictor (predictor, observer or kalman)");
      if (m->washout_tau_s) throw InputError("compensator", text, "washout given twice");
      m->washout_tau_s = tau;
    }
  }
  validate(spec);
  return spec;
}

namespace {

std::string delay_text(const CompensatedDelay& d) { return d ? fmt(*d) : "auto"; }

std::string model_text(const ModelPredictorSpec& m) {
  std::string s = "delay=" + delay_text(m.delay_s);
  if (!m.model.empty()) s += ",model=" + m.model;
  s += std::string(",deadband=") + (m.deadband ? "on" : "off") + ",limits=" + (m.limits ? "on" : "off");
  return s;
}

std::string washout_suffix(const ModelPredictorSpec& m) { return m.washout_tau_s ? "+washout:tau=" + fmt(*m.washout_tau_s) : ""; }

std::string list_text(const std::vector<double>& c) {
  std::string s;
  for (double v : c) s += (s.empty() ? "" : ",") + fmt(v);
  return s;
}

struct TextOf {
  std::string operator()(const NoneSpec&) const { return "none"; }
  std::string operator()(const LeadLagSpec& s) const {
    std::string t = "leadlag:method=" + to_string(s.method) + ",wc=" + fmt(s.wc_rad_s) + ",delay=" + delay_text(s.delay_s) +
                    ",pole_limit=" + fmt(s.pole_limit_rad_s);
    if (s.kd) t += ",kd=" + fmt(*s.kd);
    return t;
  }
  std::string operator()(const VelocitySpec& s) const {
    return "velocity:delay=" + delay_text(s.delay_s) + ",rate=" + fmt(s.rate_hz) + ",tuning=" + fmt(s.tuning_hz);
  }
  std::string operator()(const PredictorSpec& s) const {
    return "predictor:" + model_text(s) + ",predict=" + to_string(s.predict) + washout_suffix(s);
  }
  std::string operator()(const ObserverSpec& s) const {
    return "observer:" + model_text(s) + ",measure=" + to_string(s.measure) + ",speed=" + fmt(s.speed) + washout_suffix(s);
  }
  std::string operator()(const KalmanSpec& s) const {
    return "kalman:measure=" + to_string(s.measure) + "," + model_text(s) + ",q=" + fmt(s.q) + ",r=" + fmt(s.r_deg2[0]) + "/" +
           fmt(s.r_deg2[1]) + "/" + fmt(s.r_deg2[2]) + washout_suffix(s);
  }
  std::string operator()(const WashoutSpec& s) const { return "washout:tau=" + fmt(s.tau_s); }
  std::string operator()(const TransferFunctionSpec& s) const { return "tf:num=" + list_text(s.num) + ";den=" + list_text(s.den); }
  std::string operator()(const StateSpaceBlockSpec& s) const { return "ss:" + s.file; }
};

}  // namespace

std::string to_text(const CompensatorSpec& spec) { return std::visit(TextOf{}, spec); }

}  // namespace reckon::compensate
