// reckon simulate | sweep | sweep merge | reproduce sim (issue 5): flags and
// printing; the runs are sim's, the pilots, JSON, shard merge and plots
// studies'.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/progress.h"
#include "sim/experiment.h"
#include "sim/monte_carlo.h"
#include "sim/reproduce.h"
#include "studies/figures.h"
#include "studies/reproduce_sim.h"
#include "studies/sim_json.h"
#include "studies/sim_pilots.h"
#include "studies/sweep_json.h"
#include "studies/time_histories.h"

namespace reckon::cli {

using nlohmann::json;
namespace sm = reckon::sim;
using studies::experiment_header;
using studies::pilot_json;
using studies::point_json;

namespace {


int default_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

struct SimArgs {
  std::string file, csv, plot;
  int threads = 0, runs = 0;
  long long seed = -1;
  bool json = false;
};

void simulate(const SimArgs& a) {
  std::vector<std::string> plot_files;
  sm::Experiment e = sm::load_experiment(a.file, studies::sim_pilot_resolver());
  if (a.runs > 0) e.runs = a.runs;
  if (a.seed >= 0) e.seed = static_cast<std::uint64_t>(a.seed);
  const int threads = a.threads > 0 ? a.threads : default_threads();
  if (!a.csv.empty() || !a.plot.empty()) {
    sm::Simulation sim(e.config);
    sm::TimeHistory h;
    sim.run(sm::derive_seed(e.seed, 0, 0), &h);
    if (!a.csv.empty()) studies::write_time_history_csv(a.csv, h, e.config.task);
    if (!a.plot.empty())
      for (const auto& f : studies::write_simulate_plots(a.plot, e.name + ": first run", h, e.config.delays.additional_s))
        plot_files.push_back(f.string());
  }
  std::vector<sm::PointSpec> pts{{0, e.config}};
  ProgressBar progress("runs", false);
  const auto res = sm::run_points(pts, e.runs, e.seed, threads, [&](long long d, long long t) { progress.update(d, t); });
  json doc = experiment_header(e);
  json p = point_json(res[0], e.config);
  for (auto it = p.begin(); it != p.end(); ++it) doc[it.key()] = it.value();
  if (!a.plot.empty()) doc["plots"] = plot_files;
  require_finite(doc);  // the text below is printed from the same document
  if (a.json) {
    print_json(doc);
    return;
  }
  if (!a.plot.empty()) std::printf("plots: %zu files in %s\n", plot_files.size(), a.plot.c_str());
  std::printf("%s: %d runs, task %s%s, additional delay %.0f ms (total %.0f ms), compensator %s\n", e.name.c_str(),
              e.runs, e.config.task.label.c_str(), e.config.task.synthetic ? " [synthetic]" : "",
              e.config.delays.additional_s * 1000, res[0].total_delay_s * 1000, doc["compensator"].get<std::string>().c_str());
  std::printf("RMSTE %.4f deg (std %.4f, 90%% CI +/- %.4f)  RMSDE %.4f deg  desired %.1f%%  adequate %.1f%%  PIO runs %d\n",
              doc["rmste_deg"]["mean"].get<double>(), doc["rmste_deg"]["std"].get<double>(),
              doc["rmste_deg"]["ci90"].get<double>(), doc["rmsde_deg"]["mean"].get<double>(),
              doc["pct_desired"].get<double>(), doc["pct_adequate"].get<double>(), doc["pio_runs"].get<int>());
}

struct SweepArgs {
  std::string file, delays, shard = "0/1", plot;
  int threads = 0, runs = 0;
  bool json = false;
};

void sweep(const SweepArgs& a) {
  if (a.file.empty()) throw InputError("EXPERIMENT", "(missing)", "reckon sweep EXPERIMENT.toml --delays START:STOP:STEP");
  if (a.delays.empty()) throw InputError("--delays", "(missing)", "give START:STOP:STEP in seconds");
  sm::Experiment e = sm::load_experiment(a.file, studies::sim_pilot_resolver());
  if (a.runs > 0) e.runs = a.runs;
  const std::vector<double> grid = parse_range("--delays", a.delays);
  for (double d : grid)
    if (d < 0) throw InputError("--delays", format_number(d), "delays must be >= 0");
  const auto [index, count] = parse_shard(a.shard);
  std::vector<sm::PointSpec> pts;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(count)) == index)
      pts.push_back({i, sm::config_at_delay(e, grid[i])});
  ProgressBar progress("runs", false);
  const int threads = a.threads > 0 ? a.threads : default_threads();
  const auto res = sm::run_points(pts, e.runs, e.seed, threads, [&](long long d, long long t) { progress.update(d, t); });
  json doc = studies::sweep_json(e, grid, a.delays, index, count, pts, res);
  if (!a.plot.empty()) {
    json files = json::array();
    for (const auto& f : studies::write_sweep_plots(a.plot, doc)) files.push_back(f.string());
    doc["plots"] = files;
  }
  require_finite(doc);  // the text below is printed from the same document
  if (a.json) {
    print_json(doc);
    return;
  }
  if (!a.plot.empty()) std::printf("plots: RMSTE/RMSDE against delay in %s\n", a.plot.c_str());
  std::printf("%s: shard %d/%d, %zu of %zu points, %d runs each; task %s\n", e.name.c_str(), index, count, pts.size(),
              grid.size(), e.runs, e.config.task.label.c_str());
  std::printf("%8s %10s %10s %8s %8s %8s\n", "add_ms", "RMSTE_deg", "RMSDE_deg", "des_%", "adq_%", "PIO");
  for (const auto& p : doc["points"])
    std::printf("%8.1f %10.4f %10.4f %8.1f %8.1f %8d\n", p["additional_delay_ms"].get<double>(),
                p["rmste_deg"]["mean"].get<double>(), p["rmsde_deg"]["mean"].get<double>(), p["pct_desired"].get<double>(),
                p["pct_adequate"].get<double>(), p["pio_runs"].get<int>());
}

