// The compensator hook: compensate::DiscreteCompensator, the very object the
// station runs (DESIGN.md, "the one idea"), built from the spec grammar.
#include <memory>

#include "common/error.h"
#include "compensate/spec.h"
#include "sim/experiment.h"

namespace reckon::sim {

namespace {

CompensatorHook hook_for(const std::string& spec, const compensate::SpecContext& ctx) {
  std::shared_ptr<const compensate::Compensator> comp;
  try {
    comp = compensate::parse_compensator_spec(spec, ctx);
  } catch (const InputError& e) {
    // The experiment file's field is compensator.spec; keep compensate's words.
    throw InputError("compensator.spec", spec, e.what());
  }
  CompensatorHook hook;
  hook.spec = comp->spec();
  hook.make = [comp](double frame_s, double additional_s) { return comp->discretise(frame_s, additional_s); };
  hook.compensated_delay_s = [comp](double additional_s) { return comp->compensated_delay_s(additional_s); };
  hook.pilot_view = [comp](const lti::StateSpace& plant, double additional_s) { return comp->pilot_view(plant, additional_s); };
  return hook;
}

compensate::SpecContext context_for(const airframe::Aircraft& aircraft, const std::filesystem::path& base_dir) {
  compensate::SpecContext ctx;
  ctx.plant = aircraft.pilot_model();
  ctx.aircraft = aircraft;
  ctx.base_dir = base_dir;
  return ctx;
}

}  // namespace

CompensatorHook make_compensator_hook(const std::string& spec, const airframe::Aircraft& aircraft,
                                      const std::filesystem::path& base_dir) {
  return hook_for(spec, context_for(aircraft, base_dir));
}

CompensatorHook make_compensator_hook(const std::string& spec, const airframe::Aircraft& aircraft,
                                      const std::filesystem::path& base_dir,
                                      const compensate::LoadedPredictorModel& predictor_model,
                                      const std::string& predictor_model_label) {
  compensate::SpecContext ctx = context_for(aircraft, base_dir);
  ctx.predictor_model = predictor_model;
  ctx.predictor_model_label = predictor_model_label;
  return hook_for(spec, ctx);
}

}  // namespace reckon::sim
