#include "sim/experiment.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "airframe/aircraft_toml.h"
#include "airframe/catalogue.h"
#include "common/error.h"
#include "common/input_file.h"
#include "common/limits.h"
#include "common/toml_table.h"

namespace reckon::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;

using Table = TomlTable;
std::string node_text(const toml::node& n) { return toml_node_text(n); }

// [delays]: the uplink / downlink split of the baseline and the added delay.
void read_delays(Table t, LoopConfig& c) {
  const double baseline = c.aircraft.delay_s;
  c.delays.downlink_s = t.number("downlink_s", std::min(0.033, baseline));
  c.delays.uplink_s = t.number("uplink_s", baseline - c.delays.downlink_s);
  c.delays.additional_s = t.quantity("additional", {{"s", 1.0}, {"ms", 1e-3}}, 0.0);
  const std::string mode = t.string("mode", "frames");
  if (mode == "frames") c.delays.mode = AdditionalDelayMode::frames;
  else if (mode == "interpolated") c.delays.mode = AdditionalDelayMode::interpolated;
  else throw InputError("delays.mode", mode, "must be frames or interpolated");
  const std::string interp = t.string("interpolation", "linear");
  if (interp == "linear") c.delays.interpolation = DelayInterpolation::linear;
  else if (interp == "hold") c.delays.interpolation = DelayInterpolation::hold;
  else throw InputError("delays.interpolation", interp, "must be linear or hold");
  t.reject_unknown();
  c.delays.validate();
}

// [rates]
void read_rates(Table t, LoopConfig& c) {
  c.rates.stick_hz = t.integer("stick_hz", 120);
  c.rates.telemetry_hz = t.integer("telemetry_hz", 130);
  c.rates.display_hz = t.integer("display_hz", 30);
  c.rates.plant_hz = t.integer("plant_hz", 120);
  t.reject_unknown();
  c.rates.validate();
}

// pilot.model = "neal_smith", from = "analysis": what the analysis is asked for.
void read_neal_smith_request(Table& t, const toml::table* pt, PilotSpec& p, PilotRequest& rq) {
  // Keys the analysis sets: an error if the file gives them too.
  for (const char* k : {"gain", "lead_s", "lag_s", "delay_s", "integrator"})
    if (t.has(k)) throw InputError(t.field(k), node_text(*pt->get(k)), "is chosen by the Neal-Smith analysis; do not give it");
  p.kind = PilotKind::neal_smith;
  rq.kind = PilotRequestKind::neal_smith_analysis;
  const std::string variant = t.string("variant", "original");
  if (variant != "original" && variant != "milstd")
    throw InputError("pilot.variant", variant, "must be original or milstd");
  rq.variant = variant == "original" ? airframe::NealSmithVariant::original : airframe::NealSmithVariant::milstd;
  const std::string category = t.string("category", "A");
  if (category != "A" && category != "B" && category != "C")
    throw InputError("pilot.category", category, "must be A, B or C");
  rq.category = category == "A" ? airframe::Category::A : category == "B" ? airframe::Category::B : airframe::Category::C;
  rq.bandwidth_rad_s = t.number("bandwidth_rad_s", 0.0);
  if (t.has("bandwidth_rad_s") && !(rq.bandwidth_rad_s > 0))
    throw InputError("pilot.bandwidth_rad_s", format_number(rq.bandwidth_rad_s), "must be > 0");
  rq.droop_db = t.number("droop_db", -3.0);
  if (!(rq.droop_db < 0)) throw InputError("pilot.droop_db", format_number(rq.droop_db), "must be < 0");
  p.fast_pole_rad_s = t.number("fast_pole_rad_s", 20.0);
  if (!(p.fast_pole_rad_s > 0))
    throw InputError("pilot.fast_pole_rad_s", format_number(p.fast_pole_rad_s), "must be > 0 (the lead pilot needs it)");
}

