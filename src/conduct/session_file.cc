#include "conduct/session_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "common/error.h"
#include "common/input_file.h"
#include "common/toml_table.h"
#include "compensate/spec_grammar.h"

namespace reckon::conduct {
namespace {

std::string indexed(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i + 1) + "]"; }

TaskChoice read_task(const std::string& field, const std::string& text) {
  if (text == "random") return {true, record::Task::t1A};
  try {
    return {false, record::parse_task(field, text)};
  } catch (const InputError&) {
    throw InputError(field, text, "must be 1A, 1B, 2A, 2B or random");
  }
}

// An added delay: 0-2000 ms, the station's range (its --delay takes 0-2 s).
double checked_delay_ms(const std::string& field, double v) {
  if (!(v >= 0 && v <= 2000)) throw InputError(field, format_number(v), "must be an added delay of 0-2000 ms");
  return v;
}

double delay_ms(TomlTable& t, const std::string& k, double def) { return checked_delay_ms(t.field(k), t.number(k, def)); }

int read_mop(TomlTable& t, int def) {
  const int mop = t.integer("mop", def);
  if (mop < 1 || mop > 9) throw InputError(t.field("mop"), std::to_string(mop), "must be 1-9 (the X digit of WXYZ)");
  return mop;
}

std::optional<double> optional_delay_ms(TomlTable& t, const std::string& k) {
  if (!t.has(k)) {
    t.mark(k);
    return std::nullopt;
  }
  return delay_ms(t, k, 0);
}

record::PilotRole read_role(const std::string& field, const std::string& text) {
  if (text == "pilot") return record::PilotRole::pilot;
  if (text == "fte" || text == "flight_test_engineer") return record::PilotRole::flight_test_engineer;
  throw InputError(field, text, "must be pilot or fte (flight-test engineer)");
}

SessionPilot read_pilot(const toml::table* t, const std::string& prefix) {
  TomlTable p(t, prefix);
  SessionPilot s;
  if (!p.has("number")) throw InputError(p.field("number"), "(missing)", "every pilot needs a number 1-9");
  s.pilot.number = p.integer("number", 0);
  if (s.pilot.number < 1 || s.pilot.number > 9)
    throw InputError(p.field("number"), std::to_string(s.pilot.number), "must be 1-9 (the Y digit of WXYZ)");
  s.pilot.experience_hours = p.number("experience_hours", 0);
  if (s.pilot.experience_hours < 0)
    throw InputError(p.field("experience_hours"), format_number(s.pilot.experience_hours), "must be >= 0");
  s.pilot.role = read_role(p.field("role"), p.string("role", "pilot"));
  s.model = p.string("model", "crossover");
  if (s.model != "crossover" && s.model != "neal-smith" && s.model != "ocm")
    throw InputError(p.field("model"), s.model, "must be crossover, neal-smith or ocm");
  s.crossover_rad_s = p.number("crossover_rad_s", 1.5);
  if (!(s.crossover_rad_s > 0.1 && s.crossover_rad_s <= 10))
    throw InputError(p.field("crossover_rad_s"), format_number(s.crossover_rad_s), "must lie in (0.1, 10] rad/s");
  if (p.has("crossover_rad_s") && s.model != "crossover")
    throw InputError(p.field("crossover_rad_s"), format_number(s.crossover_rad_s), "is for model = crossover");
  p.reject_unknown();
  return s;
}

std::map<std::string, double> read_perturbation(TomlTable& t, const std::string& k) {
  std::map<std::string, double> out;
  const toml::table* pt = t.sub(k);
  if (!pt) return out;
  TomlTable p(pt, t.field(k));
  for (const char* name : {"Cm_alpha", "Cm_q", "Cm_delta_e"}) {
    if (!p.has(name)) {
      p.mark(name);
      continue;
    }
    const double f = p.number(name, 0);
    if (!(f > -1 && f < 1)) throw InputError(p.field(name), format_number(f), "must be a fraction in (-1, 1), e.g. -0.2");
    out[name] = f;
  }
  p.reject_unknown();
  return out;
}

MatrixPointSpec read_point(const toml::table* t, const std::string& prefix) {
  TomlTable p(t, prefix);
  MatrixPointSpec s;
  if (!p.has("delay_ms")) throw InputError(p.field("delay_ms"), "(missing)", "every point needs its added delay");
  s.added_delay_ms = delay_ms(p, "delay_ms", 0);
  if (p.has("compensator")) s.compensator = p.string("compensator", "");
  else p.mark("compensator");
  if (p.has("task")) s.task = read_task(p.field("task"), p.string("task", ""));
  else p.mark("task");
  s.compensated_delay_ms = optional_delay_ms(p, "compensated_delay_ms");
  s.perturbation = read_perturbation(p, "perturbation");
  for (double v : p.numbers("pilots")) {
    if (v != std::floor(v) || v < 1 || v > 9) throw InputError(p.field("pilots"), format_number(v), "must list pilot numbers 1-9");
    s.pilots.push_back(static_cast<int>(v));
  }
  p.reject_unknown();
  return s;
}

std::vector<int> read_pilot_list(TomlTable& p) {
  std::vector<int> out;
  for (double v : p.numbers("pilots")) {
    if (v != std::floor(v) || v < 1 || v > 9) throw InputError(p.field("pilots"), format_number(v), "must list pilot numbers 1-9");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

// [[objective.identification]]: the input's keys as an experiment's [input].
IdentificationSpec read_identification(const toml::table* t, const std::string& prefix) {
  TomlTable p(t, prefix);
  IdentificationSpec s;
  if (!p.has("kind")) throw InputError(p.field("kind"), "(missing)", "must be doublet or 3211");
  if (!p.has("amplitude_deg")) throw InputError(p.field("amplitude_deg"), "(missing)", "an input needs its amplitude, deg of elevator");
  const std::string kind = p.string("kind", "doublet");
  const double amplitude_deg = p.number("amplitude_deg", 0), pulse_s = p.number("pulse_s", 0.5), start_s = p.number("start_s", 1.0);
  s.input = sim::identification_input(kind, amplitude_deg, pulse_s, start_s, prefix + ".");
  s.added_delay_ms = delay_ms(p, "delay_ms", 0);
  s.pilots = read_pilot_list(p);
  p.reject_unknown();
  return s;
}

MatrixSpec read_matrix(const toml::table* t, const std::string& prefix) {
  TomlTable m(t, prefix);
  MatrixSpec s;
  s.mop = read_mop(m, 2);
  const bool has_delays = m.has("delays_ms");
  for (double d : m.numbers("delays_ms")) {
    MatrixPointSpec p;
    p.added_delay_ms = checked_delay_ms(m.field("delays_ms"), d);
    s.points.push_back(p);
  }
  const auto pts = m.tables("point");
  if (has_delays && !pts.empty())
    throw InputError(m.field("point"), "(" + std::to_string(pts.size()) + " points)", "give delays_ms or [[point]]s, not both");
  for (std::size_t i = 0; i < pts.size(); ++i) s.points.push_back(read_point(pts[i], indexed(m.field("point"), i)));
  if (s.points.empty()) throw InputError(m.field("delays_ms"), "(none)", "a matrix needs delays_ms or [[point]]s");
  m.reject_unknown();
  return s;
}

BuildUpSpec read_buildup(const toml::table* t, const std::string& prefix) {
  TomlTable b(t, prefix);
  BuildUpSpec s;
  s.mop = read_mop(b, 1);
  s.start_ms = delay_ms(b, "start_ms", s.start_ms);
  s.step_ms = delay_ms(b, "step_ms", s.step_ms);
  if (s.step_ms <= 0) throw InputError(b.field("step_ms"), format_number(s.step_ms), "must be > 0 ms");
  s.max_ms = delay_ms(b, "max_ms", s.max_ms);
  if (s.max_ms < s.start_ms)
    throw InputError(b.field("max_ms"), format_number(s.max_ms), "must be >= start_ms = " + format_number(s.start_ms));
  if ((s.max_ms - s.start_ms) / s.step_ms > 99)
    throw InputError(b.field("max_ms"), format_number(s.max_ms), "gives more than 100 build-up steps");
  s.pior_limit = b.integer("pior_limit", 5);
  if (s.pior_limit < 2 || s.pior_limit > 6)
    throw InputError(b.field("pior_limit"), std::to_string(s.pior_limit), "must be a PIO rating 2-6");
  s.pilots_needed = b.integer("pilots_needed", 3);
  if (s.pilots_needed < 1) throw InputError(b.field("pilots_needed"), std::to_string(s.pilots_needed), "must be >= 1");
  b.reject_unknown();
  return s;
}

ObjectiveSpec read_objective(const toml::table* t, const std::string& prefix) {
  TomlTable o(t, prefix);
  ObjectiveSpec s;
  s.number = o.integer("number", 0);
  if (s.number < 1 || s.number > 9)
    throw InputError(o.field("number"), std::to_string(s.number), "must be 1-9 (the W digit of WXYZ)");
  s.name = o.string("name", "");
  s.compensator = o.string("compensator", "none");
  if (s.compensator.empty()) throw InputError(o.field("compensator"), "''", "must be a compensator spec or none");
  s.task = read_task(o.field("task"), o.string("task", "1A"));
  s.passes = o.integer("passes", 1);
  if (s.passes < 1 || s.passes > 20) throw InputError(o.field("passes"), std::to_string(s.passes), "must be 1-20");
  s.warmup_ms = optional_delay_ms(o, "warmup_ms");
  s.worst_case_ms = optional_delay_ms(o, "worst_case_ms");
  s.reset_step_ms = optional_delay_ms(o, "reset_step_ms");
  if (s.reset_step_ms && !s.warmup_ms)
    throw InputError(o.field("reset_step_ms"), format_number(*s.reset_step_ms),
                     "needs warmup_ms: a reset point flies the best case, which warmup_ms names");
  s.random_reset_probability = o.number("random_reset_probability", 0);
  if (!(s.random_reset_probability >= 0 && s.random_reset_probability <= 1))
    throw InputError(o.field("random_reset_probability"), format_number(s.random_reset_probability), "must lie in 0-1");
  if (s.random_reset_probability > 0 && !s.warmup_ms)
    throw InputError(o.field("random_reset_probability"), format_number(s.random_reset_probability),
                     "needs warmup_ms: a reset point flies the best case, which warmup_ms names");
  if (const toml::table* b = o.sub("buildup")) s.buildup = read_buildup(b, o.field("buildup"));
  const auto ms = o.tables("matrix");
  for (std::size_t i = 0; i < ms.size(); ++i) s.matrices.push_back(read_matrix(ms[i], indexed(o.field("matrix"), i)));
  const auto ids = o.tables("identification");
  for (std::size_t i = 0; i < ids.size(); ++i)
    s.identification.push_back(read_identification(ids[i], indexed(o.field("identification"), i)));
  if (!s.buildup && s.matrices.empty() && !s.warmup_ms && !s.worst_case_ms && s.identification.empty())
    throw InputError(o.field("matrix"), "(none)", "an objective needs a [buildup], a [[matrix]] or an [[identification]]");
  o.reject_unknown();
  return s;
}

// Per objective and pilot: no point twice, at most 9 matrix points (Z is one digit).
void check_points(const SessionSpec& s) {
  std::set<int> pilots;
  for (const auto& p : s.pilots) pilots.insert(p.pilot.number);
  std::set<int> objectives;
  for (std::size_t oi = 0; oi < s.objectives.size(); ++oi) {
    const ObjectiveSpec& o = s.objectives[oi];
    const std::string of = indexed("objective", oi);
    if (!objectives.insert(o.number).second)
      throw InputError(of + ".number", std::to_string(o.number), "is already an objective of this session");
    for (std::size_t ii = 0; ii < o.identification.size(); ++ii)
      for (int q : o.identification[ii].pilots)
        if (!pilots.count(q))
          throw InputError(indexed(of + ".identification", ii) + ".pilots", std::to_string(q), "is not a [[pilot]] of this session");
    std::set<int> mops;
    if (o.buildup) mops.insert(o.buildup->mop);
    for (std::size_t mi = 0; mi < o.matrices.size(); ++mi) {
      const MatrixSpec& m = o.matrices[mi];
      const std::string mf = indexed(of + ".matrix", mi);
      if (!mops.insert(m.mop).second)
        throw InputError(mf + ".mop", std::to_string(m.mop), "is already a measure of objective " + std::to_string(o.number));
      for (int rp : pilots) {
        std::set<std::tuple<double, std::string, std::string, double, std::map<std::string, double>>> seen;
        int count = 0;
        for (std::size_t pi = 0; pi < m.points.size(); ++pi) {
          const MatrixPointSpec& p = m.points[pi];
          for (int q : p.pilots)
            if (!pilots.count(q))
              throw InputError(indexed(mf + ".point", pi) + ".pilots", std::to_string(q), "is not a [[pilot]] of this session");
          if (!p.pilots.empty() && std::find(p.pilots.begin(), p.pilots.end(), rp) == p.pilots.end()) continue;
          ++count;
          const std::string task = p.task ? (p.task->random ? "random" : std::string(record::to_string(p.task->task))) : "";
          const auto key = std::make_tuple(p.added_delay_ms, p.compensator.value_or(""), task,
                                           p.compensated_delay_ms.value_or(-1), p.perturbation);
          if (!seen.insert(key).second && task != "random")
            throw InputError(indexed(mf + ".point", pi), "delay_ms = " + format_number(p.added_delay_ms),
                             "duplicates another point of pilot " + std::to_string(rp));
        }
        if (count > 9)
          throw InputError(mf, std::to_string(count) + " points for pilot " + std::to_string(rp),
                           "more than 9: the Z digit of WXYZ numbers at most 9 (split it into two measures)");
      }
    }
  }
}

}  // namespace

SessionSpec parse_session(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << e.source().begin;
    throw InputError("session", source, std::string(e.description()) + " at " + where.str());
  }
  SessionSpec s;
  s.text = text;
  TomlTable top(&root, "");
  {
    TomlTable t(top.sub("session"), "session");
    s.label = t.string("label", "");
    const double seed = t.number("seed", 1);
    if (seed < 0 || seed != std::floor(seed) || seed > 9.2e18)
      throw InputError("session.seed", format_number(seed), "must be a whole number 0 - 2^63");
    s.seed = static_cast<std::uint64_t>(seed);
    s.aircraft = t.string("aircraft", "utility-uav");
    s.aircraft_file = t.string("aircraft_file", "");
    if (t.has("aircraft") && !s.aircraft_file.empty())
      throw InputError("session.aircraft_file", s.aircraft_file, "give aircraft or aircraft_file, not both");
    s.display_hz = t.integer("display_hz", 30);
    if (s.display_hz < 10 || s.display_hz > 240)
      throw InputError("session.display_hz", std::to_string(s.display_hz), "must be 10-240 Hz");
    s.sigma_w_ft_s = t.number("sigma_w_ft_s", 0);
    if (s.sigma_w_ft_s < 0) throw InputError("session.sigma_w_ft_s", format_number(s.sigma_w_ft_s), "must be >= 0");
    s.duration_s = t.number("duration_s", 0);
    if (s.duration_s < 0 || s.duration_s > 600)
      throw InputError("session.duration_s", format_number(s.duration_s), "must be 0 (the task's) to 600 s");
    t.reject_unknown();
  }
  const auto pilots = top.tables("pilot");
  if (pilots.empty()) throw InputError("pilot", "(none)", "a session needs at least one [[pilot]]");
  std::set<int> numbers;
  for (std::size_t i = 0; i < pilots.size(); ++i) {
    s.pilots.push_back(read_pilot(pilots[i], indexed("pilot", i)));
    if (!numbers.insert(s.pilots.back().pilot.number).second)
      throw InputError(indexed("pilot", i) + ".number", std::to_string(s.pilots.back().pilot.number),
                       "is already a pilot of this session");
  }
  const auto objectives = top.tables("objective");
  if (objectives.empty()) throw InputError("objective", "(none)", "a session needs at least one [[objective]]");
  for (std::size_t i = 0; i < objectives.size(); ++i)
    s.objectives.push_back(read_objective(objectives[i], indexed("objective", i)));
  top.reject_unknown();
  check_points(s);
  // Every compensator spec is read now, so a typo stops the session before its first pass.
  const auto check_spec = [](const std::string& field, const std::string& spec) {
    if (spec == "none") return;
    try {
      compensate::parse_spec(spec);
    } catch (const InputError& e) {
      throw InputError(field, spec, e.what());
    }
  };
  for (std::size_t oi = 0; oi < s.objectives.size(); ++oi) {
    const ObjectiveSpec& o = s.objectives[oi];
    check_spec(indexed("objective", oi) + ".compensator", o.compensator);
    for (std::size_t mi = 0; mi < o.matrices.size(); ++mi)
      for (std::size_t pi = 0; pi < o.matrices[mi].points.size(); ++pi)
        if (const auto& c = o.matrices[mi].points[pi].compensator)
          check_spec(indexed(indexed(indexed("objective", oi) + ".matrix", mi) + ".point", pi) + ".compensator", *c);
  }
  return s;
}

SessionSpec read_session_file(const std::string& path) {
  SessionSpec s = parse_session(read_input_file("session", path), path);
  if (!s.aircraft_file.empty() && s.aircraft_file.front() != '/') {
    const auto slash = path.find_last_of('/');
    if (slash != std::string::npos) s.aircraft_file = path.substr(0, slash + 1) + s.aircraft_file;
  }
  return s;
}

}  // namespace reckon::conduct
