// reckon reproduce link (issue 7 item 8): the flags and the table of
// studies::reproduce_link (studies/reproduce_link.h).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "common/number.h"
#include "studies/reproduce_link.h"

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

sm::Interval parse_dropout(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw InputError("--dropout", text, "expected START:END in seconds, e.g. 20:22");
  const auto s = to_finite_number(std::string_view(text).substr(0, colon));
  const auto e = to_finite_number(std::string_view(text).substr(colon + 1));
  if (!s || !e) throw InputError("--dropout", text, "expected START:END in seconds, e.g. 20:22");
  if (!(*e > *s) || *s < 0) throw InputError("--dropout", text, "needs 0 <= START < END, finite");
  return {*s, *e};
}

void run(LinkStudyArgs a) {
  studies::LinkReproductionOptions o;
  o.study = a.o;
  o.study.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.profiles = a.profiles;
  for (const std::string& d : a.dropouts) o.dropouts.push_back(parse_dropout(d));
  const studies::LinkReproduction rep = studies::reproduce_link(o);
  if (a.json) return print_json(studies::link_reproduction_json(rep));
  const sm::LinkStudy& st = rep.result;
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
