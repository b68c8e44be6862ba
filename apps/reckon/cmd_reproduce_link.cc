// reckon reproduce link (issue 7 item 8): RMSTE under a time-varying link
// delay for no compensation, a fixed-horizon predictor, a predictor that
// tracks the measured delay, and the oracle; with a dropout row for the
// hold and "link lost". The delay profiles are link::DelayProfile texts.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "link/delay_profile.h"
#include "link/link_monitor.h"
#include "sim/experiment.h"
#include "sim/link_study.h"

namespace reckon::cli {

using nlohmann::json;
namespace sm = reckon::sim;

namespace {

struct LinkStudyArgs {
  sm::LinkStudyOptions o;
  int threads = 0;
  std::vector<std::string> profiles, dropouts;
  bool json = false;
};

double task_length_s(const std::string& task) { return sm::load_named_task(task).duration_s(); }

sm::Interval parse_dropout(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw InputError("--dropout", text, "expected START:END in seconds, e.g. 20:22");
  try {
    std::size_t n1 = 0, n2 = 0;
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    const double s = std::stod(a, &n1), e = std::stod(b, &n2);
    if (n1 != a.size() || n2 != b.size()) throw std::invalid_argument("trailing");
    if (!std::isfinite(s) || !std::isfinite(e) || !(e > s) || s < 0)
      throw InputError("--dropout", text, "needs 0 <= START < END, finite");
    return {s, e};
  } catch (const std::logic_error&) {
    throw InputError("--dropout", text, "expected START:END in seconds, e.g. 20:22");
  }
}

sm::LinkProfileCase profile_case(const std::string& text, double t_end, const std::vector<sm::Interval>& dropouts) {
  const link::DelayProfile p = link::DelayProfile::parse("--profile", text);
  sm::LinkProfileCase c;
  c.name = p.describe();
  c.added_delay = link::DelayProfile::points(p.breakpoints(t_end), "--profile");
  c.dropouts = dropouts;
  c.description = "added downlink delay " + c.name;
  for (const sm::Interval& d : dropouts)
    c.description += ", dropout " + format_number(d.start_s) + "-" + format_number(d.end_s) + " s";
  return c;
}

json summary(const sm::Summary& s) { return json{{"mean", s.mean}, {"std", s.std}, {"ci90", s.ci90}, {"n", s.n}}; }

void run(LinkStudyArgs a) {
  a.o.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  a.o.link_timeout_s = link::kDefaultLinkTimeout_s;  // the station's dead-link rule
  if (a.o.runs < 2) throw InputError("--runs", std::to_string(a.o.runs), "must be >= 2 (a standard deviation is reported)");
  const double t_end = task_length_s(a.o.task);
  std::vector<sm::Interval> drops;
  for (const std::string& d : a.dropouts) drops.push_back(parse_dropout(d));
  std::vector<sm::LinkProfileCase> cases;
  if (a.profiles.empty()) {
    // The examples: a 100 -> 400 ms ramp over the task and
    // satellite-like jumps between 100 and 400 ms every 7.5 s; a constant
    // 250 ms as the control; the ramp again with a 2 s and a 0.2 s dropout.
    cases.push_back(profile_case("0.25", t_end, drops));
    cases.push_back(profile_case("ramp:0.1:0.4:" + format_number(t_end), t_end, drops));
    cases.push_back(profile_case("square:0.1:0.4:15", t_end, drops));
    std::vector<sm::Interval> with = drops;
    with.push_back({20.0, 22.0});
    with.push_back({30.0, 30.2});
    cases.push_back(profile_case("ramp:0.1:0.4:" + format_number(t_end), t_end, with));
  } else {
    for (const std::string& p : a.profiles) cases.push_back(profile_case(p, t_end, drops));
  }
  const sm::LinkStudy st = sm::run_link_study(a.o, cases);
  if (a.json) {
    json rows = json::array();
    for (const sm::LinkStudyRow& r : st.rows) {
      json res = json::array(), gaps = json::array();
      for (const sm::Interval& d : r.profile.dropouts) gaps.push_back(json{{"start_s", d.start_s}, {"end_s", d.end_s}});
      for (const sm::LinkPolicyResult& p : r.policies) {
        res.push_back(json{{"policy", p.policy},
                           {"fixed_horizon_ms", std::isfinite(p.fixed_horizon_s) ? json(1e3 * p.fixed_horizon_s) : json(nullptr)},
                           {"rmste_deg", summary(p.summary.rmste_deg)},
                           {"rmsde_deg", summary(p.summary.rmsde_deg)},
                           {"rms_baseline_error_deg", summary(p.baseline_error_deg)},
                           {"pct_desired", summary(p.summary.pct_desired)},
                           {"pct_adequate", summary(p.summary.pct_adequate)},
                           {"pio_runs", p.summary.pio_runs},
                           {"diverged_runs", p.summary.diverged_runs},
                           {"horizon_mean_ms", summary(p.horizon_mean_ms)},
                           {"horizon_rms_error_ms", summary(p.horizon_rms_error_ms)},
                           {"link_lost_s", summary(p.lost_s)},
                           {"link_losses", summary(p.losses)},
                           {"stale_frames", summary(p.stale_frames)}});
      }
      rows.push_back(json{{"name", r.profile.name},
                          {"description", r.profile.description},
                          {"mean_delay_ms", 1e3 * r.mean_delay_s},
                          {"max_delay_ms", 1e3 * r.max_delay_s},
                          {"dropouts", gaps},
                          {"results", res}});
    }
    print_json(json{{"study", "variable link delay: none / fixed / tracking / oracle horizon (issue 7 item 8)"},
                    {"aircraft", st.aircraft},
                    {"compensator", st.compensator},
                    {"task", json{{"label", st.task_label}, {"synthetic", st.task_synthetic}}},
                    {"pilot", json{{"model", sm::to_string(st.pilot.kind)}, {"gain", st.pilot.gain}, {"lead_s", st.pilot.lead_s},
                                   {"lag_s", st.pilot.lag_s}, {"delay_s", st.pilot.delay_s}}},
                    {"runs", st.runs},
                    {"seed", st.seed},
                    {"uplink_s", st.uplink_s},
                    {"downlink_s", st.downlink_s},
                    {"link_timeout_s", a.o.link_timeout_s},
                    {"horizon_offset_s", a.o.horizon_offset_s},
                    {"policies", sm::link_study_policies()},
                    {"profiles", rows},
                    {"units", "RMS tracking error, deg"},
                    {"assumptions", st.assumptions}});
    return;
  }
  std::printf("reckon reproduce link: variable link delay, %d runs per cell, seed %llu\n", st.runs,
              static_cast<unsigned long long>(st.seed));
  std::printf("aircraft %s, predictor %s\ntask: %s%s\n", st.aircraft.c_str(), st.compensator.c_str(), st.task_label.c_str(),
              st.task_synthetic ? " [SYNTHETIC]" : "");
  for (const sm::LinkStudyRow& r : st.rows) {
    std::printf("\n%s (mean %.0f ms, max %.0f ms)\n", r.profile.description.c_str(), 1e3 * r.mean_delay_s, 1e3 * r.max_delay_s);
    std::printf("  %-9s %19s %7s %19s %17s %9s %9s %11s %7s %4s\n", "policy", "RMSTE deg +-ci90", "std", "baseline-shift +-ci90",
                "RMSDE deg +-ci90", "%desired", "%adequate", "horizon ms", "lost s", "PIO");
    for (const sm::LinkPolicyResult& p : r.policies)
      std::printf("  %-9s %11.3f +- %5.3f %7.3f %12.3f +- %5.3f %10.3f +- %5.3f %9.1f %9.1f %11.1f %7.2f %4d\n", p.policy.c_str(),
                  p.summary.rmste_deg.mean, p.summary.rmste_deg.ci90, p.summary.rmste_deg.std, p.baseline_error_deg.mean,
                  p.baseline_error_deg.ci90, p.summary.rmsde_deg.mean, p.summary.rmsde_deg.ci90, p.summary.pct_desired.mean,
                  p.summary.pct_adequate.mean, p.horizon_mean_ms.mean, p.lost_s.mean, p.summary.pio_runs);
  }
  std::printf("\nassumptions:\n");
  for (const auto& s : st.assumptions) std::printf("  - %s\n", s.c_str());
}

}  // namespace

void register_link_study_commands(CLI::App& app) {
  auto args = std::make_shared<LinkStudyArgs>();
  auto* c = reproduce_parent(app)->add_subcommand("link", "RMSTE under a time-varying link delay: none / fixed / tracking / oracle horizon");
  c->add_option("--runs", args->o.runs, "Monte Carlo runs per cell (20)");
  c->add_option("--seed", args->o.seed, "seed (1)");
  c->add_option("--threads", args->threads, "worker threads (default: all cores)");
  c->add_option("--compensator", args->o.compensator, "predictor spec (kalman:measure=alpha-q-theta-kalman,deadband=on)");
  c->add_option("--profile", args->profiles,
                "added delay profile, repeatable: S | ramp:D0:D1:T | steps:T=D,... | square:LOW:HIGH:PERIOD (default: the study's four)");
  c->add_option("--dropout", args->dropouts, "telemetry dropout START:END s, repeatable (applied to every profile)");
  c->add_option("--latency-noise", args->o.latency_noise_s, "std of each latency measurement, s (0.002)");
  c->add_option("--horizon-offset", args->o.horizon_offset_s, "added to every policy's horizon, s (0; 0.183 predicts over the baseline too)");
  c->add_flag("--json", args->json, "print one JSON document");
  c->callback([args] { run(*args); });
}

}  // namespace reckon::cli
