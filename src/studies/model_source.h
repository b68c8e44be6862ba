#pragma once
// The model an analysis reads: a built-in aircraft by name, or a file (an
// aircraft TOML with stability derivatives, or a state-space JSON). Every
// front end (the CLI's --aircraft/--model, a station, a script) loads it
// here, so a model means the same thing everywhere.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "airframe/aircraft.h"
#include "airframe/input_sign.h"
#include "lti/state_space.h"

namespace reckon::studies {

struct ModelSource {
  std::string aircraft;    // catalogue name, optionally name:mode
  std::string model_file;  // aircraft TOML or state-space JSON
  // Read a state-space JSON exactly as written, with no sign detection: the
  // generic linear-systems tools (reckon lti, model show, freq), which are
  // not about a pilot's input. Criteria, design and studies leave it false.
  bool as_written = false;
};

struct LoadedModel {
  std::string name;
  // The model the analysis uses, always in the pilot's sign
  // (airframe/input_sign.h): for an aircraft, pilot_model() (theta per aft
  // stick, baseline delay included); for a JSON file, the system as written
  // with its first input negated when the file is in body axes.
  lti::StateSpace sys;
  std::optional<airframe::Aircraft> aircraft;
  // The file's convention and whether its input was negated (for an
  // aircraft, its elevator derivatives: Aircraft::input_sign).
  airframe::InputSign input_sign;
};

// InputError "model_source" when neither or both are given; the loaders'
// errors for unknown aircraft and files that cannot be read or parsed;
// InputError "sign" when a JSON file states no convention and the sign of its
// channel (0, 0) cannot be decided (airframe::low_frequency_sign).
LoadedModel load_model(const ModelSource& source);

// A state-space JSON document as a model: "sign" stated or detected, the
// first input negated for body axes. `source` names it in errors.
LoadedModel model_from_json(const nlohmann::json& doc, const std::string& source);

// The keys every output that reads a model carries: "input_sign" (+1 or -1),
// "sign_convention" ("pilot" or "body", the file's) and "sign_from"
// ("file" or "detected").
void add_sign_keys(nlohmann::json& doc, const airframe::InputSign& s);
// One line for text output when the input was negated, else empty.
std::string sign_note(const airframe::InputSign& s);

}  // namespace reckon::studies
