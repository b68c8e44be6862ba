#include "airframe/aircraft_toml.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>
#include <utility>

#include "airframe/input_sign.h"
#include "airframe/units.h"
#include "airframe/validate.h"
#include "common/error.h"
#include "common/input_file.h"

namespace reckon::airframe {

namespace {

namespace u = units;

// One accepted spelling of a quantity: the key suffix and the factor to SI.
struct UnitOption {
  const char* suffix;
  double to_si;
};

const std::vector<UnitOption> kPerAngle{{"per_rad", 1.0}, {"per_deg", 1.0 / u::rad_per_deg}};
const std::vector<UnitOption> kAngle{{"rad", 1.0}, {"deg", u::rad_per_deg}};
const std::vector<UnitOption> kSpeed{{"m_s", 1.0}, {"ft_s", u::m_per_ft}, {"kt", u::m_s_per_kt}};
const std::vector<UnitOption> kAccel{{"m_s2", 1.0}, {"ft_s2", u::m_per_ft}};
const std::vector<UnitOption> kPressure{{"pa", 1.0}, {"psf", u::pa_per_psf}};
const std::vector<UnitOption> kDensity{{"kg_m3", 1.0}, {"slug_ft3", u::kg_m3_per_slug_ft3}};
const std::vector<UnitOption> kMass{{"kg", 1.0}, {"slug", u::kg_per_slug}};
const std::vector<UnitOption> kInertia{{"kg_m2", 1.0}, {"slug_ft2", u::kg_m2_per_slug_ft2}};
const std::vector<UnitOption> kArea{{"m2", 1.0}, {"ft2", u::m_per_ft * u::m_per_ft}};
const std::vector<UnitOption> kLength{{"m", 1.0}, {"ft", u::m_per_ft}};
const std::vector<UnitOption> kSeconds{{"s", 1.0}};
const std::vector<UnitOption> kPerSecond{{"per_s", 1.0}};
const std::vector<UnitOption> kPerSecond2{{"per_s2", 1.0}};
const std::vector<UnitOption> kRadPerSecond{{"rad_s", 1.0}};
const std::vector<UnitOption> kStickGain{{"rad_per_unit", 1.0}, {"deg_per_unit", u::rad_per_deg}};

std::string join_names(const std::string& base, const std::vector<UnitOption>& opts) {
  std::string s;
  for (const UnitOption& o : opts) s += (s.empty() ? "" : " or ") + base + "_" + o.suffix;
  return s;
}

// A view of one TOML table that knows its dotted path for error messages.
class Table {
 public:
  Table(const toml::table* t, std::string path) : t_(t), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) const { return t_ && t_->contains(key); }

  std::optional<double> number(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    const toml::node& n = *t_->get(key);
    double v;
    if (auto f = n.value_exact<double>()) {
      v = *f;
    } else if (auto i = n.value_exact<int64_t>()) {
      v = static_cast<double>(*i);
    } else {
      throw InputError(field(key), describe(n), "must be a number");
    }
    require_finite(v, field(key));
    return v;
  }

  double required_number(const std::string& key) const {
    auto v = number(key);
    if (!v) throw InputError(field(key), "(missing)", "required field");
    return *v;
  }

  // A quantity given as base_<unit> in exactly one of the listed units:
  // the SI value, and the key and value as written (for error messages).
  struct Found {
    double si;
    double written;
    std::string field;
  };
  std::optional<Found> find_quantity(const std::string& base, const std::vector<UnitOption>& opts) const {
    std::optional<Found> out;
    for (const UnitOption& o : opts) {
      const std::string key = base + "_" + o.suffix;
      if (auto v = number(key)) {
        if (out) throw InputError(out->field, format_number(out->written), "given twice (also as " + field(key) + ")");
        out = Found{*v * o.to_si, *v, field(key)};
      }
    }
    return out;
  }

  std::optional<double> quantity(const std::string& base, const std::vector<UnitOption>& opts) const {
    auto f = find_quantity(base, opts);
    return f ? std::optional<double>(f->si) : std::nullopt;
  }

  Found required_found(const std::string& base, const std::vector<UnitOption>& opts) const {
    auto f = find_quantity(base, opts);
    if (!f) throw InputError(field(join_names(base, opts)), "(missing)", "required field");
    return *f;
  }

  double required_quantity(const std::string& base, const std::vector<UnitOption>& opts) const {
    return required_found(base, opts).si;
  }

