#pragma once
// `reckon reproduce link` as a study (issue 7 item 8): RMSTE under a
// time-varying link delay for no compensation, a fixed-horizon predictor, a
// predictor that tracks the measured delay, and the oracle; with dropouts
// for the hold and "link lost". The delay profiles are link::DelayProfile
// texts; with none given, the study's four.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/link_study.h"

namespace reckon::studies {

struct LinkReproductionOptions {
  sim::LinkStudyOptions study;        // link_timeout_s is set to the station's dead-link rule
  std::vector<std::string> profiles;  // S | ramp:D0:D1:T | steps:T=D,... | square:LOW:HIGH:PERIOD
  std::vector<sim::Interval> dropouts;  // applied to every profile
};

struct LinkReproduction {
  sim::LinkStudyOptions study;  // as run
  sim::LinkStudy result;
};

// InputError "link_study.runs" for fewer than 2 runs, "link_study.profile"
// for a malformed profile.
LinkReproduction reproduce_link(const LinkReproductionOptions& o);

nlohmann::json link_reproduction_json(const LinkReproduction& r);

}  // namespace reckon::studies