void merge(const std::vector<std::string>& files, bool as_json) {
  std::vector<json> docs;
  for (const std::string& f : files) docs.push_back(read_json_file("FILES", f));
  const json out = studies::merge_sweep_shards(docs, files);
  const json& arr = out["points"];
  const std::size_t grid_size = out["grid"]["delays_s"].size();
  const bool complete = out["complete"].get<bool>();
  if (as_json) {
    print_json(out);
    return;
  }
  std::printf("merged %zu files: %zu of %zu points%s\n", files.size(), arr.size(), grid_size,
              complete ? "" : " (incomplete)");
  for (const auto& p : arr)
    std::printf("%8.1f ms  RMSTE %.4f deg  RMSDE %.4f deg  PIO runs %d\n", p["additional_delay_ms"].get<double>(),
                p["rmste_deg"]["mean"].get<double>(), p["rmsde_deg"]["mean"].get<double>(), p["pio_runs"].get<int>());
}


struct ReproArgs {
  sm::ReproduceOptions o;
  std::string data_dir, plots, pilot = "crossover";
  int threads = 0;
  bool json = false, no_extras = false;
};

void print_variant(const sm::ReproVariant& v) {
  std::printf("\nTable %s  %s\n  compensator %s\n", v.table.c_str(), v.name.c_str(), v.spec.c_str());
  if (!v.note.empty()) std::printf("  (%s)\n", v.note.c_str());
  std::printf("  %6s | %9s %9s | %9s %9s | %9s | %s\n", "add_ms", "pub_unc", "ours_unc", "pub_comp", "ours_comp", "RMSDE",
              "PIO runs unc/comp");
  for (const auto& p : v.points) {
    auto f = [](double x) {
      char b[32];
      if (std::isfinite(x)) std::snprintf(b, sizeof b, "%9.4f", x);
      else std::snprintf(b, sizeof b, "%9s", "-");
      return std::string(b);
    };
    std::printf("  %6.0f | %s %9.4f | %s %9.4f | %9.4f | %d/%d\n", p.additional_delay_ms, f(p.published_uncompensated).c_str(),
                p.uncompensated.mean, f(p.published_compensated).c_str(), p.compensated.mean, p.rmsde_compensated.mean,
                p.pio_uncompensated, p.pio_compensated);
  }
}

