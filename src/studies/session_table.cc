#include "studies/session_table.h"

#include <algorithm>
#include <charconv>
#include <map>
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
  t.columns = {"pass_id",   "test_point", "point", "kind",      "tau_d_ms",  "tau_d_true_ms", "compensation",
               "rp",        "group",      "task",      "pior",      "chr",           "rmste_deg",
               "rmsde_deg", "pct_desired", "pct_adequate", "comment"};
  for (const auto& s : reader->pass_summary()) {
    t.rows.push_back({std::to_string(s.pass_id), std::to_string(s.test_point), s.point, cell(record::to_string(s.kind)),
                      cell(s.tau_d_ms), cell(s.tau_d_true_ms), s.compensation, std::to_string(s.rp), s.group,
                      cell(record::to_string(s.task)), std::to_string(s.pior), std::to_string(s.chr),
                      cell(s.rmste_deg), cell(s.rmsde_deg), cell(s.pct_desired), cell(s.pct_adequate),
                      s.comment});
    RECKON_DEMAND(t.rows.back().size() == t.columns.size(), "session table: one cell per column");
  }

  // The complete passes the view leaves out because they have no rating:
  // the same columns from their pass, test point and pilot, the rating cells
  // empty.
  std::set<record::PassId> rated;
  for (const auto& r : reader->ratings()) rated.insert(r.pass);
  std::map<std::string, record::TestPoint> points;
  for (const auto& tp : reader->test_points()) points[tp.effective_label()] = tp;
  std::map<int, record::Pilot> pilots;
  for (const auto& pl : reader->pilots()) pilots[pl.number] = pl;
  for (const auto& p : reader->passes()) {
    switch (p.status) {
      case record::PassStatus::voided: ++out.excluded.voided; break;
      case record::PassStatus::incomplete: ++out.excluded.incomplete; break;
      case record::PassStatus::open: ++out.excluded.open; break;
      case record::PassStatus::complete: {
        if (rated.count(p.id)) break;
        ++out.unrated;
        const record::TestPoint& tp = points.at(p.test_point_label);
        const record::Pilot& pl = pilots.at(p.pilot_number);
        const auto metric = [&](double record::PassMetrics::*f) {
          return p.metrics ? cell((*p.metrics).*f) : std::string();
        };
        const std::string true_ms = p.metrics ? cell(p.metrics->achieved_delay_s * 1000.0) : std::string();
        t.rows.push_back({std::to_string(p.id), std::to_string(tp.number), tp.effective_label(),
                          cell(record::to_string(tp.kind)),
                          cell(p.planned_delay_s * 1000.0), true_ms, tp.compensation, std::to_string(pl.number),
                          pl.role == record::PilotRole::pilot ? "Pilot" : "FTE", cell(record::to_string(tp.task)), "",
                          "", metric(&record::PassMetrics::rmste_deg), metric(&record::PassMetrics::rmsde_deg),
                          metric(&record::PassMetrics::percent_desired), metric(&record::PassMetrics::percent_adequate),
                          ""});
        break;
      }
    }
  }
  // In the order flown (pass ids grow as passes begin).
  std::stable_sort(t.rows.begin(), t.rows.end(),
                   [](const auto& a, const auto& b) { return std::stoll(a[0]) < std::stoll(b[0]); });
  return out;
}

nlohmann::json excluded_json(const ExcludedPasses& e) {
  return {{"voided", e.voided}, {"incomplete", e.incomplete}, {"open", e.open}};
}

}  // namespace reckon::studies
