#include "studies/session_table.h"

#include <charconv>
#include <optional>
#include <set>
#include <string_view>

#include "common/error.h"
#include "record/session_reader.h"

namespace reckon::studies {

namespace {

// Shortest text that reads back as the same double (C++17 to_chars).
std::string cell(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  RECKON_DEMAND(r.ec == std::errc(), "to_chars: 32 characters hold any double");
  return std::string(buf, r.ptr);
}
std::string cell(const std::optional<double>& v) { return v ? cell(*v) : std::string(); }
std::string cell(std::string_view s) { return std::string(s); }

}  // namespace

SessionPasses read_session_passes(const std::string& db_path) {
  const auto reader = record::open_session_reader(db_path);
  SessionPasses out;
  stats::Table& t = out.table;
  t.source = db_path + ":pass_summary";
  // The view's columns, in its order (record/schema.cc).
  t.columns = {"pass_id",   "test_point", "kind",      "tau_d_ms",  "tau_d_true_ms", "compensation",
               "rp",        "group",      "task",      "pior",      "chr",           "rmste_deg",
               "rmsde_deg", "pct_desired", "pct_adequate", "comment"};
  for (const auto& s : reader->pass_summary()) {
    t.rows.push_back({std::to_string(s.pass_id), std::to_string(s.test_point), cell(record::to_string(s.kind)),
                      cell(s.tau_d_ms), cell(s.tau_d_true_ms), s.compensation, std::to_string(s.rp), s.group,
                      cell(record::to_string(s.task)), std::to_string(s.pior), std::to_string(s.chr),
                      cell(s.rmste_deg), cell(s.rmsde_deg), cell(s.pct_desired), cell(s.pct_adequate),
                      s.comment});
    RECKON_DEMAND(t.rows.back().size() == t.columns.size(), "session table: one cell per column");
  }

  std::set<record::PassId> rated;
  for (const auto& r : reader->ratings()) rated.insert(r.pass);
  for (const auto& p : reader->passes()) {
    switch (p.status) {
      case record::PassStatus::voided: ++out.excluded.voided; break;
      case record::PassStatus::incomplete: ++out.excluded.incomplete; break;
      case record::PassStatus::open: ++out.excluded.open; break;
      case record::PassStatus::complete:
        if (!rated.count(p.id)) ++out.excluded.unrated;
        break;
    }
  }
  return out;
}

nlohmann::json excluded_json(const ExcludedPasses& e) {
  return {{"voided", e.voided}, {"incomplete", e.incomplete}, {"open", e.open}, {"unrated", e.unrated}};
}

}  // namespace reckon::studies