  double positive_quantity(const std::string& base, const std::vector<UnitOption>& opts) const {
    const Found f = required_found(base, opts);
    if (!(f.si > 0.0)) throw InputError(f.field, format_number(f.written), "must be greater than zero");
    return f.si;
  }

  // Absent -> fallback; present -> must be >= 0.
  double non_negative_quantity(const std::string& base, const std::vector<UnitOption>& opts, double fallback) const {
    auto f = find_quantity(base, opts);
    if (!f) return fallback;
    if (f->si < 0.0) throw InputError(f->field, format_number(f->written), "must not be negative");
    return f->si;
  }

  // Absent -> nullopt; present -> must be > 0.
  std::optional<double> optional_positive_quantity(const std::string& base, const std::vector<UnitOption>& opts) const {
    auto f = find_quantity(base, opts);
    if (!f) return std::nullopt;
    if (!(f->si > 0.0)) throw InputError(f->field, format_number(f->written), "must be greater than zero");
    return f->si;
  }

  std::optional<std::string> string(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    const toml::node& n = *t_->get(key);
    if (auto s = n.value_exact<std::string>()) return *s;
    throw InputError(field(key), describe(n), "must be a string");
  }

  std::string required_string(const std::string& key) const {
    auto s = string(key);
    if (!s) throw InputError(field(key), "(missing)", "required field");
    return *s;
  }

  std::optional<Table> table(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    const toml::table* sub = t_->get(key)->as_table();
    if (!sub) throw InputError(field(key), describe(*t_->get(key)), "must be a table ([" + field(key) + "])");
    return Table(sub, field(key));
  }

  Table required_table(const std::string& key) const {
    auto t = table(key);
    if (!t) throw InputError(field(key), "(missing)", "required table [" + field(key) + "]");
    return *t;
  }

  // [[key]] array of tables (absent = empty).
  std::vector<Table> tables(const std::string& key) const {
    std::vector<Table> out;
    if (!has(key)) return out;
    const toml::array* arr = t_->get(key)->as_array();
    if (!arr) throw InputError(field(key), describe(*t_->get(key)), "must be an array of tables ([[" + field(key) + "]])");
    for (size_t i = 0; i < arr->size(); ++i) {
      const toml::table* sub = arr->get(i)->as_table();
      const std::string p = field(key) + "[" + std::to_string(i) + "]";
      if (!sub) throw InputError(p, describe(*arr->get(i)), "must be a table");
      out.emplace_back(sub, p);
    }
    return out;
  }

  lti::Vector vector(const std::string& key) const {
    if (!has(key)) throw InputError(field(key), "(missing)", "required field");
    const toml::array* arr = t_->get(key)->as_array();
    if (!arr) throw InputError(field(key), describe(*t_->get(key)), "must be an array of numbers");
    lti::Vector v(static_cast<Eigen::Index>(arr->size()));
    for (size_t i = 0; i < arr->size(); ++i) {
      const toml::node& n = *arr->get(i);
      const std::string p = field(key) + "[" + std::to_string(i) + "]";
      if (auto f = n.value_exact<double>())
        v(static_cast<Eigen::Index>(i)) = *f;
      else if (auto k = n.value_exact<int64_t>())
        v(static_cast<Eigen::Index>(i)) = static_cast<double>(*k);
      else
        throw InputError(p, describe(n), "must be a number");
      require_finite(v(static_cast<Eigen::Index>(i)), p);
    }
    return v;
  }

 private:
  static std::string describe(const toml::node& n) {
    if (n.is_table()) return "(a table)";
    if (n.is_array()) return "(an array)";
    if (auto s = n.value_exact<std::string>()) return "\"" + *s + "\"";
    if (auto b = n.value_exact<bool>()) return *b ? "true" : "false";
    if (auto d = n.value<double>()) return format_number(*d);
    return "(a date/time)";
  }

