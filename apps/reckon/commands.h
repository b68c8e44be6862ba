#pragma once
// One register function per command family; each lives in its own cmd_*.cc.
#include <CLI/CLI.hpp>

namespace reckon::cli {
void register_model_commands(CLI::App& app);  // model list|show, freq, predictor
void register_lti_commands(CLI::App& app);    // lti c2d|kalman|step
void register_link_commands(CLI::App& app);   // link listen|send|relay|messages
void register_stats_commands(CLI::App& app);  // stats describe|ttest|chi2|rsm, reproduce stats
void register_hq_commands(CLI::App& app);     // hq bandwidth|neal-smith|ocm, reproduce hq
void register_design_commands(CLI::App& app);  // design lead-lag|velocity|predictor|kalman-predictor|washout|sensitivity
void register_sim_commands(CLI::App& app);     // simulate, sweep [merge], reproduce sim
void register_link_study_commands(CLI::App& app);  // reproduce link
void register_record_commands(CLI::App& app);      // record list|export|check
void register_identify_commands(CLI::App& app);    // identify loes|derivatives
void register_study_commands(CLI::App& app);       // study [merge]
void register_reproduce_all_command(CLI::App& app);  // reproduce all
}  // namespace reckon::cli
