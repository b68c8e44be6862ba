#include "sim/reproduce.h"

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "airframe/catalogue.h"
#include "airframe/derivatives.h"
#include "common/error.h"
#include "lti/analysis.h"
#include "lti/connect.h"
#include "sim/experiment.h"

namespace reckon::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;
const double kDelaysMs[] = {33, 66, 100, 133, 166, 200};

struct Published {
  std::map<std::pair<std::string, int>, std::pair<double, double>> rows;  // (table, ms) -> (uncomp, comp)
  std::map<std::pair<std::string, int>, std::pair<std::string, std::string>> text;  // the same as printed
};

Published read_published(const std::filesystem::path& dir) {
  Published p;
  const auto file = dir / "t5_2_5_simulation_rms_error.csv";
  std::ifstream in(file);
  if (!in) throw InputError("thesis data", file.string(), "cannot be read");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    // source_table,"feedback",ms,uncomp,comp (feedback may be quoted with commas)
    std::vector<std::string> cols;
    std::string cur;
    bool q = false;
    for (char ch : line) {
      if (ch == '"') q = !q;
      else if (ch == ',' && !q) {
        cols.push_back(cur);
        cur.clear();
      } else cur += ch;
    }
    cols.push_back(cur);
    if (cols.size() < 5) continue;
    p.rows[{cols[0], std::stoi(cols[2])}] = {std::stod(cols[3]), std::stod(cols[4])};
    p.text[{cols[0], std::stoi(cols[2])}] = {cols[3], cols[4]};
  }
  return p;
}

airframe::Aircraft with_cm_alpha(airframe::Aircraft ac, double per_deg) {
  if (!ac.stability_derivatives || !ac.mass_properties || !ac.geometry)
    throw InputError("aircraft", ac.name, "has no stability derivatives to vary");
  ac.stability_derivatives->Cm_alpha = per_deg / kDeg;
  ac.derivatives = airframe::dimensional_derivatives(*ac.stability_derivatives, *ac.mass_properties, *ac.geometry,
                                                     ac.flight_condition);
  ac.name += " (Cm_alpha " + format_number(per_deg) + "/deg)";
  return ac;
}

LoopConfig base_config(const airframe::Aircraft& ac, const ReproduceOptions& o, const Task& task) {
  return section55_loop(ac, task, o.pilot_omega_c_rad_s, o.pilot_delay_s, o.turbulence_sigma_ft_s);
}

struct Batch {
  std::vector<PointSpec> points;
  std::uint64_t next_id = 0;
  std::size_t add(const LoopConfig& c) {
    points.push_back({next_id++, c});
    return points.size() - 1;
  }
};

}  // namespace

