#include "studies/reproduce_link.h"

#include <cmath>

#include "common/error.h"
#include "link/delay_profile.h"
#include "link/link_monitor.h"
#include "sim/experiment.h"
#include "studies/sim_json.h"

namespace reckon::studies {

using nlohmann::json;
namespace sm = reckon::sim;

namespace {

sm::LinkProfileCase profile_case(const std::string& text, double t_end, const std::vector<sm::Interval>& dropouts) {
  const link::DelayProfile p = link::DelayProfile::parse("link_study.profile", text);
  sm::LinkProfileCase c;
  c.name = p.describe();
  c.added_delay = link::DelayProfile::points(p.breakpoints(t_end), "link_study.profile");
  c.dropouts = dropouts;
  c.description = "added downlink delay " + c.name;
  for (const sm::Interval& d : dropouts)
    c.description += ", dropout " + format_number(d.start_s) + "-" + format_number(d.end_s) + " s";
  return c;
}

}  // namespace

LinkReproduction reproduce_link(const LinkReproductionOptions& o) {
  LinkReproduction out;
  out.study = o.study;
  out.study.link_timeout_s = link::kDefaultLinkTimeout_s;  // the station's dead-link rule
  if (out.study.runs < 2)
    throw InputError("link_study.runs", std::to_string(out.study.runs), "must be >= 2 (a standard deviation is reported)");
  const double t_end = sm::load_named_task(out.study.task).duration_s();
  std::vector<sm::LinkProfileCase> cases;
  if (o.profiles.empty()) {
    // The examples: a 100 -> 400 ms ramp over the task and
    // satellite-like jumps between 100 and 400 ms every 7.5 s; a constant
    // 250 ms as the control; the ramp again with a 2 s and a 0.2 s dropout.
    cases.push_back(profile_case("0.25", t_end, o.dropouts));
    cases.push_back(profile_case("ramp:0.1:0.4:" + format_number(t_end), t_end, o.dropouts));
    cases.push_back(profile_case("square:0.1:0.4:15", t_end, o.dropouts));
    std::vector<sm::Interval> with = o.dropouts;
    with.push_back({20.0, 22.0});
    with.push_back({30.0, 30.2});
    cases.push_back(profile_case("ramp:0.1:0.4:" + format_number(t_end), t_end, with));
  } else {
    for (const std::string& p : o.profiles) cases.push_back(profile_case(p, t_end, o.dropouts));
  }
  out.result = sm::run_link_study(out.study, cases);
  return out;
}

json link_reproduction_json(const LinkReproduction& r) {
  const sm::LinkStudy& st = r.result;
  json rows = json::array();
  for (const sm::LinkStudyRow& row : st.rows) {
    json res = json::array(), gaps = json::array();
    for (const sm::Interval& d : row.profile.dropouts) gaps.push_back(json{{"start_s", d.start_s}, {"end_s", d.end_s}});
    for (const sm::LinkPolicyResult& p : row.policies) {
      res.push_back(json{{"policy", p.policy},
                         {"fixed_horizon_ms", std::isfinite(p.fixed_horizon_s) ? json(1e3 * p.fixed_horizon_s) : json(nullptr)},
                         {"rmste_deg", summary_json(p.summary.rmste_deg)},
                         {"rmsde_deg", summary_json(p.summary.rmsde_deg)},
                         {"rms_baseline_error_deg", summary_json(p.baseline_error_deg)},
                         {"pct_desired", summary_json(p.summary.pct_desired)},
                         {"pct_adequate", summary_json(p.summary.pct_adequate)},
                         {"pio_runs", p.summary.pio_runs},
                         {"diverged_runs", p.summary.diverged_runs},
                         {"horizon_mean_ms", summary_json(p.horizon_mean_ms)},
                         {"horizon_rms_error_ms", summary_json(p.horizon_rms_error_ms)},
                         {"link_lost_s", summary_json(p.lost_s)},
                         {"link_losses", summary_json(p.losses)},
                         {"stale_frames", summary_json(p.stale_frames)}});
    }
    rows.push_back(json{{"name", row.profile.name},
                        {"description", row.profile.description},
                        {"mean_delay_ms", 1e3 * row.mean_delay_s},
                        {"max_delay_ms", 1e3 * row.max_delay_s},
                        {"dropouts", gaps},
                        {"results", res}});
  }
  return json{{"study", "variable link delay: none / fixed / tracking / oracle horizon (issue 7 item 8)"},
              {"aircraft", st.aircraft},
              {"compensator", st.compensator},
              {"task", json{{"label", st.task_label}, {"synthetic", st.task_synthetic}}},
              {"pilot", json{{"model", sm::to_string(st.pilot.kind)}, {"gain", st.pilot.gain}, {"lead_s", st.pilot.lead_s},
                             {"lag_s", st.pilot.lag_s}, {"delay_s", st.pilot.delay_s}}},
              {"runs", st.runs},
              {"seed", st.seed},
              {"uplink_s", st.uplink_s},
              {"downlink_s", st.downlink_s},
              {"link_timeout_s", r.study.link_timeout_s},
              {"horizon_offset_s", r.study.horizon_offset_s},
              {"policies", sm::link_study_policies()},
              {"profiles", rows},
              {"units", "RMS tracking error, deg"},
              {"assumptions", st.assumptions}};
}

}  // namespace reckon::studies
