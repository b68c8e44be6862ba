#pragma once
// The experiment the station flies, as `reckon simulate` reads it: the
// station's flags become the text of an experiment TOML, parsed by sim's own
// parser (sim/experiment.h), so a headless pass and `reckon simulate` of
// that file are the same experiment by construction (issue 13 item 7).
#include <string>

#include "sim/experiment.h"
#include "station/station_options.h"

namespace reckon::station {

struct StationExperiment {
  std::string toml;  // the experiment file's text (`reckon simulate` takes it)
  sim::Experiment experiment;
};

// From --experiment FILE, or built from the flags. A person at the stick
// (no --pilot) still gets the crossover model in the loop: its stick is
// replaced by the person's, and it is recorded as the model's prediction.
// InputError naming the flag or the experiment field.
StationExperiment station_experiment(const StationOptions& o);

// The text of the experiment for the flags (exposed for the tests).
std::string experiment_toml(const StationOptions& o);

}  // namespace reckon::station