  const toml::table* t_;
  std::string path_;
};

Block read_block(const Table& t, const std::string& default_name) {
  Block b;
  b.name = t.string("name").value_or(default_name);
  b.num = t.vector("num");
  b.den = t.vector("den");
  validate(b, t.path());
  return b;
}

NondimensionalDerivatives read_stability_derivatives(const Table& t) {
  NondimensionalDerivatives c;
  c.CL_alpha = t.required_quantity("CL_alpha", kPerAngle);
  c.CD0 = t.number("CD0").value_or(0.0);
  c.CL_delta_e = t.required_quantity("CL_delta_e", kPerAngle);
  c.Cm_alpha = t.required_quantity("Cm_alpha", kPerAngle);
  c.Cm_alpha_dot = t.quantity("Cm_alpha_dot", kPerAngle).value_or(0.0);
  c.Cm_q = t.required_quantity("Cm_q", kPerAngle);
  c.Cm_delta_e = t.required_quantity("Cm_delta_e", kPerAngle);
  return c;
}

DimensionalDerivatives read_dimensional_derivatives(const Table& t, double u0_m_s) {
  DimensionalDerivatives d;
  d.u0_m_s = u0_m_s;
  // All per radian of the angle.
  d.Z_alpha_m_s2 = t.required_quantity("Z_alpha", kAccel);
  d.Z_delta_e_m_s2 = t.quantity("Z_delta_e", kAccel).value_or(0.0);
  d.M_alpha_per_s2 = t.required_quantity("M_alpha", kPerSecond2);
  d.M_alpha_dot_per_s = t.quantity("M_alpha_dot", kPerSecond).value_or(0.0);
  d.M_q_per_s = t.required_quantity("M_q", kPerSecond);
  d.M_delta_e_per_s2 = t.required_quantity("M_delta_e", kPerSecond2);
  return d;
}

LiteralFactors read_literal_factors(const Table& t) {
  LiteralFactors lf;
  lf.omega_sp_rad_s = t.required_quantity("omega_sp", kRadPerSecond);
  lf.zeta_sp = t.required_number("zeta_sp");
  lf.T_theta2_s = t.required_quantity("T_theta2", kSeconds);
  lf.K_theta = t.required_quantity("K_theta", kPerSecond2);
  validate(lf, t.path());
  return lf;
}

// Negates the file's elevator control derivatives (or K_theta): exact, since
// each dimensional derivative is a product with a single control derivative.
void negate_elevator(Aircraft& a) {
  if (a.stability_derivatives) {
    a.stability_derivatives->CL_delta_e = -a.stability_derivatives->CL_delta_e;
    a.stability_derivatives->Cm_delta_e = -a.stability_derivatives->Cm_delta_e;
  }
  if (a.given_literal_factors) a.given_literal_factors->K_theta = -a.given_literal_factors->K_theta;
  a.derivatives.Z_delta_e_m_s2 = -a.derivatives.Z_delta_e_m_s2;
  a.derivatives.M_delta_e_per_s2 = -a.derivatives.M_delta_e_per_s2;
  a.input_sign.factor = -a.input_sign.factor;
}

SignConvention other(SignConvention c) { return c == SignConvention::pilot ? SignConvention::body : SignConvention::pilot; }

// input_sign.h: the format reads elevator derivatives in body axes and
// K_theta in the pilot's sign. A file in the other convention, stated by
// `sign` or detected from the low-frequency sign of pilot_model(), has them
// negated, so that every user of the Aircraft sees the format's reading.
void apply_sign_convention(const Table& top, Aircraft& a) {
  const SignConvention format = a.source == AirframeSource::literal_factors ? SignConvention::pilot : SignConvention::body;
  if (auto text = top.string("sign")) {
    a.input_sign.convention = parse_sign_convention(*text, top.field("sign"));
    a.input_sign.stated = true;
    if (a.input_sign.convention != format) negate_elevator(a);
    return;
  }
  const int s = low_frequency_sign(a.pilot_model(), top.field("sign"));
  a.input_sign.convention = s > 0 ? format : other(format);
  if (s < 0) negate_elevator(a);
}

Aircraft build(const toml::table& root, const std::string& source_name) {
  const Table top(&root, "");
  Aircraft a;
  a.name = top.required_string("name");
  a.description = top.string("description").value_or("");
  a.reference = top.string("reference").value_or("");

  const Table flight = top.required_table("flight_condition");
  a.flight_condition.airspeed_m_s = flight.positive_quantity("airspeed", kSpeed);
  if (auto q = flight.optional_positive_quantity("dynamic_pressure", kPressure)) a.flight_condition.dynamic_pressure_pa = *q;
  if (auto rho = flight.optional_positive_quantity("density", kDensity)) {
    if (a.flight_condition.dynamic_pressure_pa > 0.0)
      throw InputError(flight.field("density"), format_number(*rho), "give either dynamic_pressure or density, not both");
    const double u0 = a.flight_condition.airspeed_m_s;
    a.flight_condition.dynamic_pressure_pa = 0.5 * *rho * u0 * u0;
  }

  const int n_airframes = top.has("stability_derivatives") + top.has("dimensional_derivatives") + top.has("literal_factors");
  if (n_airframes != 1)
    throw InputError(source_name, std::to_string(n_airframes) + " airframe tables",
                     "needs exactly one of [stability_derivatives], [dimensional_derivatives], [literal_factors]");

  if (auto sd = top.table("stability_derivatives")) {
    a.source = AirframeSource::stability_derivatives;
    const Table mass = top.required_table("mass");
    const Table geo = top.required_table("geometry");
    MassProperties mp{mass.positive_quantity("mass", kMass), mass.positive_quantity("Iyy", kInertia)};
    Geometry g{geo.positive_quantity("wing_area", kArea), geo.positive_quantity("chord", kLength),
               geo.optional_positive_quantity("span", kLength).value_or(0.0)};
    if (!(a.flight_condition.dynamic_pressure_pa > 0.0))
      throw InputError(flight.field(join_names("dynamic_pressure", kPressure)), "(missing)",
                       "required with [stability_derivatives] (or give density)");
    a.stability_derivatives = read_stability_derivatives(*sd);
    a.mass_properties = mp;
    a.geometry = g;
    a.derivatives = dimensional_derivatives(*a.stability_derivatives, mp, g, a.flight_condition);
  } else if (auto dd = top.table("dimensional_derivatives")) {
    a.source = AirframeSource::dimensional_derivatives;
    a.derivatives = read_dimensional_derivatives(*dd, a.flight_condition.airspeed_m_s);
  } else {
    a.source = AirframeSource::literal_factors;
    a.given_literal_factors = read_literal_factors(top.required_table("literal_factors"));
    a.derivatives = equivalent_derivatives(*a.given_literal_factors, a.flight_condition.airspeed_m_s);
  }

  const Table control = top.required_table("control");
  control.required_found("delay", kSeconds);
  a.delay_s = control.non_negative_quantity("delay", kSeconds, 0.0);
  a.elevator_deadband_rad = control.non_negative_quantity("elevator_deadband", kAngle, 0.0);
  a.elevator_limit_rad = control.positive_quantity("elevator_limit", kAngle);
  a.stick_gain = control.positive_quantity("stick_gain", kStickGain);
  a.stick_unit = control.string("stick_unit").value_or("1");

  const auto acts = top.tables("actuators");
  for (size_t i = 0; i < acts.size(); ++i) a.actuators.push_back(read_block(acts[i], "actuator" + std::to_string(i + 1)));

  for (const Table& mt : top.tables("modes")) {
    ControlMode m;
    m.name = mt.required_string("name");
    m.description = mt.string("description").value_or("");
    const auto pre = mt.tables("prefilters");
    for (size_t i = 0; i < pre.size(); ++i) m.prefilters.push_back(read_block(pre[i], "prefilter" + std::to_string(i + 1)));
    if (auto g = mt.quantity("pitch_rate_gain", kSeconds)) {
      PitchRateFeedback f;
      f.gain_s = *g;
      f.washout_rad_s = mt.quantity("pitch_rate_washout", kRadPerSecond).value_or(0.0);
      validate(f, mt.field("pitch_rate"));
      m.pitch_rate_feedback = f;
    }
    for (const ControlMode& other : a.modes)
      if (other.name == m.name) throw InputError(mt.field("name"), m.name, "mode name used twice");
    a.modes.push_back(std::move(m));
  }
  if (!a.modes.empty()) a.mode = top.string("default_mode").value_or(a.modes.front().name);
  else if (auto dm = top.string("default_mode")) a.mode = *dm;

  a.validate();
  apply_sign_convention(top, a);
  return a;
}

}  // namespace

Aircraft parse_aircraft_toml(std::string_view text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source_name, "line " + std::to_string(b.line) + " column " + std::to_string(b.column),
                     "malformed TOML: " + std::string(e.description()));
  }
  return build(root, source_name);
}

Aircraft load_aircraft_toml(const std::filesystem::path& path) {
  return parse_aircraft_toml(read_input_file("model", path.string()), path.string());
}

}  // namespace reckon::airframe
