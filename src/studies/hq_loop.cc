#include "studies/hq_loop.h"

#include <memory>

#include "common/error.h"
#include "compensate/spec.h"

namespace reckon::studies {

HqLoop make_loop(const LoadedModel& m, const std::string& spec,
                 const std::optional<compensate::LoadedPredictorModel>& predictor_model, const std::string& label) {
  HqLoop loop;
  loop.name = m.name;
  loop.model_delay_s = m.sys.delay_s();
  loop.input_sign = m.input_sign;
  const lti::StateSpace plant = m.sys.n_inputs() == 1 && m.sys.n_outputs() == 1 ? m.sys : m.sys.siso(0, 0);
  if (spec.empty() || spec == "none") {
    loop.at = [plant](double d) { return lti::DelayedSystem(plant, d); };
    return loop;
  }
  // src/compensate's grammar (spec.h), tf:/ss: blocks included: the criteria
  // read the compensator's pilot_view(), what the pilot sees per unit of his output.
  compensate::SpecContext context;
  context.plant = plant;
  context.aircraft = m.aircraft;
  context.predictor_model = predictor_model;
  context.predictor_model_label = label;
  std::shared_ptr<const compensate::Compensator> comp = compensate::parse_compensator_spec(spec, context);
  loop.compensator = comp->spec();
  loop.at = [plant, comp](double d) { return comp->pilot_view(plant, d); };
  return loop;
}

}  // namespace reckon::studies
