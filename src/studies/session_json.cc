#include "studies/session_json.h"

#include <map>
#include <string>

#include "studies/json.h"

namespace reckon::studies {

using nlohmann::json;

namespace {

// A JSON column (settings_json, perturbation_json) as the object it holds;
// the schema's CHECK (json_valid) makes the text fallback a file written by
// another tool.
json embedded(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  return j.is_discarded() ? json(text) : j;
}

}  // namespace

json session_listing_json(const record::SessionReader& reader) {
  json sessions = json::array();
  for (const auto& s : reader.sessions())
    sessions.push_back({{"id", s.id},
                        {"started_unix_s", s.started_unix_s},
                        {"seed", s.seed},
                        {"station_version", s.station_version},
                        {"label", s.label},
                        {"settings", embedded(s.settings_json)}});
  json pilots = json::array();
  for (const auto& p : reader.pilots())
    pilots.push_back(
        {{"number", p.number}, {"experience_hours", p.experience_hours}, {"role", record::to_string(p.role)}});
  json points = json::array();
  for (const auto& p : reader.test_points())
    points.push_back({{"number", p.number == 0 ? json(nullptr) : json(p.number)},
                      {"label", p.effective_label()},
                      {"pilot_number", p.pilot_number == 0 ? json(nullptr) : json(p.pilot_number)},
                      {"added_delay_s", p.added_delay_s},
                      {"compensation", p.compensation},
                      {"compensated_delay_s", opt(p.compensated_delay_s)},
                      {"task", record::to_string(p.task)},
                      {"planned_order", p.planned_order},
                      {"kind", record::to_string(p.kind)},
                      {"perturbation", embedded(p.perturbation_json)}});
  std::map<record::PassId, record::Rating> ratings;
  for (const auto& r : reader.ratings()) ratings.emplace(r.pass, r);
  json passes = json::array();
  std::map<std::string, int> counts{{"passes", 0}, {"complete", 0}, {"incomplete", 0},
                                    {"open", 0},   {"voided", 0},   {"rated", 0}};
  for (const auto& p : reader.passes()) {
    json j{{"id", p.id},
           {"test_point", p.test_point_number == 0 ? json(nullptr) : json(p.test_point_number)},
           {"point", p.test_point_label},
           {"pilot", p.pilot_number},
           {"status", record::to_string(p.status)},
           {"start_unix_s", p.start_unix_s},
           {"end_unix_s", opt(p.end_unix_s)},
           {"planned_delay_s", p.planned_delay_s},
           {"void_reason", p.void_reason}};
    j["metrics"] = p.metrics ? json{{"achieved_delay_s", p.metrics->achieved_delay_s},
                                    {"rmste_deg", p.metrics->rmste_deg},
                                    {"rmsde_deg", p.metrics->rmsde_deg},
                                    {"percent_desired", p.metrics->percent_desired},
                                    {"percent_adequate", p.metrics->percent_adequate}}
                             : json(nullptr);
    const auto r = ratings.find(p.id);
    j["rating"] = r == ratings.end() ? json(nullptr)
                                     : json{{"cooper_harper", r->second.cooper_harper},
                                            {"pio", r->second.pio},
                                            {"comment", r->second.comment},
                                            {"rated_unix_s", r->second.rated_unix_s}};
    ++counts["passes"];
    ++counts[std::string(record::to_string(p.status))];
    if (r != ratings.end()) ++counts["rated"];
    passes.push_back(std::move(j));
  }
  return {{"schema_version", reader.schema_version()},
          {"sessions", sessions},
          {"pilots", pilots},
          {"test_points", points},
          {"passes", passes},
          {"counts", counts}};
}

json session_check_json(const record::SessionCheck& c) {
  json passes = json::array();
  for (const auto& p : c.passes)
    passes.push_back({{"id", p.id},
                      {"test_point", p.test_point},
                      {"pilot", p.pilot},
                      {"status", record::to_string(p.status)},
                      {"rated", p.rated},
                      {"samples", p.samples},
                      {"telemetry", p.telemetry},
                      {"last_sample_t_s", opt(p.last_sample_t_s)},
                      {"last_telemetry_t_s", opt(p.last_telemetry_t_s)}});
  return {{"db", c.db_path},   {"schema_version", c.schema_version}, {"integrity_check", c.integrity},
          {"ok", c.ok()},      {"samples", c.samples},               {"telemetry", c.telemetry},
          {"passes", passes}};
}

}  // namespace reckon::studies
