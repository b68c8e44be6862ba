// The compensator seam filled by compensate::DiscreteCompensator: the very
// object the station runs (DESIGN.md, "the one idea").
#include <memory>

#include "common/error.h"
#include "compensate/spec.h"
#include "sim/experiment.h"

namespace reckon::sim {

namespace {
class CompensateStage final : public DisplayStage {
 public:
  explicit CompensateStage(std::unique_ptr<compensate::DiscreteCompensator> c) : c_(std::move(c)) {}
  double step(const DisplayInput& in) override {
    frame_.stick = in.stick;
    frame_.alpha_delayed_rad = in.alpha_delayed_rad;
    frame_.q_delayed_rad_s = in.q_delayed_rad_s;
    frame_.theta_delayed_rad = in.theta_delayed_rad;
    frame_.fresh = in.fresh;
    return c_->step(frame_).theta_shown_rad;
  }
  void reset() override { c_->reset(); }
  void allow_horizon_changes(double max_horizon_s) override { c_->allow_horizon_changes(max_horizon_s); }
  void set_horizon_s(double tau_s) override { c_->set_horizon_s(tau_s); }

 private:
  std::unique_ptr<compensate::DiscreteCompensator> c_;
  compensate::StationFrame frame_;
};
}  // namespace

bool compensators_available() { return true; }

CompensatorHook make_compensator_hook(const std::string& spec, const airframe::Aircraft& aircraft,
                                      const std::filesystem::path& base_dir) {
  compensate::SpecContext ctx;
  ctx.plant = aircraft.pilot_model();
  ctx.aircraft = aircraft;
  ctx.base_dir = base_dir;
  std::shared_ptr<const compensate::Compensator> comp;
  try {
    comp = compensate::parse_compensator_spec(spec, ctx);
  } catch (const InputError& e) {
    // The experiment file's field is compensator.spec; keep compensate's words.
    throw InputError("compensator.spec", spec, e.what());
  }
  CompensatorHook hook;
  hook.spec = comp->spec();
  hook.make = [comp](double frame_s, double additional_s) -> std::unique_ptr<DisplayStage> {
    return std::make_unique<CompensateStage>(comp->discretise(frame_s, additional_s));
  };
  hook.compensated_delay_s = [comp](double additional_s) { return comp->compensated_delay_s(additional_s); };
  hook.pilot_view = [comp](const lti::StateSpace& plant, double additional_s) { return comp->pilot_view(plant, additional_s); };
  return hook;
}

}  // namespace reckon::sim