Reproduction reproduce_section55(const ReproduceOptions& o, const std::filesystem::path& thesis_dir) {
  if (o.runs < 2) throw InputError("--runs", std::to_string(o.runs), "must be >= 2 (a standard deviation is reported)");
  const Published pub = read_published(thesis_dir);
  const airframe::Aircraft ac = airframe::load_catalogue_aircraft("utility-uav");
  const Task task = load_named_task(o.task);
  Reproduction rep;
  rep.runs = o.runs;
  rep.seed = o.seed;
  rep.task_label = task.label;
  rep.task_synthetic = task.synthetic;
  const LoopConfig crossover_base = base_config(ac, o, task);
  LoopConfig base = crossover_base;
  if (o.pilot_request.kind != PilotRequestKind::none) {
    if (!o.pilot_resolver) throw InputError("--pilot", "analysis", "needs hq's analysis, which this program does not provide");
    base.pilot = PilotSpec{};
    base.pilot.kind = o.pilot_request.kind == PilotRequestKind::ocm ? PilotKind::ocm : PilotKind::neal_smith;
    base.pilot.fast_pole_rad_s = 20.0;
    base.pilot = resolve_requested_pilot(o.pilot_request, o.pilot_resolver, base);
  }
  rep.pilot = base.pilot;

  struct VariantDef {
    const char *name, *feedback, *measure, *table;
  };
  const VariantDef defs[] = {
      {"alpha and q feedback", "alpha_q", "alpha-q", "5.2"},
      {"alpha, q and theta feedback", "alpha_q_theta", "alpha-q-theta", "5.3"},
      {"theta feedback with Kalman filter", "theta_kalman", "theta", "5.4"},
      {"Kalman filtered alpha, q and theta feedback", "alpha_q_theta_kalman", "alpha-q-theta-kalman", "5.5"},
  };
  auto spec_for = [](const char* measure, const std::string& extra) {
    return std::string("kalman:measure=") + measure + ",deadband=on" + extra;
  };

  Batch batch;
  std::vector<std::size_t> uncomp_idx;
  for (double ms : kDelaysMs) {
    LoopConfig c = base;
    c.delays.additional_s = ms * 1e-3;
    uncomp_idx.push_back(batch.add(c));
  }
  struct Pending {
    ReproVariant v;
    std::vector<std::size_t> comp, uncomp;
  };
  std::vector<Pending> main_rows, extra_rows;
  // One point per table delay: compensated by `hook` and, when asked, the same
  // loop uncompensated just before it (the order fixes each point's seed).
  auto add_delay_points = [&batch](const LoopConfig& loop, const CompensatorHook& hook, Pending& p, bool uncompensated) {
    for (double ms : kDelaysMs) {
      LoopConfig c = loop;
      c.delays.additional_s = ms * 1e-3;
      if (uncompensated) p.uncomp.push_back(batch.add(c));
      c.compensator = hook;
      p.comp.push_back(batch.add(c));
    }
  };
  for (const VariantDef& d : defs) {
    Pending p;
    p.v.name = d.name;
    p.v.feedback = d.feedback;
    p.v.table = d.table;
    p.v.spec = spec_for(d.measure, "");
    const CompensatorHook hook = make_compensator_hook(p.v.spec, ac, {});
    p.v.spec = hook.spec;
    add_delay_points(base, hook, p, false);
    p.uncomp = uncomp_idx;
    main_rows.push_back(std::move(p));
  }
  if (o.extras) {
    // Cm_alpha sensitivity (alpha, q feedback): airframe and predictor model both
    // at the edge of the +/-0.002/deg uncertainty.
    {
      const airframe::Aircraft acs = with_cm_alpha(ac, o.cm_alpha_sensitivity_per_deg);
      LoopConfig bs = base;
      bs.aircraft = acs;
      bs.pilot = base.pilot;  // the same pilot
      Pending p;
      p.v.name = "alpha and q feedback, Cm_alpha = " + format_number(o.cm_alpha_sensitivity_per_deg) + "/deg";
      p.v.feedback = "alpha_q";
      p.v.table = "5.2 (sensitivity)";
      p.v.note = "airframe and predictor model with Cm_alpha at the edge of its +/-0.002/deg uncertainty (printed: +0.0005/deg)";
      const CompensatorHook hook = make_compensator_hook(spec_for("alpha-q", ""), acs, {});
      p.v.spec = hook.spec;
      add_delay_points(bs, hook, p, true);
      extra_rows.push_back(std::move(p));
    }
    // Horizon including the 183 ms baseline (best variant).
    {
      Pending p;
      p.v.name = "Kalman filtered alpha, q and theta feedback, horizon = baseline + additional";
      p.v.feedback = "alpha_q_theta_kalman";
      p.v.table = "5.5 (horizon)";
      p.v.note = "prediction horizon includes the 183 ms baseline (the tables' rows use the additional delay only)";
      for (double ms : kDelaysMs) {
        LoopConfig c = base;
        c.delays.additional_s = ms * 1e-3;
        const double horizon = ac.delay_s + c.delays.additional_effective_s(c.rates.display_hz);
        const CompensatorHook hook =
            make_compensator_hook(spec_for("alpha-q-theta-kalman", ",delay=" + format_number(horizon)), ac, {});
        c.compensator = hook;
        p.comp.push_back(batch.add(c));
      }
      p.v.spec = "kalman:measure=alpha-q-theta-kalman,delay=" + format_number(ac.delay_s) +
                 "+additional (0.216..0.383 s),deadband=on";
      p.uncomp = uncomp_idx;
      extra_rows.push_back(std::move(p));
    }
    // A high-gain lead pilot (Neal-Smith form) on the compensated display.
    {
      LoopConfig bl = base;
      bl.pilot = PilotSpec{};
      bl.pilot.kind = PilotKind::neal_smith;
      bl.pilot.gain = 3.0 * crossover_base.pilot.gain;
      bl.pilot.lead_s = 0.5;
      bl.pilot.delay_s = o.pilot_delay_s;
      bl.pilot.fast_pole_rad_s = 20;
      Pending p;
      p.v.name = "Kalman filtered alpha, q and theta feedback, high-gain lead pilot";
      p.v.feedback = "alpha_q_theta_kalman";
      p.v.table = "5.5 (lead pilot)";
      p.v.note = "Neal-Smith pilot, gain 3x the crossover pilot's, lead 0.5 s, fast pole 20 rad/s: the stick reaches the "
                 "predicted pitch at once (eq. 4.10 constant-input term)";
      const CompensatorHook hook = make_compensator_hook(spec_for("alpha-q-theta-kalman", ""), ac, {});
      p.v.spec = hook.spec;
      add_delay_points(bl, hook, p, true);
      extra_rows.push_back(std::move(p));
    }
  }

  const std::vector<PointResult> res = run_points(batch.points, o.runs, o.seed, o.threads);
  auto fill = [&](Pending& p) {
    for (std::size_t k = 0; k < p.comp.size(); ++k) {
      ReproPoint pt;
      pt.additional_delay_ms = kDelaysMs[k];
      const LoopConfig& c = batch.points[p.comp[k]].config;
      pt.effective_delay_ms = 1000 * c.delays.additional_effective_s(c.rates.display_hz);
      const PointSummary u = summarise(res[p.uncomp[k]]), cs = summarise(res[p.comp[k]]);
      pt.uncompensated = u.rmste_deg;
      pt.compensated = cs.rmste_deg;
      pt.rmsde_compensated = cs.rmsde_deg;
      pt.pio_uncompensated = u.pio_runs;
      pt.pio_compensated = cs.pio_runs;
      const std::string table = p.v.table.substr(0, 3);
      const auto it = pub.rows.find({table, static_cast<int>(kDelaysMs[k])});
      if (it != pub.rows.end()) {
        pt.published_uncompensated = it->second.first;
        pt.published_compensated = it->second.second;
        const auto& text = pub.text.at(it->first);
        pt.published_uncompensated_text = text.first;
        pt.published_compensated_text = text.second;
      }
      p.v.points.push_back(pt);
    }
  };
  for (Pending& p : main_rows) {
    fill(p);
    rep.variants.push_back(p.v);
  }
  for (Pending& p : extra_rows) {
    fill(p);
    rep.extras.push_back(p.v);
  }

  // Margins of the uncompensated loop Y_p(s) Y_c(s) e^{-s (pilot + total delay)}
  // (the OCM pilot has no rational face: its baseline margin is in its report).
  if (rep.pilot.kind != PilotKind::ocm) {
    Pilot pilot(rep.pilot, 1.0 / base.rates.stick_hz);
    lti::StateSpace yc = ac.pilot_model();
    yc.set_delay_s(0.0);
    lti::StateSpace yp = pilot.linear();
    yp.set_delay_s(0.0);
    const lti::StateSpace loop = lti::series(yp, yc);
    for (double ms : kDelaysMs) {
      LoopConfig c = base;
      c.delays.additional_s = ms * 1e-3;
      const double tau = rep.pilot.delay_s + c.delays.total_s(c.rates.display_hz);
      const lti::Margins m = lti::margins(loop, tau, 1e-2, 1e2);
      LoopMargins lm;
      lm.additional_delay_ms = ms;
      if (m.gain_margin_db) lm.gain_margin_db = *m.gain_margin_db;
      if (m.phase_margin_deg) lm.phase_margin_deg = *m.phase_margin_deg;
      if (m.gain_crossover_rad_s) lm.crossover_rad_s = *m.gain_crossover_rad_s;
      if (m.phase_crossover_rad_s) lm.phase_crossover_rad_s = *m.phase_crossover_rad_s;
      rep.margins.push_back(lm);
    }
  }

  std::ostringstream pil;
  if (o.pilot_request.kind != PilotRequestKind::none) {
    pil << "pilot: " << rep.pilot.source << "; chosen once on the uncompensated baseline loop and held fixed across "
        << "delays. The thesis' Section 5.5 pilot is not given";
  } else {
    pil << "pilot: McRuer crossover model (eq. 2.12) with crossover at " << o.pilot_omega_c_rad_s
        << " rad/s on the aircraft alone (|Y_p Y_c| = 1), no lead or lag (Y_c is close to K/s), T_N = 0.1 s, delay "
        << o.pilot_delay_s << " s (the MIL-STD-1797A Neal-Smith pilot delay); the same pilot at every delay. The thesis' "
        << "Section 5.5 pilot is not given";
  }
  rep.assumptions = {
      "aircraft: utility-uav as printed in Appendix G (Cm_alpha = +0.0005/deg), baseline delay 183 ms split into 150 ms "
      "uplink (stick to elevator) and 33 ms downlink (telemetry to display)",
      "additional delay: N whole 30 Hz frames of a video buffer (33.3 N ms), N = 1..6 for the published 33..200 ms",
      pil.str(),
      "task: " + task.label + (task.synthetic ? " (synthetic; the MIL-STD-1797A sequence is not available)" : ""),
      "turbulence: eq. 5.1 filter normalised to sigma_w = " + format_number(o.turbulence_sigma_ft_s) +
          " ft/s (the thesis does not state sigma_w), L = 500 ft, V = 69.7 ft/s, stepped exactly at 120 Hz",
      "gust: one 1 - cos bump peaking at 4 ft/s (Section 5.5.2), omega 3.5 rad/s (as Section 3.2.2), starting at 20 s",
      "gusts enter through B_g = A(:, alpha)/V (eq. 5.2)",
      "sensor noise: eq. 5.11's R = diag(1/30, 1/20, 1/30) read as per-sample variances (deg^2, deg^2/s^2, deg^2) of "
      "alpha, q, theta at 130 Hz",
      "plant: elevator dead zone +/-0.25 deg and +/-20 deg travel (assumed) before the airframe; predictors model the dead "
      "zone (deadband=on), no washout",
      "predictors: compensate's Section 5.5 designs (kalman:measure=...), stepped at the 30 Hz display frame with the "
      "pilot's current stick; horizon = the additional delay (delay=auto) except in the horizon row",
      "RMS error: RMSTE of eq. F.1 adjusted for the delay the display compensates (Appendix F.3.1), over the whole task, "
      "mean of the runs; 90% CI from the t distribution",
      "rates: stick 120 Hz, telemetry 130 Hz, display 30 Hz, plant inputs 120 Hz; the plant is integrated exactly (ZOH) "
      "between events",
  };
  return rep;
}

