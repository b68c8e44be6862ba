#pragma once
// --compensator SPEC: text -> a Compensator (compensator.h).
//
// Grammar
//   SPEC    := STAGE ( '+' 'washout:tau=' SECONDS )?
//   STAGE   := KIND ( ':' KEY '=' VALUE ( ',' KEY '=' VALUE )* )?
//   KIND    := none | leadlag | velocity | predictor | observer | kalman | washout
// Keys (all optional; `delay` defaults to auto = the loop's additional delay):
//   leadlag:   method=crane|franklin-powell (fp), wc=RAD_S (3.5), delay=S|auto,
//              pole_limit=RAD_S (70), kd=GAIN (unit gain at wc)
//   velocity:  delay=S|auto, rate=HZ (30), tuning=HZ (2.5)
//   predictor: delay=S|auto, model=FILE (predictor's own model, e.g. a
//              perturbed one; aircraft TOML or state-space JSON), predict=theta|q,
//              deadband=on|off (off), limits=on|off (off), washout=TAU_S
//   observer:  as predictor, plus measure=STATE[/STATE...] (theta), speed=X (4):
//              Luenberger poles at speed x model poles
//   kalman:    measure=alpha-q|alpha-q-theta|theta|alpha-q-theta-kalman (theta),
//              delay, model, deadband, limits, washout as predictor;
//              q=X (0.01, both entries of eq. 5.10), r=A/B/C (1/30, 1/20, 1/30 deg^2)
//   washout:   tau=S (1). Alone: the display washout without a predictor,
//              which leaves the pilot's view unchanged (theta_pred = theta_D).
// `+washout:tau=S` and `washout=S` are the same thing.
// Examples: predictor:delay=0.2   predictor:delay=0.2,model=perturbed.toml
//   leadlag:method=crane,wc=3.5,delay=0.2   kalman:measure=theta,delay=0.2
//   washout:tau=1   predictor+washout:tau=1
//
// Errors: InputError naming the field ("compensator", "compensator.KEY") and
// the offending value: unknown kind or key, a bad number, a missing file, a
// design that cannot be built (e.g. too much lead for one lead/lag stage).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "airframe/aircraft.h"
#include "compensate/compensator.h"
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
  // Relative model=FILE paths are resolved here (empty: current directory).
  std::filesystem::path base_dir;
  // The predictor's model when it is neither `plant` nor in a file: a model
  // perturbed in memory (the robustness studies, Section 3.3.3.1). Used as
  // model=FILE is, and model=FILE overrides it; spec() then shows
  // model=<predictor_model_label>, a name and not a file.
  std::optional<LoadedPredictorModel> predictor_model = std::nullopt;  // initialised: brace-init callers may omit it
  std::string predictor_model_label = "in-memory";
};

// Throws InputError as described above. The design is checked at parse time
// for explicit delays (delay=auto is checked at use).
std::unique_ptr<Compensator> parse_compensator_spec(const std::string& text, const SpecContext& context);

// Loads a model=FILE: an aircraft TOML (its pilot_model()) or a state-space
// JSON. InputError naming `field` when it cannot be read.
LoadedPredictorModel load_predictor_model(const std::filesystem::path& path, const std::string& field);

}  // namespace reckon::compensate
