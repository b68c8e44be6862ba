#pragma once
// Options shared by the `reckon hq` commands and `reckon reproduce hq`:
// the model, the delays, the compensator, and the system each criterion
// reads (what the pilot sees per unit of his output, a DelayedSystem).
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compensate/spec.h"
#include "lti/delayed_system.h"
#include "model_input.h"

namespace reckon::cli {

struct HqInput {
  ModelOptions model;
  std::string delay_text;   // --delay S
  std::string delays_text;  // --delays START:STOP:STEP
  std::string compensator;  // --compensator SPEC
  bool json = false;

  void add_to(CLI::App* cmd);
  // The additional delays asked for (default: 0). InputError for both/none
  // malformed or negative values.
  std::vector<double> delays() const;
};

// The system a criterion analyses at one additional delay, plus its name.
struct HqLoop {
  std::string name;
  double model_delay_s = 0.0;  // the model's own (baseline) delay
  std::string compensator;     // canonical spec, empty when none
  std::function<lti::DelayedSystem(double additional_delay_s)> at;
};

// Compensator specs: src/compensate's grammar (compensate/spec.h, e.g.
// predictor:delay=0.2, leadlag:method=crane,wc=3.5,delay=0.2), analysed
// through Compensator::pilot_view(); and two plain blocks in series in front
// of the plant:
//   tf:num=B0,B1,...;den=A0,A1,...   a delay-free SISO transfer function
//                                    (descending powers)
//   ss:FILE.json                     a delay-free state-space JSON block
// `predictor_model`: build a predictor, observer or kalman spec from this
// model instead of m's (a perturbed model in memory, as model=FILE does from
// a file; `reckon design sensitivity`); ignored by the other kinds.
HqLoop make_loop(const LoadedModel& m, const std::string& compensator_spec,
                 const std::optional<compensate::LoadedPredictorModel>& predictor_model = std::nullopt,
                 const std::string& predictor_model_label = "in-memory");

}  // namespace reckon::cli