LoopConfig section55_loop(const airframe::Aircraft& ac, const Task& task, double pilot_omega_c_rad_s, double pilot_delay_s,
                          double turbulence_sigma_ft_s) {
  LoopConfig c;
  c.aircraft = ac;
  c.task = task;
  c.pilot.kind = PilotKind::crossover;
  c.pilot.omega_c_rad_s = pilot_omega_c_rad_s;
  c.pilot.delay_s = pilot_delay_s;
  c.pilot.neuromuscular_s = 0.1;
  c.pilot = resolve_pilot(c.pilot, ac.pilot_model());
  c.delays.downlink_s = 0.033;
  c.delays.uplink_s = ac.delay_s - 0.033;
  c.delays.mode = AdditionalDelayMode::frames;
  c.turbulence.kind = TurbulenceKind::von_karman_5_1;
  c.turbulence.sigma_w_m_s = turbulence_sigma_ft_s * kFt;
  c.turbulence.scale_length_m = 500 * kFt;
  c.gust.peak_m_s = 4 * kFt;
  c.gust.start_s = 20.0;
  c.gust.omega_rad_s = 3.5;
  c.gust.shape = GustShape::bump;
  // Eq. 5.11 read as per-sample variances of the telemetry (deg^2).
  c.plant.noise_alpha_rad = std::sqrt(1.0 / 30) * kDeg;
  c.plant.noise_q_rad_s = std::sqrt(1.0 / 20) * kDeg;
  c.plant.noise_theta_rad = std::sqrt(1.0 / 30) * kDeg;
  return c;
}

}  // namespace reckon::sim
