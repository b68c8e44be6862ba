#pragma once
// Time histories as files: one run's samples as CSV (`simulate --csv`), and
// the thesis's Figures 3.39-3.43 / 3.73-3.83 style study of the VRA 105 KIAS
// landing configuration (`reproduce sim --plots`).
#include <string>
#include <vector>

#include "sim/engine.h"
#include "sim/task.h"

namespace reckon::studies {

// t_s, theta_T_deg, theta_D_deg, theta_pred_deg, stick, elevator_deg,
// gust_ft_s, theta_deg, alpha_deg, q_deg_s; a first comment line names the task.
// InputError "time_history.path" when the file cannot be written.
void write_time_history_csv(const std::string& path, const sim::TimeHistory& h, const sim::Task& task);

// vra-105, a 10 deg smoothed step and a 17.5 ft/s 1 - cos gust, at 100-400
// ms, uncompensated and with the full-state predictor, flown by a crossover
// pilot: one CSV per case and plots.gp in `dir`, drawn to PNG by gnuplot
// (plot/gnuplot.h). Returns the files, relative to `dir`; when gnuplot is
// missing or fails, the last entry says so and the PNGs are absent.
std::vector<std::string> write_vra_time_histories(const std::string& dir, int stick_hz);

}  // namespace reckon::studies
