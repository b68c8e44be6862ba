#pragma once
// JSON of the hq results (every hq command, reproduce hq, design), keys
// exactly as issue 3 names them; an undefined quantity is null and its
// reason is under "reasons".
#include <nlohmann/json.hpp>

#include "hq/bandwidth.h"
#include "hq/neal_smith.h"
#include "hq/ocm.h"

namespace reckon::studies {

nlohmann::json bandwidth_json(const hq::BandwidthResult& r);
nlohmann::json neal_smith_json(const hq::NealSmithResult& r);
nlohmann::json ocm_json(const hq::OcmResult& r);

}  // namespace reckon::studies
