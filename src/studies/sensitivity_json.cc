#include "studies/sensitivity_json.h"

#include "studies/hq_json.h"

namespace reckon::studies {

using nlohmann::json;

json criteria_case_json(const CriteriaCase& k) {
  json e = {{"group", k.group},
            {"bandwidth", bandwidth_json(k.bandwidth)},
            {"neal_smith", neal_smith_json(k.neal_smith)},
            {"compensator", k.compensator.empty() ? json(nullptr) : json(k.compensator)},
            {"compensated_delay_s", k.compensated_delay_s}};
  if (!k.parameter.empty()) {
    e["parameter"] = k.parameter;
    e["label"] = case_label(k);
    e["factor"] = k.factors.size() == 1 ? json(k.factors[0]) : json(nullptr);
    e["factors"] = k.factors;
  }
  return e;
}

json sensitivity_json(const std::string& name, double model_delay_s, const airframe::InputSign& sign,
                      const SensitivityOptions& o, const SensitivityStudy& st) {
  json perturbations = json::array();
  for (const auto& k : st.perturbations) perturbations.push_back(criteria_case_json(k));
  json spread = json::object();
  for (const auto& g : st.spread) {
    json metrics = json::object();
    for (const auto& ms : g.metrics)
      metrics[ms.metric] = {{"min", ms.min ? json(*ms.min) : json(nullptr)},
                            {"max", ms.max ? json(*ms.max) : json(nullptr)},
                            {"min_case", ms.min_case},
                            {"max_case", ms.max_case},
                            {"undefined", ms.undefined}};
    spread[g.group] = {{"cases", g.cases},
                       {"metrics", metrics},
                       {"level_changes", {{"bandwidth", g.bandwidth_level_changes}, {"neal_smith", g.neal_smith_level_changes}}}};
  }
  json doc{{"name", name},
           {"delay_s", o.delay_s},
           {"total_delay_s", model_delay_s + o.delay_s},
           {"category", hq::to_string(o.bandwidth.category)},
           {"neal_smith_variant", hq::to_string(o.neal_smith.variant)},
           {"fractions", {{"literal", o.literal_fraction}, {"derivative", o.derivative_fraction}, {"delay", o.delay_fraction}}},
           {"criteria", "hq::bandwidth and hq::neal_smith of each loop built by the --compensator path (make_loop)"},
           {"delay_free", criteria_case_json(st.delay_free)},
           {"uncompensated", criteria_case_json(st.uncompensated)},
           {"nominal", criteria_case_json(st.nominal)},
           {"perturbations", perturbations},
           {"spread", spread}};
  add_sign_keys(doc, sign);
  return doc;
}

json sensitivity_json(const LoadedModel& m, const SensitivityOptions& o, const SensitivityStudy& st) {
  return sensitivity_json(m.name, m.sys.delay_s(), m.input_sign, o, st);
}

}  // namespace reckon::studies