// pilot.model = "ocm": the OCM pilot hq solves for this loop.
void read_ocm_request(Table& t, PilotSpec& p, PilotRequest& rq) {
  p.kind = PilotKind::ocm;
  rq.kind = PilotRequestKind::ocm;
  auto positive = [&](const char* k, double def) {
    const double v = t.number(k, def);
    if (!(v > 0)) throw InputError(t.field(k), format_number(v), "must be > 0");
    return v;
  };
  rq.observation_delay_s = positive("delay_s", 0.2);
  rq.observation_noise_ratio = positive("observation_noise_ratio", 0.01);
  rq.motor_noise_ratio = positive("motor_noise_ratio", 0.003);
  rq.neuromuscular_lag_s = positive("neuromuscular_s", 0.1);
  rq.forcing_bandwidth_rad_s = t.has("forcing_bandwidth_rad_s") ? positive("forcing_bandwidth_rad_s", 1.0) : 0.0;
  rq.pade_order = t.integer("pade_order", 2);
  if (rq.pade_order < 1 || rq.pade_order > 8)
    throw InputError("pilot.pade_order", std::to_string(rq.pade_order), "must be in 1..8");
  p.remnant = t.boolean("remnant", true);
  p.command_rms_rad = t.has("command_rms_deg") ? positive("command_rms_deg", 1.0) * kDeg : 0.0;
  p.rate_window_s = t.has("rate_window_s") ? positive("rate_window_s", 0.0) : 0.0;
  p.delay_s = rq.observation_delay_s;
}

// [pilot]: a pilot given in full, or the request for one an analysis chooses.
void read_pilot(const toml::table* pt, LoopConfig& c, PilotRequest& rq) {
  if (!pt) throw InputError("pilot", "(missing)", "an experiment needs a [pilot] table");
  Table t(pt, "pilot");
  const std::string model = t.string("model", "neal_smith");
  PilotSpec& p = c.pilot;
  p.stick_limit = t.number("stick_limit", 1.0);
  const std::string from = t.string("from", "");
  if (!from.empty() && !(model == "neal_smith" && from == "analysis"))
    throw InputError("pilot.from", from, model == "neal_smith" ? "must be \"analysis\" (or absent)"
                                                                : "only a neal_smith pilot can come from the analysis");
  if (model == "neal_smith" && from == "analysis") {
    read_neal_smith_request(t, pt, p, rq);
  } else if (model == "neal_smith") {
    p.kind = PilotKind::neal_smith;
    p.delay_s = t.number("delay_s", 0.3);
    p.lead_s = t.number("lead_s", 0.0);
    p.lag_s = t.number("lag_s", 0.0);
    if (!t.has("gain")) throw InputError("pilot.gain", "(missing)", "a neal_smith pilot needs its gain (or from = \"analysis\")");
    p.gain = t.number("gain", 1.0);
    p.fast_pole_rad_s = t.number("fast_pole_rad_s", 20.0);
    p.integrator = t.boolean("integrator", false);
  } else if (model == "crossover") {
    p.kind = PilotKind::crossover;
    p.delay_s = t.number("delay_s", 0.3);
    p.lead_s = t.number("lead_s", 0.0);
    p.lag_s = t.number("lag_s", 0.0);
    p.omega_c_rad_s = t.number("omega_c_rad_s", 0.0);
    p.neuromuscular_s = t.number("neuromuscular_s", 0.1);
  } else if (model == "ocm") {
    read_ocm_request(t, p, rq);
  } else if (model == "open_loop") {
    c.open_loop = true;
    p.gain = t.number("gain", 1.0);
  } else {
    throw InputError("pilot.model", model, "must be neal_smith, crossover, ocm or open_loop");
  }
  t.reject_unknown();
  if (!c.open_loop && rq.kind == PilotRequestKind::none) {
    p.validate();
    if (p.kind == PilotKind::crossover) {
      lti::StateSpace yc = c.aircraft.pilot_model();
      p = resolve_pilot(p, yc);
    }
  }
}

// [input]: an identification input flown open loop (identification_input.h),
// the pilot out of the loop, as a flight-test engineer flies it.
void read_input(Table t, LoopConfig& c) {
  if (!t.raw()) return;
  if (!t.has("kind")) throw InputError("input.kind", "(missing)", "must be doublet or 3211");
  if (!t.has("amplitude_deg")) throw InputError("input.amplitude_deg", "(missing)", "an input needs its amplitude, deg of elevator");
  const std::string kind = t.string("kind", "doublet");
  const double amplitude_deg = t.number("amplitude_deg", 0.0);
  const double pulse_s = t.number("pulse_s", 0.5);
  const double start_s = t.number("start_s", 1.0);
  t.reject_unknown();
  c.input = identification_input(kind, amplitude_deg, pulse_s, start_s, "input.");
  c.open_loop = true;
}

