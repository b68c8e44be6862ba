#pragma once
// The one way a compensator is built: make_compensator(typed spec, context).
// The text grammar (spec_grammar.h) only produces the spec; every command,
// the batch simulation and the station call this factory.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "airframe/aircraft.h"
#include "compensate/compensator.h"
#include "compensate/compensator_spec.h"
#include "lti/state_space.h"

namespace reckon::compensate {

// A predictor's own model: an aircraft TOML's pilot_model() or a state-space
// JSON (model=FILE), or one built in memory (SpecContext::predictor_model).
struct LoadedPredictorModel {
  lti::StateSpace sys;
  std::optional<airframe::Aircraft> aircraft;
};

struct SpecContext {
  // The aircraft model being compensated (stick -> theta, pilot's sign,
  // baseline delay), e.g. cli::LoadedModel::sys. The predictor's model
  // unless model=FILE.
  lti::StateSpace plant;
  // The aircraft when known (kalman needs it for the gust input; deadband
  // and limits come from it).
  std::optional<airframe::Aircraft> aircraft;
  // Relative model=FILE and ss:FILE paths are resolved here (empty: the
  // current directory).
  std::filesystem::path base_dir;
  // The predictor's model when it is neither `plant` nor in a file: a model
  // perturbed in memory (the robustness studies, Section 3.3.3.1). Used as
  // model=FILE is, and model=FILE overrides it; spec() then shows
  // model=<predictor_model_label>, a name and not a file.
  std::optional<LoadedPredictorModel> predictor_model = std::nullopt;  // initialised: brace-init callers may omit it
  std::string predictor_model_label = "in-memory";
};

// Validates `spec` (compensator_spec.h), loads its files and builds the
// design. InputError in the scheme of compensator_spec.h. A design with an
// explicit delay is checked now; delay=auto is checked at use.
std::unique_ptr<Compensator> make_compensator(const CompensatorSpec& spec, const SpecContext& context);

// Loads a model=FILE: an aircraft TOML (its pilot_model()) or a state-space
// JSON. InputError naming `field` when it cannot be read.
LoadedPredictorModel load_predictor_model(const std::filesystem::path& path, const std::string& field);

}  // namespace reckon::compensate
