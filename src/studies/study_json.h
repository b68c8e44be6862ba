#pragma once
// study.json: every number `reckon study` reports, in the keys of the
// individual commands (hq's points as `reckon hq ... --json` prints them,
// the Monte Carlo points as `reckon sweep --json`, the robustness as
// `reckon design sensitivity --json`), plus the plot data. The HTML report
// is drawn from this document alone (studies/study_report.h), so the two
// cannot disagree.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/study.h"

namespace reckon::studies {

nlohmann::json study_json(const StudyResult& st);

// The plain-language summary lines of a study document (also stored in it
// under "summary"): where each loop leaves Level 1 and 2 by each criterion.
std::vector<std::string> study_summary(const nlohmann::json& doc);

// Joins the documents of `reckon study --shard I/N` runs into the whole
// study: the same header (else InputError naming the file), each Monte
// Carlo point from the shard that ran it. `names` label the documents in errors.
nlohmann::json merge_study_shards(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& names);

}  // namespace reckon::studies
