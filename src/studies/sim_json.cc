#include "studies/sim_json.h"

#include <cmath>
#include <numbers>

#include "studies/json.h"
#include "studies/model_source.h"

namespace reckon::studies {

using nlohmann::json;
namespace sm = reckon::sim;

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

json repro_point_json(const sm::ReproPoint& p) {
  return json{{"additional_delay_ms", p.additional_delay_ms},
              {"effective_additional_delay_ms", p.effective_delay_ms},
              {"rms_uncompensated", p.uncompensated.mean},
              {"rms_compensated", p.compensated.mean},
              {"published_uncompensated", finite_or_null(p.published_uncompensated)},
              {"published_compensated", finite_or_null(p.published_compensated)},
              {"rms_uncompensated_ci90", p.uncompensated.ci90},
              {"rms_compensated_ci90", p.compensated.ci90},
              {"rmsde_compensated", p.rmsde_compensated.mean},
              {"pio_runs_uncompensated", p.pio_uncompensated},
              {"pio_runs_compensated", p.pio_compensated}};
}

json repro_variant_json(const sm::ReproVariant& v) {
  json pts = json::array();
  for (const auto& p : v.points) pts.push_back(repro_point_json(p));
  json j{{"name", v.name}, {"feedback", v.feedback}, {"table", v.table}, {"compensator", v.spec}, {"points", pts}};
  if (!v.note.empty()) j["note"] = v.note;
  return j;
}
}  // namespace

json summary_json(const sm::Summary& s) { return json{{"mean", s.mean}, {"std", s.std}, {"ci90", s.ci90}, {"n", s.n}}; }

json pilot_json(const sm::LoopConfig& c) {
  if (c.open_loop) return json{{"model", "open_loop"}, {"gain", c.pilot.gain}};
  const sm::PilotSpec& p = c.pilot;
  json j{{"model", sm::to_string(p.kind)}, {"gain", p.gain}, {"lead_s", p.lead_s}, {"lag_s", p.lag_s},
         {"delay_s", p.delay_s}, {"stick_limit", p.stick_limit}};
  if (p.kind == sm::PilotKind::neal_smith) {
    j["fast_pole_rad_s"] = p.fast_pole_rad_s;
    j["integrator"] = p.integrator;
  } else if (p.kind == sm::PilotKind::crossover) {
    j["omega_c_rad_s"] = p.omega_c_rad_s;
    j["neuromuscular_s"] = p.neuromuscular_s;
  } else {
    for (const char* k : {"gain", "lead_s", "lag_s"}) j.erase(k);
    j["remnant"] = p.remnant;
    j["command_rms_deg"] = p.command_rms_rad * kDeg;
    j["rate_window_s"] = p.rate_window_s;
  }
  if (!p.source.empty()) j["source"] = p.source;
  for (const auto& [k, v] : p.report) j[k] = v;
  return j;
}

json task_json(const sm::Task& t) {
  return json{{"name", t.name}, {"label", t.label}, {"synthetic", t.synthetic}, {"source", t.source}};
}

json point_json(const sm::PointResult& r, const sm::LoopConfig& c) {
  const sm::PointSummary s = sm::summarise(r);
  return json{{"additional_delay_s", c.delays.additional_s},
              {"additional_delay_ms", c.delays.additional_s * 1000},
              {"effective_additional_delay_s", c.delays.additional_effective_s(c.rates.display_hz)},
              {"total_delay_s", r.total_delay_s},
              {"rmste_shift_s", r.rmste_shift_s},
              {"runs", static_cast<int>(r.runs.size())},
              {"rmste_deg", summary_json(s.rmste_deg)},
              {"rmsde_deg", summary_json(s.rmsde_deg)},
              {"pct_desired", s.pct_desired.mean},
              {"pct_adequate", s.pct_adequate.mean},
              {"overshoot_pct", s.overshoot_pct.mean},
              {"pio_runs", s.pio_runs},
              {"diverged_runs", s.diverged_runs},
              {"stick_saturated_runs", s.saturated_runs}};
}

json experiment_header(const sm::Experiment& e) {
  json h{{"experiment", e.name},
              {"file", e.file.string()},
              {"aircraft", e.aircraft_name},
              {"seed", e.seed},
              {"compensator", e.config.compensator.active() ? e.config.compensator.spec : "none"},
              {"task", task_json(e.config.task)},
              {"pilot", pilot_json(e.config)},
              {"turbulence", sm::to_string(e.config.turbulence.kind)}};
  // The aircraft file's sign convention (issue 15; airframe/input_sign.h).
  add_sign_keys(h, e.config.aircraft.input_sign);
  return h;
}

json reproduction_json(const sm::Reproduction& r, const std::string& plots_dir, const std::vector<std::string>& plot_files) {
  json variants = json::array(), extras = json::array(), margins = json::array();
  for (const auto& v : r.variants) variants.push_back(repro_variant_json(v));
  for (const auto& v : r.extras) extras.push_back(repro_variant_json(v));
  for (const auto& m : r.margins)
    margins.push_back(json{{"additional_delay_ms", m.additional_delay_ms},
                           {"gain_margin_db", finite_or_null(m.gain_margin_db)},
                           {"phase_margin_deg", finite_or_null(m.phase_margin_deg)},
                           {"crossover_rad_s", finite_or_null(m.crossover_rad_s)},
                           {"phase_crossover_rad_s", finite_or_null(m.phase_crossover_rad_s)}});
  sm::LoopConfig c;
  c.pilot = r.pilot;
  json pilot = pilot_json(c);
  pilot["margins"] = margins;
  return json{{"study", "thesis Section 5.5, Tables 5.2-5.5"},
              {"runs", r.runs},
              {"seed", r.seed},
              {"task", json{{"label", r.task_label}, {"synthetic", r.task_synthetic}}},
              {"variants", variants},
              {"extras", extras},
              {"pilot", pilot},
              {"units", "RMS tracking error, deg"},
              {"assumptions", r.assumptions},
              {"plots", json{{"dir", plots_dir}, {"files", plot_files}}}};
}

}  // namespace reckon::studies