// [task]: a named or built-in task, or a task file.
void read_task(Table t, const std::filesystem::path& base_dir, LoopConfig& c) {
  const std::string file = t.string("file", "");
  const std::string name = t.string("name", file.empty() ? "mil1797a-1a" : "");
  if (!file.empty() && !name.empty()) throw InputError("task.file", file, "give either task.name or task.file");
  if (!file.empty()) {
    c.task = load_task_file(base_dir / file);
  } else if (name == "smoothed_step") {
    c.task = smoothed_step_task(t.number("amplitude_deg", 10.0) * kDeg, t.number("omega_rad_s", 3.5),
                                t.number("start_s", 1.0), t.number("duration_s", 10.0));
  } else if (name == "gust_rejection") {
    c.task = gust_rejection_task(t.number("duration_s", 20.0));
  } else if (name == "ocm_forcing") {
    c.task = ocm_forcing_task(t.number("sigma_deg", 1.0) * kDeg, t.number("bandwidth_rad_s", 1.0),
                              t.number("duration_s", 60.0));
  } else if (name == "sum_of_sines") {
    std::vector<double> a = t.numbers("amplitudes_deg");
    for (double& x : a) x *= kDeg;
    c.task = sum_of_sines_task(a, t.numbers("omegas_rad_s"), t.number("duration_s", 45.0));
  } else {
    c.task = load_named_task(name);
  }
  t.reject_unknown();
}

// [turbulence]
void read_turbulence(Table t, LoopConfig& c) {
  c.turbulence.kind = turbulence_kind_from_string("turbulence.model", t.string("model", "none"));
  c.turbulence.sigma_w_m_s = t.quantity("sigma_w", {{"m_s", 1.0}, {"ft_s", kFt}}, 0.0);
  c.turbulence.scale_length_m = t.quantity("scale_length", {{"m", 1.0}, {"ft", kFt}}, 500 * kFt);
  c.turbulence.intensity = t.number("intensity", 0.01);
  t.reject_unknown();
  c.turbulence.validate();
}

// [gust]
void read_gust(Table t, LoopConfig& c) {
  c.gust.peak_m_s = t.quantity("peak", {{"m_s", 1.0}, {"ft_s", kFt}}, 0.0);
  c.gust.start_s = t.number("start_s", 0.0);
  c.gust.omega_rad_s = t.number("omega_rad_s", 3.5);
  c.gust.shape = gust_shape_from_string("gust.shape", t.string("shape", "bump"));
  t.reject_unknown();
  c.gust.validate();
}

// [sensor_noise]
void read_sensor_noise(Table t, LoopConfig& c) {
  c.plant.noise_alpha_rad = t.number("alpha_deg", 0.0) * kDeg;
  c.plant.noise_q_rad_s = t.number("q_deg_s", 0.0) * kDeg;
  c.plant.noise_theta_rad = t.number("theta_deg", 0.0) * kDeg;
  t.reject_unknown();
}

// [plant]
void read_plant(Table t, LoopConfig& c) {
  c.plant.deadband = t.boolean("deadband", true);
  c.plant.limits = t.boolean("limits", true);
  t.reject_unknown();
  c.plant.validate();
}

// [metrics]
void read_metrics(Table t, LoopConfig& c) {
  c.metrics.desired_rad = t.number("desired_mil", 5.0) * 1e-3;
  c.metrics.adequate_rad = t.number("adequate_mil", 10.0) * 1e-3;
  c.metrics.pio_amplitude_rad = t.number("pio_amplitude_deg", 1.0) * kDeg;
  c.metrics.pio_half_cycles = t.integer("pio_half_cycles", 6);
  c.metrics.pio_max_half_period_s = t.number("pio_max_half_period_s", 2.0);
  c.metrics.start_s = t.number("start_s", 0.0);
  t.reject_unknown();
  c.metrics.validate();
}

// [compensator]: the spec text (compensate/spec.h); built once the file is read.
std::string read_compensator(Table t) {
  std::string spec = t.string("spec", "");
  t.reject_unknown();
  return spec;
}

