#pragma once
// --aircraft NAME | --model FILE, shared by every analysis command.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "airframe/aircraft.h"
#include "lti/state_space.h"

namespace reckon::cli {

struct ModelOptions {
  std::string aircraft;    // catalogue name, optionally name:mode
  std::string model_file;  // aircraft TOML or state-space JSON
  // Registers both options, mutually exclusive. `required`: one must be given.
  void add_to(CLI::App* cmd, bool required = true);
};

struct LoadedModel {
  std::string name;
  // The model the analysis uses: for an aircraft, pilot_model() (theta per
  // aft stick, pilot's sign, baseline delay included); for a JSON file, the
  // system as written.
  lti::StateSpace sys;
  std::optional<airframe::Aircraft> aircraft;
};

// Throws InputError when neither or both are given, for unknown aircraft and
// for files that cannot be read or parsed.
LoadedModel load_model(const ModelOptions& opts);

}  // namespace reckon::cli
