#pragma once
// The JSON `reckon record list` and `reckon record check` print: a session
// database's session, pilots, test points and passes (status, metrics,
// ratings), and what a check found. Keys carry their units, as the schema's
// columns do (docs/record.md).
#include <nlohmann/json.hpp>

#include "record/check.h"
#include "record/session_reader.h"

namespace reckon::studies {

// {"schema_version", "sessions": [...], "pilots": [...], "test_points": [...],
//  "passes": [{..., "metrics": {...} | null, "rating": {...} | null}],
//  "counts": {"passes", "complete", "incomplete", "open", "voided", "rated"}}
nlohmann::json session_listing_json(const record::SessionReader& reader);

// {"db", "schema_version", "integrity_check": [...], "ok", "samples",
//  "telemetry", "passes": [{"id", "test_point", "pilot", "status", "rated",
//  "samples", "telemetry", "last_sample_t_s", "last_telemetry_t_s"}]}
nlohmann::json session_check_json(const record::SessionCheck& c);

}  // namespace reckon::studies
