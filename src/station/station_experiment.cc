#include "station/station_experiment.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/input_file.h"
#include "sim/identification_input.h"
#include "studies/sim_pilots.h"

namespace reckon::station {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string task_file_name(const std::string& task) {
  std::string t = task;
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return "mil1797a-" + t;
}
}  // namespace

std::string experiment_toml(const StationOptions& o) {
  std::ostringstream s;
  s.precision(17);
  s << "# written by reckon-station: the experiment of this pass\n";
  s << "name = " << quoted("station " + o.task) << "\n";
  if (!o.model_file.empty()) s << "aircraft_file = " << quoted(std::filesystem::absolute(o.model_file).string()) << "\n";
  else s << "aircraft = " << quoted(o.aircraft) << "\n";
  s << "seed = " << o.seed << "\nruns = " << o.passes << "\n";
  if (o.duration_s > 0) s << "duration_s = " << o.duration_s << "\n";
  s << "\n[delays]\nadditional_s = " << o.delay_s << "\nmode = \"frames\"\n";
  s << "\n[rates]\nstick_hz = " << o.stick_hz << "\ndisplay_hz = " << o.display_hz << "\n";
  // An identification input flies open loop in place of the pilot (no [pilot]).
  if (!o.input.empty()) s << "\n" << sim::input_toml(sim::parse_identification_input(o.input, "--input"));
  else if (o.pilot == "neal-smith") s << "\n[pilot]\nmodel = \"neal_smith\"\nfrom = \"analysis\"\n";
  else if (o.pilot == "ocm") s << "\n[pilot]\nmodel = \"ocm\"\n";
  else s << "\n[pilot]\nmodel = \"crossover\"\nomega_c_rad_s = " << o.crossover_rad_s << "\ndelay_s = 0.25\nneuromuscular_s = 0.1\n";
  s << "\n[task]\nname = " << quoted(task_file_name(o.task)) << "\n";
  if (o.sigma_w_ft_s > 0) s << "\n[turbulence]\nmodel = \"von_karman_5_1\"\nsigma_w_ft_s = " << o.sigma_w_ft_s << "\n";
  if (!o.compensator.empty() && o.compensator != "none") s << "\n[compensator]\nspec = " << quoted(o.compensator) << "\n";
  return s.str();
}

StationExperiment station_experiment(const StationOptions& o) {
  StationExperiment out;
  if (!o.experiment_file.empty()) {
    out.toml = read_input_file("--experiment", o.experiment_file);
    const auto dir = std::filesystem::absolute(o.experiment_file).parent_path();
    out.experiment = sim::parse_experiment(out.toml, dir, o.experiment_file, studies::sim_pilot_resolver());
  } else {
    out.toml = experiment_toml(o);
    out.experiment = sim::parse_experiment(out.toml, std::filesystem::current_path(), "reckon-station flags", studies::sim_pilot_resolver());
  }
  return out;
}

}  // namespace reckon::station
