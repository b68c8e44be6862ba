#include "sim/link_study.h"

#include <cmath>
#include <numbers>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "sim/experiment.h"
#include "sim/reproduce.h"

namespace reckon::sim {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// The Section 5.5 loop of reproduce sim, with the additional delay on an
// interpolated downlink so that it can vary.
LoopConfig base_loop(const airframe::Aircraft& ac, const LinkStudyOptions& o, const Task& task) {
  LoopConfig c = section55_loop(ac, task, o.pilot_omega_c_rad_s, o.pilot_delay_s, o.turbulence_sigma_ft_s);
  c.delays.mode = AdditionalDelayMode::interpolated;
  c.link.link_timeout_s = o.link_timeout_s;
  c.link.latency_noise_s = o.latency_noise_s;
  c.link.tracking_gain = o.tracking_gain;
  c.link.horizon_offset_s = o.horizon_offset_s;
  return c;
}

Summary of(const PointResult& r, double (*get)(const RunResult&)) {
  std::vector<double> v;
  v.reserve(r.runs.size());
  for (const RunResult& x : r.runs) v.push_back(get(x));
  return summarise(v);
}
}  // namespace

const std::vector<std::string>& link_study_policies() {
  static const std::vector<std::string> p = {"none", "fixed", "tracking", "oracle"};
  return p;
}

LinkStudy run_link_study(const LinkStudyOptions& o, const std::vector<LinkProfileCase>& profiles) {
  if (o.runs < 2) throw InputError("--runs", std::to_string(o.runs), "must be >= 2 (a standard deviation is reported)");
  if (profiles.empty()) throw InputError("--profile", "(none)", "the study needs at least one delay profile");
  const airframe::Aircraft ac = airframe::load_catalogue_aircraft("utility-uav");
  const Task task = load_named_task(o.task);
  const LoopConfig base = base_loop(ac, o, task);
  const CompensatorHook hook = make_compensator_hook(o.compensator, ac, {});
  const double duration = task.duration_s();

  LinkStudy st;
  st.aircraft = ac.name;
  st.compensator = hook.spec;
  st.task_label = task.label;
  st.task_synthetic = task.synthetic;
  st.pilot = base.pilot;
  st.uplink_s = base.delays.uplink_s;
  st.downlink_s = base.delays.downlink_s;
  st.runs = o.runs;
  st.seed = o.seed;

  std::vector<PointSpec> points;
  for (const LinkProfileCase& pc : profiles) {
    for (const std::string& policy : link_study_policies()) {
      LoopConfig c = base;
      c.link.added_delay = pc.added_delay;
      c.link.dropouts = pc.dropouts;
      if (policy != "none") {
        c.compensator = hook;
        c.link.horizon = link::horizon_policy_from_string("policy", policy);
      }
      // Every policy of a profile flies the same turbulence, noise and
      // dropouts (same point id for the seeds): paired comparisons.
      points.push_back({static_cast<std::uint64_t>(&pc - profiles.data()), c});
    }
  }
  const std::vector<PointResult> res = run_points(points, o.runs, o.seed, o.threads);
  std::size_t k = 0;
  for (const LinkProfileCase& pc : profiles) {
    LinkStudyRow row;
    row.profile = pc;
    row.mean_delay_s = pc.added_delay.mean_s(0.0, duration);
    row.max_delay_s = pc.added_delay.max_s();
    for (const std::string& policy : link_study_policies()) {
      const PointResult& r = res[k];
      LinkPolicyResult p;
      p.policy = policy;
      p.summary = summarise(r);
      p.fixed_horizon_s = policy == "fixed" ? row.mean_delay_s + o.horizon_offset_s : NAN;
      p.horizon_mean_ms = of(r, [](const RunResult& x) { return 1e3 * x.link.horizon_mean_s; });
      p.horizon_rms_error_ms = of(r, [](const RunResult& x) { return 1e3 * x.link.horizon_rms_error_s; });
      p.baseline_error_deg = of(r, [](const RunResult& x) { return x.link.rms_baseline_error_rad / kDeg; });
      p.lost_s = of(r, [](const RunResult& x) { return x.link.lost_s; });
      p.stale_frames = of(r, [](const RunResult& x) { return static_cast<double>(x.link.stale_frames); });
      p.losses = of(r, [](const RunResult& x) { return static_cast<double>(x.link.losses); });
      row.policies.push_back(std::move(p));
      ++k;
    }
    st.rows.push_back(std::move(row));
  }
  st.assumptions = {
      "the Section 5.5 loop of reproduce sim: utility-uav, crossover pilot, eq. 5.1 turbulence plus a 4 ft/s gust at 20 s, "
      "eq. 5.11 sensor noise; the link's added delay varies on the downlink only (the 150 ms uplink and 33 ms downlink are fixed)",
      "each telemetry sample (130 Hz) arrives after 33 ms + the profile's delay at its send time; each display frame (30 Hz) "
      "shows the newest sample arrived; overtaken samples are discarded",
      "fixed: horizon = the profile's time average over the run; tracking: EWMA (gain " + format_number(o.tracking_gain) +
          " per frame) of the measured latency (display time - 1 ms time stamp + N(0, " + format_number(o.latency_noise_s * 1e3) +
          " ms)) minus the 33 ms downlink; oracle: the true age of the shown sample minus 33 ms",
      "RMSTE is adjusted by the delay left between aircraft and display at each sample (uplink + age of the shown sample - "
      "horizon), Appendix F.3.1's shift generalised to a varying delay, so it differs between policies; RMSDE (displayed "
      "error) needs no shift; rms_baseline_error shifts out only the fixed 183 ms baseline, the same yardstick for every policy",
      "a frame without a newer sample holds the predictor's last good state (Kalman: time update only); after " +
          format_number(o.link_timeout_s) + " s of silence the display freezes on the last picture and the run counts 'link lost'",
      "all policies of one profile fly the same random streams (paired comparison)",
      "horizon offset " + format_number(o.horizon_offset_s) + " s added to the fixed, tracking and oracle horizons"};
  return st;
}

}  // namespace reckon::sim
