#pragma once
// The system a handling-qualities criterion analyses: what the pilot sees
// per unit of his output (a DelayedSystem), for a model and a compensator
// spec, at any additional delay. `reckon hq ...`, `reckon reproduce hq`
// and the robustness study (studies/sensitivity.h) all build it here.
#include <functional>
#include <optional>
#include <string>

#include "compensate/spec.h"
#include "lti/delayed_system.h"
#include "studies/model_source.h"

namespace reckon::studies {

// The system a criterion analyses at one additional delay, plus its name.
struct HqLoop {
  std::string name;
  double model_delay_s = 0.0;  // the model's own (baseline) delay
  std::string compensator;     // canonical spec, empty when none
  airframe::InputSign input_sign;  // the model's (LoadedModel::input_sign)
  std::function<lti::DelayedSystem(double additional_delay_s)> at;
};

// Compensator specs: src/compensate's grammar (compensate/spec_grammar.h,
// e.g. predictor:delay=0.2, leadlag:method=crane,wc=3.5,delay=0.2, and the
// plain blocks tf:num=B0,B1,..;den=A0,A1,.. and ss:FILE.json in front of the
// plant), analysed through Compensator::pilot_view(); simulate and the
// station read the same grammar.
// `predictor_model`: build a predictor, observer or kalman spec from this
// model instead of m's (a perturbed model in memory, as model=FILE does from
// a file; the robustness study); ignored by the other kinds.
// InputError naming "compensator" (or "compensator.num", ".den") for a
// malformed block; compensate's errors for its grammar.
HqLoop make_loop(const LoadedModel& m, const std::string& compensator_spec,
                 const std::optional<compensate::LoadedPredictorModel>& predictor_model = std::nullopt,
                 const std::string& predictor_model_label = "in-memory");

}  // namespace reckon::studies
