#include "studies/hq_loop.h"

#include <memory>

#include "common/error.h"
#include "common/number.h"
#include "compensate/spec.h"
#include "lti/model_json.h"
#include "lti/transfer_function.h"

namespace reckon::studies {

namespace {

lti::StateSpace parse_tf_block(const std::string& spec) {
  // tf:num=...;den=...
  const std::string body = spec.substr(3);
  const auto semi = body.find(';');
  if (semi == std::string::npos) throw InputError("compensator", "'" + spec + "'", "expected tf:num=B0,B1,..;den=A0,A1,..");
  const std::string a = body.substr(0, semi), b = body.substr(semi + 1);
  auto value_of = [&](const std::string& part, const std::string& key) {
    if (part.rfind(key + "=", 0) != 0) throw InputError("compensator", "'" + spec + "'", "expected " + key + "=...");
    return parse_number_list("compensator." + key, part.substr(key.size() + 1));
  };
  const std::vector<double> num = value_of(a, "num"), den = value_of(b, "den");
  lti::TransferFunction tf;
  tf.num = Eigen::Map<const Eigen::VectorXd>(num.data(), static_cast<Eigen::Index>(num.size()));
  tf.den = Eigen::Map<const Eigen::VectorXd>(den.data(), static_cast<Eigen::Index>(den.size()));
  return lti::to_state_space(tf);
}

}  // namespace

HqLoop make_loop(const LoadedModel& m, const std::string& spec,
                 const std::optional<compensate::LoadedPredictorModel>& predictor_model, const std::string& label) {
  HqLoop loop;
  loop.name = m.name;
  loop.model_delay_s = m.sys.delay_s();
  const lti::StateSpace plant = m.sys.n_inputs() == 1 && m.sys.n_outputs() == 1 ? m.sys : m.sys.siso(0, 0);
  if (spec.empty() || spec == "none") {
    loop.at = [plant](double d) { return lti::DelayedSystem(plant, d); };
    return loop;
  }
  lti::StateSpace block;
  if (spec.rfind("tf:", 0) == 0) {
    block = parse_tf_block(spec);
  } else if (spec.rfind("ss:", 0) == 0) {
    block = lti::load_state_space_json(spec.substr(3));
    if (block.delay_s() != 0) throw InputError("compensator", "'" + spec + "'", "the block must be delay-free");
  } else {
    // Everything else is src/compensate's grammar (spec.h): the criteria read
    // the compensator's pilot_view(), what the pilot sees per unit of his output.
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
  loop.compensator = spec;
  loop.at = [plant, block](double d) { return lti::DelayedSystem(plant, d).after(block); };
  return loop;
}

}  // namespace reckon::studies
