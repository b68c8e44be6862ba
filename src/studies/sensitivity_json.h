#pragma once
// JSON of the robustness study (`reckon design sensitivity` and the
// robustness section of `reckon study`): references, every perturbation
// graded by both criteria, the spread per group.
#include <nlohmann/json.hpp>

#include "studies/model_source.h"
#include "studies/sensitivity.h"

namespace reckon::studies {

nlohmann::json criteria_case_json(const CriteriaCase& k);
nlohmann::json sensitivity_json(const LoadedModel& m, const SensitivityOptions& o, const SensitivityStudy& st);
// The same for a model known by name, delay and sign only.
nlohmann::json sensitivity_json(const std::string& name, double model_delay_s, const airframe::InputSign& sign,
                                const SensitivityOptions& o, const SensitivityStudy& st);

}  // namespace reckon::studies
