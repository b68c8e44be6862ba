#pragma once
// The model an analysis reads: a built-in aircraft by name, or a file (an
// aircraft TOML with stability derivatives, or a state-space JSON). Every
// front end (the CLI's --aircraft/--model, a station, a script) loads it
// here, so a model means the same thing everywhere.
#include <optional>
#include <string>

#include "airframe/aircraft.h"
#include "lti/state_space.h"

namespace reckon::studies {

struct ModelSource {
  std::string aircraft;    // catalogue name, optionally name:mode
  std::string model_file;  // aircraft TOML or state-space JSON
};

struct LoadedModel {
  std::string name;
  // The model the analysis uses: for an aircraft, pilot_model() (theta per
  // aft stick, pilot's sign, baseline delay included); for a JSON file, the
  // system as written.
  lti::StateSpace sys;
  std::optional<airframe::Aircraft> aircraft;
};

// InputError "model_source" when neither or both are given; the loaders'
// errors for unknown aircraft and files that cannot be read or parsed.
LoadedModel load_model(const ModelSource& source);

}  // namespace reckon::studies
