#pragma once
// JSON of simulation results, shared by `simulate`, `sweep`, `sweep merge`
// (which reads sweep's documents back) and `reproduce sim`: the experiment
// header, the pilot as flown, one delay point's Monte Carlo summary, and the
// Section 5.5 reproduction.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/experiment.h"
#include "sim/metrics.h"
#include "sim/monte_carlo.h"
#include "sim/reproduce.h"

namespace reckon::studies {

nlohmann::json summary_json(const sim::Summary& s);  // mean, std, ci90, n
nlohmann::json pilot_json(const sim::LoopConfig& c);
nlohmann::json task_json(const sim::Task& t);
// One delay point: delays, RMSTE/RMSDE summaries, desired/adequate, PIO runs.
nlohmann::json point_json(const sim::PointResult& r, const sim::LoopConfig& c);
// What identifies a run: experiment, file, aircraft, seed, compensator, task,
// pilot, turbulence (sweep merge refuses shards whose headers differ).
nlohmann::json experiment_header(const sim::Experiment& e);

// reckon reproduce sim's document: the variants against the published
// tables, the pilot and its margins, and the plot files written.
nlohmann::json reproduction_json(const sim::Reproduction& r, const std::string& plots_dir,
                                 const std::vector<std::string>& plot_files);

}  // namespace reckon::studies