// [link]: a time-varying downlink (issue 7 items 7-8, link_conditions.h).
void read_link(Table t, const toml::table& root, LinkConditions& L) {
  auto pairs = [&](const std::string& k) {
    std::vector<std::pair<double, double>> out;
    const std::vector<double> flat = [&] {
      std::vector<double> v;
      t.mark(k);
      if (!t.has(k)) return v;
      const toml::array* a = root["link"][k].as_array();
      if (!a) throw InputError("link." + k, "(not an array)", "must be an array of [number, number] pairs");
      for (const auto& e : *a) {
        const toml::array* pr = e.as_array();
        if (!pr || pr->size() != 2) throw InputError("link." + k, node_text(e), "each entry must be a [number, number] pair");
        for (const auto& x : *pr) {
          if (auto i = x.as_integer()) v.push_back(static_cast<double>(i->get()));
          else if (auto f = x.as_floating_point()) v.push_back(f->get());
          else throw InputError("link." + k, node_text(e), "each entry must be a [number, number] pair");
        }
      }
      return v;
    }();
    for (std::size_t i = 0; i + 1 < flat.size(); i += 2) out.emplace_back(flat[i], flat[i + 1]);
    return out;
  };
  if (const auto pts = pairs("delay_points_s"); !pts.empty()) L.added_delay = link::DelayProfile::points(pts, "link.delay_points_s");
  for (const auto& [a, b] : pairs("dropouts_s")) L.dropouts.push_back({a, b});
  L.horizon = link::horizon_policy_from_string("link.horizon", t.string("horizon", "fixed"));
  L.fixed_horizon_s = t.number("fixed_horizon_s", NAN);
  L.horizon_offset_s = t.number("horizon_offset_s", 0.0);
  L.link_timeout_s = t.number("timeout_s", L.link_timeout_s);
  L.latency_noise_s = t.number("latency_noise_s", L.latency_noise_s);
  L.tracking_gain = t.number("tracking_gain", L.tracking_gain);
  t.reject_unknown();
  L.validate();
}

toml::table parse_toml(const std::string& text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << source_name << ":" << e.source().begin.line;
    throw InputError(where.str(), "TOML", std::string(e.description()));
  }
}

// The top-level keys: name, seed, runs, duration.
void read_run(Table& top, Experiment& ex) {
  ex.name = top.string("name", "experiment");
  top.string("description", "");
  top.mark("meta");
  const std::int64_t seed = top.integer64("seed", 1);
  if (seed < 0) throw InputError("seed", std::to_string(seed), "must be a whole number >= 0");
  ex.seed = static_cast<std::uint64_t>(seed);
  ex.runs = static_cast<int>(check_count("runs", top.integer64("runs", 1), limits::runs));
  ex.config.duration_s = top.number("duration_s", 0.0);
}

// aircraft (catalogue) or aircraft_file (relative to the experiment).
void read_aircraft(Table& top, const std::filesystem::path& base_dir, Experiment& ex) {
  LoopConfig& c = ex.config;
  const std::string ac = top.string("aircraft", "");
  const std::string ac_file = top.string("aircraft_file", "");
  if (ac.empty() == ac_file.empty())
    throw InputError("aircraft", ac.empty() ? "(missing)" : ac, "give exactly one of aircraft or aircraft_file");
  if (!ac.empty()) {
    c.aircraft = airframe::load_catalogue_aircraft(ac);
    ex.aircraft_name = ac;
  } else {
    const auto p = base_dir / ac_file;
    c.aircraft = airframe::load_aircraft_toml(p);
    ex.aircraft_name = c.aircraft.name;
  }
}

// Once the file is read: the compensator built, an analysed pilot chosen, the loop checked.
void complete(Experiment& ex, const std::filesystem::path& base_dir, const PilotResolver& resolver) {
  LoopConfig& c = ex.config;
  ex.file = base_dir;
  if (!ex.compensator_spec.empty() && ex.compensator_spec != "none")
    c.compensator = make_compensator_hook(ex.compensator_spec, c.aircraft, base_dir);
  if (ex.pilot_request.kind != PilotRequestKind::none) {
    if (!resolver)
      throw InputError("pilot.model", ex.pilot_request.kind == PilotRequestKind::ocm ? "ocm" : "neal_smith (from analysis)",
                       "needs hq's analysis, which this program does not provide");
    ex.pilot_resolver = resolver;
    c.pilot = resolve_requested_pilot(ex.pilot_request, resolver, c);
  }
  c.validate();
}

}  // namespace