void reproduce(ReproArgs a) {
  a.o.threads = a.threads > 0 ? a.threads : default_threads();
  a.o.extras = !a.no_extras;
  const sm::Reproduction r = studies::reproduce_sim(a.o, a.pilot, a.data_dir);
  std::vector<std::string> plot_files;
  if (!a.plots.empty()) plot_files = studies::write_vra_time_histories(a.plots, 120);
  const json doc = studies::reproduction_json(r, a.plots, plot_files);
  require_finite(doc);  // a diverged simulation is a numerical failure in text as in JSON
  if (a.json) return print_json(doc);
  std::printf("reckon reproduce sim: thesis Section 5.5 (Tables 5.2-5.5), %d runs per point, seed %llu\n", r.runs,
              static_cast<unsigned long long>(r.seed));
  std::printf("task: %s%s\n", r.task_label.c_str(), r.task_synthetic ? " [SYNTHETIC]" : "");
  if (r.pilot.kind == sm::PilotKind::ocm)
    std::printf("pilot: ocm, delay %.3g s (%s)\n", r.pilot.delay_s, r.pilot.source.c_str());
  else
    std::printf("pilot: %s gain %.4g stick/rad, lead %.3g s, lag %.3g s, delay %.3g s; uncompensated loop margins:\n",
                sm::to_string(r.pilot.kind).c_str(), r.pilot.gain, r.pilot.lead_s, r.pilot.lag_s, r.pilot.delay_s);
  // A margin without its crossover (the loop gain never reaches 1) is "-",
  // as in the JSON's null: never "nan" printed as a number.
  auto num = [](double v, const char* f) {
    if (!std::isfinite(v)) return std::string("-");
    char b[32];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  for (const auto& m : r.margins)
    std::printf("  +%3.0f ms: GM %6s dB at %s rad/s, PM %6s deg at %s rad/s\n", m.additional_delay_ms,
                num(m.gain_margin_db, "%.2f").c_str(), num(m.phase_crossover_rad_s, "%.2f").c_str(),
                num(m.phase_margin_deg, "%.1f").c_str(), num(m.crossover_rad_s, "%.2f").c_str());
  std::printf("RMS tracking error (deg): published vs ours\n");
  for (const auto& v : r.variants) print_variant(v);
  for (const auto& v : r.extras) print_variant(v);
  if (!plot_files.empty()) std::printf("\nplots in %s: %zu files (vra-105 tracking and gust rejection, 100-400 ms)\n", a.plots.c_str(), plot_files.size());
  std::printf("\nassumptions:\n");
  for (const auto& s : r.assumptions) std::printf("  - %s\n", s.c_str());
}

void register_reproduce_sim(CLI::App& parent) {
  auto args = std::make_shared<ReproArgs>();
  auto* c = parent.add_subcommand("sim", "Section 5.5 predictor study, Tables 5.2-5.5, published vs ours");
  c->add_option("--runs", args->o.runs, "Monte Carlo runs per point (20)");
  c->add_option("--seed", args->o.seed, "seed (1)");
  c->add_option("--threads", args->threads, "worker threads (default: all cores)");
  c->add_option("--task", args->o.task, "task file in data/tasks (mil1797a-1a)");
  c->add_option("--pilot", args->pilot, "crossover (default) | neal-smith (hq's Neal-Smith pilot) | ocm (hq's OCM pilot with remnant), chosen on the 183 ms loop");
  c->add_option("--pilot-omega-c", args->o.pilot_omega_c_rad_s, "crossover pilot's crossover, rad/s (1.5)");
  c->add_option("--pilot-delay", args->o.pilot_delay_s, "pilot delay, s (0.25)");
  c->add_option("--sigma-w", args->o.turbulence_sigma_ft_s, "turbulence sigma_w, ft/s (1)");
  c->add_option("--cm-alpha", args->o.cm_alpha_sensitivity_per_deg, "Cm_alpha of the sensitivity row, 1/deg (0.0025)");
  c->add_option("--data-dir", args->data_dir, "folder with t5_2_5_simulation_rms_error.csv");
  c->add_flag("--no-extras", args->no_extras, "only the four tables");
  c->add_option("--plots", args->plots, "also write vra-105 tracking/gust time histories (Figs. 3.39-3.43, 3.73-3.83) here");
  c->add_flag("--json", args->json, "print one JSON document");
  c->callback([args] { reproduce(*args); });
}

}  // namespace

void register_sim_commands(CLI::App& app) {
  {
    auto args = std::make_shared<SimArgs>();
    auto* c = app.add_subcommand("simulate", "fly a pilot model through an experiment file (Monte Carlo)");
    c->add_option("experiment", args->file, "experiment TOML")->required();
    c->add_option("--csv", args->csv, "write the first run's time history");
    c->add_option("--plot", args->plot, "draw the first run's time history (theta_T, theta_D, theta_pred, stick; SVG, PNG) here");
    c->add_option("--threads", args->threads, "worker threads (default: all cores)");
    c->add_option("--runs", args->runs, "override the file's number of runs");
    c->add_option("--seed", args->seed, "override the file's seed");
    c->add_flag("--json", args->json, "print one JSON document");
    c->callback([args] { simulate(*args); });
  }
  {
    auto args = std::make_shared<SweepArgs>();
    auto* c = app.add_subcommand("sweep", "run an experiment over a grid of additional delays (shardable)");
    c->add_option("experiment", args->file, "experiment TOML");
    c->add_option("--delays", args->delays, "additional delays START:STOP:STEP in seconds");
    c->add_option("--threads", args->threads, "worker threads (default: all cores)");
    c->add_option("--runs", args->runs, "override the file's number of runs");
    c->add_option("--shard", args->shard, "I/N: run grid points with index % N == I");
    c->add_option("--plot", args->plot, "draw RMSTE and RMSDE against delay with 90% CIs (SVG, PNG) here");
    c->add_flag("--json", args->json, "print one JSON document");
    auto files = std::make_shared<std::vector<std::string>>();
    auto merge_json = std::make_shared<bool>(false);
    auto* m = c->add_subcommand("merge", "join sweep shard outputs (JSON files)");
    m->add_option("files", *files, "shard outputs of sweep --json")->required();
    m->add_flag("--json", *merge_json, "print one JSON document");
    m->callback([files, merge_json] { merge(*files, *merge_json); });
    c->callback([args, c] {
      if (c->get_subcommands().empty()) sweep(*args);
    });
  }
  register_reproduce_sim(*reproduce_parent(app));
}

}  // namespace reckon::cli
