#include "record/export_table.h"

#include <map>

#include "common/error.h"

namespace reckon::record::exporting {

std::size_t Column::size() const {
  switch (type) {
    case ColumnType::real: return reals.size();
    case ColumnType::integer: return integers.size();
    case ColumnType::text: return texts.size();
  }
  return 0;
}

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The unit a column name carries (docs/record.md, "Units").
std::string unit_of(const std::string& name) {
  if (ends_with(name, "_unix_s")) return "s since 1970-01-01 UTC";
  if (ends_with(name, "_deg_s")) return "deg/s";
  if (ends_with(name, "_deg")) return "deg";
  if (ends_with(name, "_us")) return "us";
  if (ends_with(name, "_s")) return "s";
  if (ends_with(name, "_hours")) return "h";
  if (name.rfind("percent_", 0) == 0) return "%";
  if (name == "stick") return "stick unit (elevator rad per unit = K_G)";
  return "";
}

// Builds one table column by column; add_* append a value to the named
// column, creating it on the first row.
class Builder {
 public:
  explicit Builder(std::string name) { t_.name = std::move(name); }
  void real(const char* name, std::optional<double> v) { col(name, ColumnType::real).reals.push_back(v); }
  void integer(const char* name, std::optional<std::int64_t> v, bool wide = false) {
    Column& c = col(name, ColumnType::integer);
    c.wide = wide;
    c.integers.push_back(v);
  }
  void text(const char* name, std::string v) { col(name, ColumnType::text).texts.push_back(std::move(v)); }
  // Declares the columns of an empty table (so a table with no rows still
  // has its header); call once before any row.
  void declare(std::initializer_list<std::pair<const char*, ColumnType>> cols) {
    for (const auto& [n, ty] : cols) col(n, ty);
  }
  Table take() {
    for (const auto& c : t_.columns)
      RECKON_DEMAND(c.size() == t_.columns.front().size(), "export: every column of a table has one value per row");
    return std::move(t_);
  }