Experiment parse_experiment(const std::string& text, const std::filesystem::path& base_dir,
                            const std::string& source_name, const PilotResolver& resolver) {
  const toml::table root = parse_toml(text, source_name);
  Experiment ex;
  LoopConfig& c = ex.config;
  Table top(&root, "");
  read_run(top, ex);
  read_aircraft(top, base_dir, ex);
  read_delays(Table(top.sub("delays"), "delays"), c);
  read_rates(Table(top.sub("rates"), "rates"), c);
  read_input(Table(top.sub("input"), "input"), c);
  if (c.input) {
    if (top.has("pilot"))
      throw InputError("pilot", "(given)", "an experiment with [input] flies the input open loop, the pilot out of the loop: remove [pilot]");
  } else {
    read_pilot(top.sub("pilot"), c, ex.pilot_request);
  }
  read_task(Table(top.sub("task"), "task"), base_dir, c);
  read_turbulence(Table(top.sub("turbulence"), "turbulence"), c);
  read_gust(Table(top.sub("gust"), "gust"), c);
  read_sensor_noise(Table(top.sub("sensor_noise"), "sensor_noise"), c);
  read_plant(Table(top.sub("plant"), "plant"), c);
  read_metrics(Table(top.sub("metrics"), "metrics"), c);
  ex.compensator_spec = read_compensator(Table(top.sub("compensator"), "compensator"));
  read_link(Table(top.sub("link"), "link"), root, c.link);
  top.reject_unknown();
  complete(ex, base_dir, resolver);
  return ex;
}

PilotSpec resolve_requested_pilot(PilotRequest rq, const PilotResolver& resolver, LoopConfig c) {
  PilotSpec& p = c.pilot;
  if (rq.kind == PilotRequestKind::ocm) {
    if (rq.forcing_bandwidth_rad_s == 0)
      rq.forcing_bandwidth_rad_s = c.task.forcing_bandwidth_rad_s > 0 ? c.task.forcing_bandwidth_rad_s : 1.0;
    // One display frame (a held display shows no faster change), at least one stick period.
    if (p.rate_window_s == 0) p.rate_window_s = std::max(1.0 / c.rates.display_hz, 1.0 / c.rates.stick_hz);
    if (p.command_rms_rad == 0) {
      p.command_rms_rad = task_command_rms_rad(c.task, c.duration_s, c.rates.stick_hz);
      if (!(p.command_rms_rad > 0))
        throw InputError("pilot.command_rms_deg", "(missing)", "the task's command is zero: give the command RMS that scales the remnant");
    }
  }
  PilotSpec out = resolver(rq, c);
  out.validate();
  return out;
}

Experiment load_experiment(const std::filesystem::path& path, const PilotResolver& resolver) {
  Experiment e = parse_experiment(read_input_file("experiment file", path.string()), path.parent_path(), path.filename().string(), resolver);
  e.file = path;
  return e;
}

LoopConfig config_at_delay(const Experiment& e, double additional_s) {
  LoopConfig c = e.config;
  c.delays.additional_s = additional_s;
  c.delays.validate();
  if (e.pilot_request.kind != PilotRequestKind::none && e.pilot_resolver)
    c.pilot = resolve_requested_pilot(e.pilot_request, e.pilot_resolver, c);
  return c;
}

double task_command_rms_rad(const Task& task, double duration_s, int stick_hz) {
  const double T = duration_s > 0 ? duration_s : task.duration_s();
  const long long n = static_cast<long long>(std::floor(T * stick_hz + 1e-9)) + 1;
  double ss = 0;
  for (long long k = 0; k < n; ++k) {
    const double v = task.command_at(static_cast<double>(k) / stick_hz);
    ss += v * v;
  }
  return std::sqrt(ss / static_cast<double>(n) + task.forcing_sigma_rad * task.forcing_sigma_rad);
}

}  // namespace reckon::sim
