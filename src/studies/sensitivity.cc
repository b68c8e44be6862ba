#include "studies/sensitivity.h"

#include <cmath>
#include <functional>

#include "common/error.h"
#include "compensate/sensitivity.h"
#include "studies/hq_loop.h"

namespace reckon::studies {

namespace {

std::string predictor_spec(double delay_s, const std::string& predict) {
  return "predictor:delay=" + format_number(delay_s) + ",predict=" + predict;
}

CriteriaCase grade(const HqLoop& loop, double delay_s, const SensitivityOptions& o) {
  CriteriaCase c;
  c.compensator = loop.compensator;
  const lti::DelayedSystem seen = loop.at(delay_s);
  c.bandwidth = hq::bandwidth(seen, o.bandwidth);
  c.neal_smith = hq::neal_smith(seen, o.neal_smith);
  return c;
}

struct Metric {
  const char* name;
  std::function<std::optional<double>(const CriteriaCase&)> get;
};

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> m = {
      {"bandwidth.omega_bw_rad_s", [](const CriteriaCase& c) { return c.bandwidth.omega_bw_rad_s; }},
      {"bandwidth.omega_bw_phase_rad_s", [](const CriteriaCase& c) { return c.bandwidth.omega_bw_phase_rad_s; }},
      {"bandwidth.omega_bw_gain_rad_s", [](const CriteriaCase& c) { return c.bandwidth.omega_bw_gain_rad_s; }},
      {"bandwidth.omega_180_rad_s", [](const CriteriaCase& c) { return c.bandwidth.omega_180_rad_s; }},
      {"bandwidth.tau_p_s", [](const CriteriaCase& c) { return c.bandwidth.tau_p_s; }},
      {"neal_smith.resonance_db", [](const CriteriaCase& c) { return c.neal_smith.resonance_db; }},
      {"neal_smith.compensation_deg", [](const CriteriaCase& c) { return c.neal_smith.compensation_deg; }},
  };
  return m;
}

SpreadSummary summarise(const std::string& group, const std::vector<CriteriaCase>& cases, const CriteriaCase& nominal) {
  SpreadSummary s;
  s.group = group;
  for (const Metric& m : metrics()) {
    MetricSpread sp;
    sp.metric = m.name;
    for (const CriteriaCase& c : cases) {
      if (group != "all" && c.group != group) continue;
      const std::optional<double> v = m.get(c);
      if (!v) {
        ++sp.undefined;
        continue;
      }
      if (!sp.min || *v < *sp.min) sp.min = *v, sp.min_case = case_label(c);
      if (!sp.max || *v > *sp.max) sp.max = *v, sp.max_case = case_label(c);
    }
    s.metrics.push_back(sp);
  }
  for (const CriteriaCase& c : cases) {
    if (group != "all" && c.group != group) continue;
    ++s.cases;
    if (c.bandwidth.level != nominal.bandwidth.level) ++s.bandwidth_level_changes;
    if (c.neal_smith.level != nominal.neal_smith.level) ++s.neal_smith_level_changes;
  }
  return s;
}

}  // namespace

std::string case_label(const CriteriaCase& c) {
  if (c.parameter.empty()) return c.group;
  std::string out, name;
  std::size_t k = 0;
  auto flush = [&] {
    out += (out.empty() ? "" : ",") + name + "*" + format_number(k < c.factors.size() ? c.factors[k] : 1.0);
    ++k;
    name.clear();
  };
  for (char ch : c.parameter) {
    if (ch == ',') flush();
    else name += ch;
  }
  flush();
  return out;
}

SensitivityStudy run_sensitivity(const LoadedModel& m, const SensitivityOptions& o) {
  if (!m.aircraft) throw InputError("sensitivity.model", m.name, "sensitivity needs an aircraft (a catalogue name or a TOML): the perturbations change its derivatives");
  if (!std::isfinite(o.delay_s) || o.delay_s <= 0)
    throw InputError("sensitivity.delay_s", format_number(o.delay_s), "must be > 0 s: the study perturbs the compensation of this delay");
  if (!std::isfinite(o.delay_fraction) || o.delay_fraction <= 0 || o.delay_fraction > 1)
    throw InputError("sensitivity.delay_fraction", format_number(o.delay_fraction), "must be in (0, 1]");
  if (!std::isfinite(o.literal_fraction) || o.literal_fraction <= 0 || o.literal_fraction >= 1)
    throw InputError("sensitivity.literal_fraction", format_number(o.literal_fraction), "must be in (0, 1)");
  if (!std::isfinite(o.derivative_fraction) || o.derivative_fraction <= 0 || o.derivative_fraction >= 1)
    throw InputError("sensitivity.derivative_fraction", format_number(o.derivative_fraction), "must be in (0, 1)");

  SensitivityStudy s;
  const HqLoop bare = make_loop(m, "");
  s.delay_free = grade(bare, 0.0, o);
  s.delay_free.group = "delay_free";
  s.uncompensated = grade(bare, o.delay_s, o);
  s.uncompensated.group = "uncompensated";
  s.nominal = grade(make_loop(m, predictor_spec(o.delay_s, o.predict)), o.delay_s, o);
  s.nominal.group = "nominal";
  s.nominal.compensated_delay_s = o.delay_s;

  // The predictor built from a perturbed model, compensating the true aircraft.
  auto perturbed = [&](const std::string& group, const compensate::PerturbedModel& p) {
    CriteriaCase label;
    label.group = group;
    label.parameter = p.parameter;
    label.factors = p.factors;
    const HqLoop loop =
        make_loop(m, predictor_spec(o.delay_s, o.predict), compensate::LoadedPredictorModel{p.model, p.aircraft}, case_label(label));
    CriteriaCase c = grade(loop, o.delay_s, o);
    c.group = group;
    c.parameter = p.parameter;
    c.factors = p.factors;
    c.compensated_delay_s = o.delay_s;
    s.perturbations.push_back(c);
  };
  for (const auto& p : compensate::literal_factor_perturbations(*m.aircraft, o.literal_fraction)) perturbed("literal_factors", p);
  for (const auto& p : compensate::derivative_perturbations(*m.aircraft, o.derivative_fraction)) perturbed("derivatives", p);
  for (const auto& p : compensate::table_d4_perturbations(*m.aircraft, o.derivative_fraction)) perturbed("table_d4", p);
  // Table D.5: the true model, a wrong delay compensated.
  for (double k : {1 - o.delay_fraction, 1 + o.delay_fraction}) {
    CriteriaCase g = grade(make_loop(m, predictor_spec(k * o.delay_s, o.predict)), o.delay_s, o);
    g.group = "delay";
    g.parameter = "delay";
    g.factors = {k};
    g.compensated_delay_s = k * o.delay_s;
    s.perturbations.push_back(g);
  }

  s.spread.push_back(summarise("all", s.perturbations, s.nominal));
  for (const char* group : {"literal_factors", "derivatives", "table_d4", "delay"}) {
    const SpreadSummary g = summarise(group, s.perturbations, s.nominal);
    if (g.cases > 0) s.spread.push_back(g);
  }
  return s;
}

}  // namespace reckon::studies
