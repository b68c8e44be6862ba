#include "studies/time_histories.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "common/output_file.h"
#include "plot/gnuplot.h"
#include "sim/experiment.h"

namespace reckon::studies {

namespace sm = reckon::sim;

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

// The loop of one case: crossover pilot (omega_c 2.5 rad/s, 0.25 s), the
// additional delay interpolated, no uplink/downlink delay.
sm::LoopConfig vra_case(const std::string& kind, const std::string& comp, double delay_s, int stick_hz) {
  sm::LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("vra-105");
  c.rates.stick_hz = stick_hz;
  c.delays.uplink_s = 0;
  c.delays.downlink_s = 0;
  c.delays.additional_s = delay_s;
  c.delays.mode = sm::AdditionalDelayMode::interpolated;
  c.pilot.kind = sm::PilotKind::crossover;
  c.pilot.omega_c_rad_s = 2.5;
  c.pilot.delay_s = 0.25;
  c.pilot = sm::resolve_pilot(c.pilot, c.aircraft.pilot_model());
  if (kind == "tracking") {
    c.task = sm::smoothed_step_task(10 * std::numbers::pi / 180, 3.5, 1.0, 10.0);
  } else {
    c.task = sm::gust_rejection_task(10.0);
    c.gust.peak_m_s = 17.5 * 0.3048;
    c.gust.start_s = 1.0;
    c.gust.omega_rad_s = 3.5;
  }
  if (comp != "none") c.compensator = sm::make_compensator_hook(comp, c.aircraft, {});
  return c;
}
}  // namespace

void write_time_history_csv(const std::string& path, const sm::TimeHistory& h, const sm::Task& task) {
  std::ofstream out = open_output_file("time_history.path", path);
  out << "# task: " << task.label << (task.synthetic ? " (synthetic)" : "") << "\n";
  out << "t_s,theta_T_deg,theta_D_deg,theta_pred_deg,stick,elevator_deg,gust_ft_s,theta_deg,alpha_deg,q_deg_s,nz_g\n";
  out.precision(10);
  for (std::size_t k = 0; k < h.t.size(); ++k)
    out << h.t[k] << "," << h.theta_T[k] * kDeg << "," << h.theta_D[k] * kDeg << "," << h.theta_shown[k] * kDeg << ","
        << h.stick[k] << "," << h.elevator[k] * kDeg << "," << h.gust[k] / 0.3048 << "," << h.theta[k] * kDeg << ","
        << h.alpha[k] * kDeg << "," << h.q[k] * kDeg << "," << h.nz[k] << "\n";
  close_output_file(out, "time_history.path", path);
}

std::vector<std::string> write_vra_time_histories(const std::string& dir, int stick_hz) {
  make_output_folder("--plots", dir);
  std::vector<std::string> files;
  const double delays[] = {0.1, 0.2, 0.3, 0.4};
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,600\nset datafile separator ','\nset key left top\nset grid\n";
  for (const std::string kind : {"tracking", "gust"}) {
    for (const std::string comp : {"none", "predictor"}) {
      const std::string png = kind + "_" + comp + ".png";
      gp << "set output '" << png << "'\nset title 'vra-105, " << kind << ", compensator " << comp
         << "'\nset xlabel 't (s)'\nset ylabel 'theta (deg)'\nplot ";
      bool first = true;
      for (double d : delays) {
        const sm::LoopConfig c = vra_case(kind, comp, d, stick_hz);
        sm::Simulation sim(c);
        sm::TimeHistory h;
        sim.run(1, &h);
        const std::string name = kind + "_" + comp + "_" + std::to_string(static_cast<int>(std::lround(d * 1000))) + "ms.csv";
        write_time_history_csv((std::filesystem::path(dir) / name).string(), h, c.task);
        files.push_back(name);
        if (first && kind == "tracking") gp << "'" << name << "' using 1:2 with lines title 'theta_T', ";
        gp << (first ? "" : ", ") << "'" << name << "' using 1:8 with lines title '" << d * 1000 << " ms'";
        first = false;
      }
      gp << "\n";
      files.push_back(png);
    }
  }
  // The script stays beside the data (to re-run by hand); gnuplot reads it
  // on stdin in `dir`, where its relative file names resolve.
  write_output_file("--plots", (std::filesystem::path(dir) / "plots.gp").string(), gp.str());
  if (!plot::run_gnuplot(gp.str(), dir).ok()) files.push_back("(gnuplot not run: plots.gp written)");
  return files;
}

}  // namespace reckon::studies