 private:
  Column& col(const char* name, ColumnType type) {
    for (auto& c : t_.columns)
      if (c.name == name) return c;
    Column c;
    c.name = name;
    c.unit = unit_of(c.name);
    c.type = type;
    t_.columns.push_back(std::move(c));
    return t_.columns.back();
  }
  Table t_;
};

constexpr auto R = ColumnType::real;
constexpr auto I = ColumnType::integer;
constexpr auto T = ColumnType::text;

Table session_table(const SessionReader& r) {
  Builder b("session");
  b.declare(
      {{"id", I}, {"started_unix_s", R}, {"seed", I}, {"station_version", T}, {"settings_json", T}, {"label", T}});
  for (const auto& s : r.sessions()) {
    b.integer("id", s.id);
    b.real("started_unix_s", s.started_unix_s);
    b.integer("seed", static_cast<std::int64_t>(s.seed), true);
    b.text("station_version", s.station_version);
    b.text("settings_json", s.settings_json);
    b.text("label", s.label);
  }
  Table t = b.take();
  for (auto& c : t.columns) c.wide = c.name == "seed";  // 0..2^63-1, also when there are no rows
  return t;
}

// 0 marks "none" in the rows (an unnumbered point, a point for any pilot);
// the files leave the cell empty, as the database holds NULL.
std::optional<std::int64_t> number_or_empty(int n) {
  if (n == 0) return std::nullopt;
  return n;
}

Table pilot_table(const SessionReader& r) {
  Builder b("pilot");
  b.declare({{"number", I}, {"experience_hours", R}, {"role", T}});
  for (const auto& p : r.pilots()) {
    b.integer("number", p.number);
    b.real("experience_hours", p.experience_hours);
    b.text("role", std::string(to_string(p.role)));
  }
  return b.take();
}

Table test_point_table(const SessionReader& r) {
  Builder b("test_point");
  b.declare({{"number", I},
             {"label", T},
             {"pilot_number", I},
             {"added_delay_s", R},
             {"compensation", T},
             {"compensated_delay_s", R},
             {"task", T},
             {"planned_order", I},
             {"kind", T},
             {"perturbation_json", T}});
  for (const auto& p : r.test_points()) {
    b.integer("number", number_or_empty(p.number));
    b.text("label", p.effective_label());
    b.integer("pilot_number", number_or_empty(p.pilot_number));
    b.real("added_delay_s", p.added_delay_s);
    b.text("compensation", p.compensation);
    b.real("compensated_delay_s", p.compensated_delay_s);
    b.text("task", std::string(to_string(p.task)));
    b.integer("planned_order", p.planned_order);
    b.text("kind", std::string(to_string(p.kind)));
    b.text("perturbation_json", p.perturbation_json);
  }
  return b.take();
}

// The pass's test point and pilot by their numbers (WXYZ, RP), as
// pass_summary names them, rather than by row id.
Table pass_table(const SessionReader& r, std::optional<PassId> only_pass) {
  Builder b("pass");
  b.declare({{"id", I},
             {"test_point", I},
             {"point", T},
             {"pilot", I},
             {"start_unix_s", R},
             {"end_unix_s", R},
             {"status", T},
             {"planned_delay_s", R},
             {"achieved_delay_s", R},
             {"rmste_deg", R},
             {"rmsde_deg", R},
             {"percent_desired", R},
             {"percent_adequate", R},
             {"void_reason", T}});
  for (const auto& p : r.passes()) {
    if (only_pass && p.id != *only_pass) continue;
    const auto m = [&](double PassMetrics::*f) -> std::optional<double> {
      if (!p.metrics) return std::nullopt;
      return (*p.metrics).*f;
    };
    b.integer("id", p.id);
    b.integer("test_point", number_or_empty(p.test_point_number));
    b.text("point", p.test_point_label);
    b.integer("pilot", p.pilot_number);
    b.real("start_unix_s", p.start_unix_s);
    b.real("end_unix_s", p.end_unix_s);
    b.text("status", std::string(to_string(p.status)));
    b.real("planned_delay_s", p.planned_delay_s);
    b.real("achieved_delay_s", m(&PassMetrics::achieved_delay_s));
    b.real("rmste_deg", m(&PassMetrics::rmste_deg));
    b.real("rmsde_deg", m(&PassMetrics::rmsde_deg));
    b.real("percent_desired", m(&PassMetrics::percent_desired));
    b.real("percent_adequate", m(&PassMetrics::percent_adequate));
    b.text("void_reason", p.void_reason);
  }
  return b.take();
}

Table event_table(const SessionReader& r, std::optional<PassId> only_pass) {
  Builder b("event");
  b.declare({{"id", I}, {"pass_id", I}, {"time_unix_s", R}, {"t_s", R}, {"kind", T}, {"text", T}});
  for (const auto& e : r.events()) {
    if (only_pass && e.pass != only_pass) continue;
    b.integer("id", e.id);
    b.integer("pass_id", e.pass);
    b.real("time_unix_s", e.time_unix_s);
    b.real("t_s", e.t_s);
    b.text("kind", e.kind);
    b.text("text", e.text);
  }
  return b.take();
}

// With the pass's test point and pilot numbers beside each rating, so the
// file reads on its own as Table F.3's rows do.
Table rating_table(const SessionReader& r, std::optional<PassId> only_pass) {
  std::map<PassId, Pass> by_id;
  for (auto& p : r.passes()) by_id.emplace(p.id, p);
  Builder b("rating");
  b.declare({{"pass_id", I},
             {"test_point", I},
             {"point", T},
             {"pilot", I},
             {"cooper_harper", I},
             {"pio", I},
             {"comment", T},
             {"rated_unix_s", R}});
  for (const auto& g : r.ratings()) {
    if (only_pass && g.pass != *only_pass) continue;
    const auto it = by_id.find(g.pass);
    RECKON_DEMAND(it != by_id.end(), "export: a rating's pass exists (foreign key)");
    b.integer("pass_id", g.pass);
    b.integer("test_point", number_or_empty(it->second.test_point_number));
    b.text("point", it->second.test_point_label);
    b.integer("pilot", it->second.pilot_number);
    b.integer("cooper_harper", g.cooper_harper);
    b.integer("pio", g.pio);
    b.text("comment", g.comment);
    b.real("rated_unix_s", g.rated_unix_s);
  }
  return b.take();
}

std::vector<Table> sample_tables(const SessionReader& r, std::optional<PassId> only_pass) {
  Builder s("sample"), t("telemetry");
  s.declare({{"pass_id", I},
             {"t_s", R},
             {"theta_T_deg", R},
             {"theta_D_deg", R},
             {"theta_pred_deg", R},
             {"theta_pred_display_deg", R},
             {"stick", R},
             {"elevator_deg", R},
             {"q_deg_s", R},
             {"alpha_deg", R},
             {"measured_latency_s", R},
             {"estimator_us", R},
             {"render_us", R},
             {"missed_deadline", I}});
  t.declare(
      {{"pass_id", I}, {"arrival_t_s", R}, {"sender_time_s", R}, {"alpha_deg", R}, {"q_deg_s", R}, {"theta_deg", R}});
  for (const auto& p : r.passes()) {
    if (only_pass && p.id != *only_pass) continue;
    for (const auto& x : r.samples(p.id)) {
      s.integer("pass_id", p.id);
      s.real("t_s", x.t_s);
      s.real("theta_T_deg", x.theta_T_deg);
      s.real("theta_D_deg", x.theta_D_deg);
      s.real("theta_pred_deg", x.theta_pred_deg);
      s.real("theta_pred_display_deg", x.theta_pred_display_deg);
      s.real("stick", x.stick);
      s.real("elevator_deg", x.elevator_deg);
      s.real("q_deg_s", x.q_deg_s);
      s.real("alpha_deg", x.alpha_deg);
      s.real("measured_latency_s", x.measured_latency_s);
      s.real("estimator_us", x.estimator_us);
      s.real("render_us", x.render_us);
      s.integer("missed_deadline", x.missed_deadline ? 1 : 0);
    }
    for (const auto& a : r.telemetry(p.id)) {
      t.integer("pass_id", p.id);
      t.real("arrival_t_s", a.arrival_t_s);
      t.real("sender_time_s", a.sender_time_s);
      t.real("alpha_deg", a.alpha_deg);
      t.real("q_deg_s", a.q_deg_s);
      t.real("theta_deg", a.theta_deg);
    }
  }
  std::vector<Table> out;
  out.push_back(s.take());
  out.push_back(t.take());
  return out;
}

}  // namespace

std::vector<Table> build_tables(const SessionReader& reader, ExportWhat what, std::optional<PassId> only_pass) {
  switch (what) {
    case ExportWhat::samples: return sample_tables(reader, only_pass);
    case ExportWhat::passes: {
      std::vector<Table> out;
      out.push_back(session_table(reader));
      out.push_back(pilot_table(reader));
      out.push_back(test_point_table(reader));
      out.push_back(pass_table(reader, only_pass));
      out.push_back(event_table(reader, only_pass));
      return out;
    }
    case ExportWhat::ratings: {
      std::vector<Table> out;
      out.push_back(rating_table(reader, only_pass));
      return out;
    }
  }
  RECKON_DEMAND(false, "export: every ExportWhat is handled");
  return {};
}

}  // namespace reckon::record::exporting
