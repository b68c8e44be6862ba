#pragma once
// The figures flying-qualities engineers read, drawn from the commands' own
// JSON documents through plot::Figure (SVG and PNG): Bode with the exact
// delay and Nichols, simulated RMSTE/RMSDE with confidence intervals, a
// pass's time histories, ratings against delay. `reckon study`'s report and
// the --plot DIR option of `reckon hq`, `simulate` and `sweep` share them.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "plot/chart.h"
#include "sim/engine.h"
#include "studies/hq_loop.h"

namespace reckon::studies {

namespace fig {
// Small builders for plot::Figure from JSON (null -> NaN, a gap).
double num(const nlohmann::json& v);
std::vector<double> as_vector(const nlohmann::json& a, double scale = 1.0);
std::vector<double> column(const nlohmann::json& points, const std::string& key);
std::string colour(std::size_t i);  // one per loop, the same in every figure
plot::Panel panel(const std::string& xlabel, const std::string& ylabel, bool log_x = false);
plot::Series series(const std::string& label, std::vector<double> x, std::vector<double> y, std::vector<double> y_error,
                    const std::string& style, const std::string& dash, const std::string& colour, double width = 2.0);
}  // namespace fig

using Files = std::vector<std::filesystem::path>;

// bode.{svg,png} and nichols.{svg,png}: each entry a label and
// {"w_rad_s", "mag_db", "phase_deg"}.
Files write_bode_and_nichols(const std::filesystem::path& dir, const std::string& title,
                             const std::vector<std::pair<std::string, nlohmann::json>>& bodes);
// RMSTE and RMSDE against added delay with 90 % CI bars; each entry a label
// and sweep's points (point_json).
Files write_rms_figure(const std::filesystem::path& dir, const std::string& stem, const std::string& title,
                       const std::vector<std::pair<std::string, nlohmann::json>>& points);
// theta_T, theta_D, theta_pred and the stick of one pass (time_history_json).
Files write_time_history_figure(const std::filesystem::path& dir, const std::string& stem, const std::string& title,
                                const nlohmann::json& history);
// One pass as {"additional_delay_s", "t_s", "theta_T_deg", "theta_D_deg",
// "theta_pred_deg", "stick"}, decimated to about 30 Hz.
nlohmann::json time_history_json(const sim::TimeHistory& h, double additional_delay_s);

// `reckon hq CRITERION --plot DIR`: Bode and Nichols of the loop at each
// delay of the document, the criterion's chart (Bandwidth: omega_BW against
// tau_p with the Level boundaries; Neal-Smith: compensation against
// resonance) and its rating against delay. `doc` is the command's document.
Files write_hq_plots(const std::filesystem::path& dir, const HqLoop& loop, const nlohmann::json& doc);
// `reckon sweep --plot DIR` (RMSTE/RMSDE against delay) and `reckon
// simulate --plot DIR` (the first run's time history).
Files write_sweep_plots(const std::filesystem::path& dir, const nlohmann::json& doc);
Files write_simulate_plots(const std::filesystem::path& dir, const std::string& title, const sim::TimeHistory& h,
                           double additional_delay_s);

}  // namespace reckon::studies
