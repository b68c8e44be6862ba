// Export (issue 14 item 5): every field of every table goes out through CSV,
// JSON and .mat and comes back exactly. The CSV and JSON files are parsed
// back here; the .mat file is loaded by GNU Octave (octave-cli), which
// prints every value with %.17g. Each format is reduced to the same
// canonical text (a double as %.17g, which is equal exactly when the doubles
// are, an integer in decimal, text as its bytes, NULL as <NULL>) and compared
// with the values handed to SessionRecorder.
#include <gtest/gtest.h>

#include "record/schema.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <sqlite3.h>

#include "common/error.h"
#include "common/number.h"
#include "record/export.h"
#include "record/session_reader.h"
#include "record/session_recorder.h"
#include "temp_dir.h"

namespace reckon::record {
namespace {

using testing::TempDir;

const std::string kNull = "<NULL>";

std::string R(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
std::string R(std::optional<double> x) { return x ? R(*x) : kNull; }
std::string I(std::int64_t x) { return std::to_string(x); }
std::string I(std::optional<std::int64_t> x) { return x ? I(*x) : kNull; }

struct Expected {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};
using Tables = std::map<std::string, Expected>;

// --- the session written: every column, NULLs, awkward text and doubles
// that need all 17 digits.
Sample sample_at(int i, double phase) {
  Sample s;
  s.t_s = i / 30.0;
  s.theta_T_deg = 5.0 * std::sin(0.1 * i + phase);
  s.theta_D_deg = 4.9 * std::sin(0.1 * i - 0.2);
  s.theta_pred_deg = 5.1 * std::sin(0.1 * i + 0.05);
  s.theta_pred_display_deg = 5.05 * std::sin(0.1 * i + 0.03);
  s.stick = -0.3 * std::cos(0.07 * i);
  s.elevator_deg = -2.5 * std::cos(0.07 * i - 0.1);
  s.q_deg_s = 3.3 * std::cos(0.1 * i) * 1e-300 * 1e300;
  s.alpha_deg = 1.0 + 0.01 * i;
  s.measured_latency_s = 0.150 + 1e-4 * (i % 7);
  s.estimator_us = 1.25 + i % 3;
  s.render_us = 800.5 + i % 11 + 1.0 / 3.0;
  s.missed_deadline = i % 13 == 0;
  return s;
}

TelemetryArrival arrival_at(int i) {
  // Not -0.0 anywhere: SQLite stores an integral REAL as an integer, so the
  // database itself reads -0.0 back as 0 (before any export).
  return {i / 130.0, 12.0 + i / 130.0 + 1e-3, 0.5 * i + 1e-9, -0.25 * (i + 1) / 7.0, 0.125 * i};
}

class Export : public ::testing::Test {
 protected:
  void SetUp() override {
    db = dir.file("s.db");
    session.started_unix_s = 938563200.25;
    session.seed = 9223372036854775807ULL;  // 2^63 - 1: int64 in .mat, not a double
    session.station_version = "reckon-station 0.1.0 (test)";
    session.settings_json = R"({"display_hz":30,"label":"a, \"b\""})";
    session.label = "objective 1, day 2";
    pilots = {{1, 1500.5, PilotRole::pilot}, {4, 65.0 / 3.0, PilotRole::flight_test_engineer}};
    TestPoint a;
    a.number = 1214;
    a.added_delay_s = 0.1;
    a.task = Task::t2A;
    a.planned_order = 4;
    TestPoint b;
    b.number = 3141;
    b.added_delay_s = 0.2 / 3.0;
    b.compensation = "state:horizon=0.1";
    b.compensated_delay_s = 0.067;
    b.task = Task::t1B;
    b.planned_order = 1;
    b.kind = PointKind::reset;
    b.perturbation_json = R"({"Cm_alpha":-0.2,"Cm_q":-0.2})";
    points = {a, b};
    metrics = {0.0864, 2.2455, 1.75, 31.25, 55.5};
    rating = {0, 8, 4, "Oscillations, \"ugh\"\nsecond line; 5\xC2\xB0 bobble", 938563400.125};
    {
      SessionRecorder rec(db);
      rec.begin_session(session);
      for (const auto& p : pilots) rec.add_pilot(p);
      for (const auto& p : points) rec.add_test_point(p);
      pass1 = rec.begin_pass(1214, 1, 938563300.5);
      for (int i = 0; i < 120; ++i) ASSERT_TRUE(rec.record_sample(pass1, sample_at(i, 0)));
      for (int i = 0; i < 40; ++i) ASSERT_TRUE(rec.record_telemetry(pass1, arrival_at(i)));
      rec.end_pass(pass1, metrics, 938563345.75);
      rating.pass = pass1;
      rec.add_rating(rating);
      pass2 = rec.begin_pass(3141, 4, 938563500.0);
      for (int i = 0; i < 17; ++i) ASSERT_TRUE(rec.record_sample(pass2, sample_at(i, 1.0)));
      for (int i = 0; i < 5; ++i) ASSERT_TRUE(rec.record_telemetry(pass2, arrival_at(i + 3)));
      rec.flush();
      rec.void_pass(pass2, "stick fault, re-fly");  // no metrics: NULLs
      Event e1;
      e1.time_unix_s = 938563250.0;
      e1.kind = "note";
      e1.text = "briefing done";  // no pass: NULL pass_id and t_s
      rec.add_event(e1);
      Event e2;
      e2.pass = pass1;
      e2.t_s = 12.5;
      e2.time_unix_s = 938563312.0;
      e2.kind = "note";
      e2.text = "pilot reports a bobble, \"small\"";
      rec.add_event(e2);
      events = {e1, e2};
    }
    // The one value the test does not choose: void_pass stamps the time.
    const auto read = SessionReader(db).passes();
    ASSERT_EQ(read.size(), 2u);
    ASSERT_TRUE(read[1].end_unix_s);
    pass2_end = *read[1].end_unix_s;
  }

  Tables expected(ExportWhat what) const {
    Tables t;
    if (what == ExportWhat::passes) {
      t["session"] = {{"id", "started_unix_s", "seed", "station_version", "settings_json", "label"},
                      {{"1", R(session.started_unix_s), "9223372036854775807", session.station_version,
                        session.settings_json, session.label}}};
      auto& p = t["pilot"] = {{"number", "experience_hours", "role"}, {}};
      for (const auto& x : pilots)
        p.rows.push_back({I(x.number), R(x.experience_hours), std::string(to_string(x.role))});
      auto& tp = t["test_point"] = {{"number", "label", "pilot_number", "added_delay_s", "compensation", "compensated_delay_s", "task",
                                     "planned_order", "kind", "perturbation_json"},
                                    {}};
      for (const auto& x : points)
        tp.rows.push_back({I(x.number), x.effective_label(), x.pilot_number == 0 ? kNull : I(x.pilot_number),
                           R(x.added_delay_s), x.compensation, R(x.compensated_delay_s),
                           std::string(to_string(x.task)), I(x.planned_order), std::string(to_string(x.kind)),
                           x.perturbation_json});
      t["pass"] = {
          {"id", "test_point", "point", "pilot", "start_unix_s", "end_unix_s", "status", "planned_delay_s",
           "achieved_delay_s", "rmste_deg", "rmsde_deg", "percent_desired", "percent_adequate", "void_reason"},
          {{I(pass1), "1214", "1214", "1", R(938563300.5), R(938563345.75), "complete", R(0.1), R(metrics.achieved_delay_s),
            R(metrics.rmste_deg), R(metrics.rmsde_deg), R(metrics.percent_desired), R(metrics.percent_adequate), ""},
           {I(pass2), "3141", "3141", "4", R(938563500.0), R(pass2_end), "voided", R(0.2 / 3.0), kNull, kNull, kNull, kNull,
            kNull, "stick fault, re-fly"}}};
      auto& ev = t["event"] = {{"id", "pass_id", "time_unix_s", "t_s", "kind", "text"}, {}};
      std::int64_t id = 1;
      for (const auto& e : events) ev.rows.push_back({I(id++), I(e.pass), R(e.time_unix_s), R(e.t_s), e.kind, e.text});
    } else if (what == ExportWhat::ratings) {
      t["rating"] = {{"pass_id", "test_point", "point", "pilot", "cooper_harper", "pio", "comment", "rated_unix_s"},
                     {{I(pass1), "1214", "1214", "1", "8", "4", rating.comment, R(rating.rated_unix_s)}}};
    } else {
      auto& s = t["sample"] = {{"pass_id", "t_s", "theta_T_deg", "theta_D_deg", "theta_pred_deg",
                                "theta_pred_display_deg", "stick", "elevator_deg", "q_deg_s", "alpha_deg",
                                "measured_latency_s", "estimator_us", "render_us", "missed_deadline"},
                               {}};
      const auto add = [&](PassId pass, const Sample& x) {
        s.rows.push_back({I(pass), R(x.t_s), R(x.theta_T_deg), R(x.theta_D_deg), R(x.theta_pred_deg),
                          R(x.theta_pred_display_deg), R(x.stick), R(x.elevator_deg), R(x.q_deg_s), R(x.alpha_deg),
                          R(x.measured_latency_s), R(x.estimator_us), R(x.render_us), x.missed_deadline ? "1" : "0"});
      };
      for (int i = 0; i < 120; ++i) add(pass1, sample_at(i, 0));
      for (int i = 0; i < 17; ++i) add(pass2, sample_at(i, 1.0));
      auto& a = t["telemetry"] = {{"pass_id", "arrival_t_s", "sender_time_s", "alpha_deg", "q_deg_s", "theta_deg"}, {}};
      const auto arr = [&](PassId pass, const TelemetryArrival& x) {
        a.rows.push_back({I(pass), R(x.arrival_t_s), R(x.sender_time_s), R(x.alpha_deg), R(x.q_deg_s), R(x.theta_deg)});
      };
      for (int i = 0; i < 40; ++i) arr(pass1, arrival_at(i));
      for (int i = 0; i < 5; ++i) arr(pass2, arrival_at(i + 3));
    }
    return t;
  }

  TempDir dir;
  std::string db;
  Session session;
  std::vector<Pilot> pilots;
  std::vector<TestPoint> points;
  PassMetrics metrics;
  Rating rating;
  std::vector<Event> events;
  PassId pass1 = 0, pass2 = 0;
  double pass2_end = 0;
};

void expect_same(const Tables& got, const Tables& want) {
  ASSERT_EQ(got.size(), want.size());
  for (const auto& [name, w] : want) {
    SCOPED_TRACE("table " + name);
    ASSERT_TRUE(got.count(name));
    const Expected& g = got.at(name);
    EXPECT_EQ(g.columns, w.columns);
    ASSERT_EQ(g.rows.size(), w.rows.size());
    for (std::size_t r = 0; r < w.rows.size(); ++r) EXPECT_EQ(g.rows[r], w.rows[r]) << "row " << r;
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// --- CSV back: RFC 4180 fields; a quoted field is text, an empty unquoted
// one NULL, anything else a number (an integer if it reads as one).
std::string canonical_number(const std::string& text) {
  std::int64_t i = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
  if (ec == std::errc() && end == text.data() + text.size()) return I(i);
  return R(parse_number("csv cell", text));
}

Expected parse_csv(const std::string& s) {
  std::vector<std::vector<std::string>> records(1);
  std::size_t k = 0;
  while (k < s.size()) {
    std::string cell;
    bool quoted = false;
    if (s[k] == '"') {
      quoted = true;
      for (++k;; ++k) {
        if (k >= s.size()) ADD_FAILURE() << "unterminated quote";
        if (k >= s.size()) break;
        if (s[k] == '"') {
          if (k + 1 < s.size() && s[k + 1] == '"') {
            cell += '"';
            ++k;
          } else {
            ++k;
            break;
          }
        } else {
          cell += s[k];
        }
      }
    } else {
      while (k < s.size() && s[k] != ',' && s[k] != '\r') cell += s[k++];
    }
    auto& rec = records.back();
    rec.push_back(quoted ? cell : cell.empty() ? kNull : records.size() == 1 ? cell : canonical_number(cell));
    if (k < s.size() && s[k] == ',') {
      ++k;
    } else if (k + 1 < s.size() && s[k] == '\r' && s[k + 1] == '\n') {
      k += 2;
      if (k < s.size()) records.emplace_back();
    } else {
      ADD_FAILURE() << "a record ends in CRLF, at byte " << k;
      break;
    }
  }
  Expected e;
  e.columns = records.front();
  e.rows.assign(records.begin() + 1, records.end());
  return e;
}

TEST_F(Export, CsvRoundTripsEveryField) {
  for (auto what : {ExportWhat::passes, ExportWhat::ratings, ExportWhat::samples}) {
    SCOPED_TRACE(std::string(to_string(what)));
    const std::string out = dir.file("csv-" + std::string(to_string(what)));
    const auto files = export_session(db, ExportFormat::csv, what, out);
    Tables got;
    for (const auto& f : files) {
      const std::string name = std::filesystem::path(f).stem().string();
      Expected e = parse_csv(slurp(f));
      if (what == ExportWhat::samples) {
        // pass-ID-TABLE.csv: one file per pass and table, rows in order.
        const auto dash = name.rfind('-');
        const std::string table = name.substr(dash + 1), pass = name.substr(5, dash - 5);
        for (const auto& row : e.rows) EXPECT_EQ(row.front(), pass) << f;
        auto& g = got[table];
        g.columns = e.columns;
        g.rows.insert(g.rows.end(), e.rows.begin(), e.rows.end());
      } else {
        got[name] = e;
      }
    }
    EXPECT_EQ(files.size(), what == ExportWhat::passes ? 5u : what == ExportWhat::ratings ? 1u : 4u);
    expect_same(got, expected(what));
  }
}

// --- JSON back.
std::string canonical(const nlohmann::ordered_json& v) {
  if (v.is_null()) return kNull;
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return I(v.get<std::int64_t>());
  if (v.is_number_float()) return R(v.get<double>());
  ADD_FAILURE() << "unexpected JSON value " << v.dump();
  return "?";
}

TEST_F(Export, JsonRoundTripsEveryField) {
  for (auto what : {ExportWhat::passes, ExportWhat::ratings, ExportWhat::samples}) {
    SCOPED_TRACE(std::string(to_string(what)));
    const std::string out = dir.file(std::string(to_string(what)) + ".json");
    EXPECT_EQ(export_session(db, ExportFormat::json, what, out), std::vector<std::string>{out});
    const auto doc = nlohmann::ordered_json::parse(slurp(out));
    EXPECT_EQ(doc.at("format"), "reckon-session-export");
    EXPECT_EQ(doc.at("schema_version"), kSchemaVersion);
    EXPECT_EQ(doc.at("what"), std::string(to_string(what)));
    Tables got;
    for (const auto& [name, t] : doc.at("tables").items()) {
      Expected& e = got[name];
      std::size_t n = 0;
      for (const auto& [col, values] : t.at("columns").items()) {
        e.columns.push_back(col);
        n = values.size();
      }
      e.rows.assign(n, {});
      for (const auto& [col, values] : t.at("columns").items())
        for (std::size_t r = 0; r < values.size() && r < n; ++r) e.rows[r].push_back(canonical(values[r]));
    }
    expect_same(got, expected(what));
    if (what == ExportWhat::samples) {
      EXPECT_EQ(doc["tables"]["sample"]["units"]["q_deg_s"], "deg/s");
      EXPECT_EQ(doc["tables"]["sample"]["units"]["render_us"], "us");
      EXPECT_EQ(doc["tables"]["telemetry"]["units"]["arrival_t_s"], "s");
    }
  }
}

// --- .mat back, through GNU Octave. Octave prints, per table and column,
// the class and size, then every value: numbers with %.17g (int64 with
// %d), text as the hex of its bytes (so commas, quotes, newlines and UTF-8
// survive the trip through stdout).
// What octave-cli 7 prints on stderr at exit in a container without a
// terminal; harmless, and not part of the answer.
const std::string kOctaveExitNoise = "error: ignoring const execution_exception& while preparing to exit";

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  EXPECT_EQ(rc, 0) << cmd << "\n" << out;
  return out;
}

std::string unhex(const std::string& h) {
  std::string s;
  for (std::size_t k = 0; k + 1 < h.size(); k += 2) s += static_cast<char>(std::stoi(h.substr(k, 2), nullptr, 16));
  return s;
}

Tables load_in_octave(const std::string& mat, const std::string& script_path) {
  std::ofstream(script_path) << R"(s = load(')" << mat << R"(');
for t = fieldnames(s)'
  t = t{1};
  if strcmp(t, 'units'), continue; end
  tab = s.(t);
  for c = fieldnames(tab)'
    c = c{1}; v = tab.(c);
    printf('C\t%s\t%s\t%s\t%d\t%d\n', t, c, class(v), size(v, 1), size(v, 2));
    for i = 1:numel(v)
      if iscell(v)
        printf('V\t%s\t%s\tx:%s\n', t, c, sprintf('%02x', double(v{i})));
      elseif isinteger(v)
        printf('V\t%s\t%s\t%d\n', t, c, v(i));
      elseif isnan(v(i))
        printf('V\t%s\t%s\t<NULL>\n', t, c);
      else
        printf('V\t%s\t%s\t%.17g\n', t, c, v(i));
      end
    end
  end
end
u = s.units;
printf('U\t%s\t%s\t%s\n', fieldnames(u){1}, 'first', class(u.(fieldnames(u){1})));
)";
  const std::string text = run("octave-cli --no-gui -q " + script_path + " 2>&1");
  Tables got;
  std::map<std::string, std::map<std::string, std::vector<std::string>>> values;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream ls(line);
    std::string x;
    while (std::getline(ls, x, '\t')) f.push_back(x);
    if (f.size() == 6 && f[0] == "C") {
      got[f[1]].columns.push_back(f[2]);
      EXPECT_EQ(f[5], "1") << line;  // column vectors, n x 1
      EXPECT_TRUE(f[3] == "double" || f[3] == "cell" || (f[3] == "int64" && f[2] == "seed")) << line;
    } else if (f.size() == 4 && f[0] == "V") {
      values[f[1]][f[2]].push_back(f[3].rfind("x:", 0) == 0 ? unhex(f[3].substr(2)) : f[3]);
    } else if (f.size() == 4 && f[0] == "U") {
      EXPECT_EQ(f[3], "struct") << line;
    } else if (!line.empty() && line != kOctaveExitNoise) {
      ADD_FAILURE() << "Octave said: " << line;
    }
  }
  for (auto& [name, e] : got) {
    const std::size_t n = values[name].empty() ? 0 : values[name].begin()->second.size();
    e.rows.assign(n, {});
    for (const auto& c : e.columns)
      for (std::size_t r = 0; r < n; ++r) e.rows[r].push_back(r < values[name][c].size() ? values[name][c][r] : "?");
  }
  return got;
}

TEST_F(Export, MatLoadsInOctaveWithTheSameNumbers) {
  // Octave is a project dependency (scripts/setup.sh): its absence is a failure.
  ASSERT_EQ(std::system("command -v octave-cli >/dev/null 2>&1"), 0) << "octave-cli is not installed (scripts/setup.sh installs octave)";
  for (auto what : {ExportWhat::passes, ExportWhat::ratings, ExportWhat::samples}) {
    SCOPED_TRACE(std::string(to_string(what)));
    const std::string out = dir.file(std::string(to_string(what)) + ".mat");
    EXPECT_EQ(export_session(db, ExportFormat::mat, what, out), std::vector<std::string>{out});
    expect_same(load_in_octave(out, dir.file(std::string(to_string(what)) + ".m")), expected(what));
  }
  // The classes and the units, asked of Octave directly.
  const std::string mat = dir.file("passes.mat");
  const std::string said =
      run("octave-cli --no-gui -q --eval \"s = load('" + mat +
          "'); printf('%s %s %s %s %s|', class(s.session.seed), class(s.pass.status), class(s.pass.rmste_deg), "
          "s.units.pass.rmste_deg, s.units.session.started_unix_s); printf('%d', s.session.seed == "
          "intmax('int64'))\" 2>/dev/null");
  EXPECT_EQ(said, "int64 cell double deg s since 1970-01-01 UTC|1");
}

// --- bad input
template <class F>
void expect_input_error(F f, const std::string& field, const std::string& says) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST_F(Export, UnknownFormatOrWhatIsRefusedNamingTheField) {
  expect_input_error([] { (void)parse_export_format("format", "xls"); }, "format",
                     "format = 'xls': must be csv, mat or json");
  expect_input_error([] { (void)parse_export_what("what", "frames"); }, "what",
                     "what = 'frames': must be samples, passes or ratings");
  EXPECT_EQ(parse_export_format("format", "mat"), ExportFormat::mat);
  EXPECT_EQ(parse_export_what("what", "ratings"), ExportWhat::ratings);
}

TEST_F(Export, AnOutputThatCannotBeWrittenIsRefusedNamingIt) {
  const std::string missing = dir.file("no/such/folder/x");
  for (auto f : {ExportFormat::csv, ExportFormat::mat, ExportFormat::json}) {
    SCOPED_TRACE(std::string(to_string(f)));
    expect_input_error(
        [&] { (void)export_session(db, f, ExportWhat::passes, missing); }, "out",
        "out = " + missing + ": cannot be written: the folder " + dir.file("no/such/folder") + " does not exist");
  }
  // A folder where the file should go, a file where the CSV folder should go.
  expect_input_error([&] { (void)export_session(db, ExportFormat::json, ExportWhat::passes, dir.path().string()); },
                     "out", "cannot be written: is a folder");
  expect_input_error([&] { (void)export_session(db, ExportFormat::mat, ExportWhat::passes, dir.path().string()); },
                     "out", "cannot be written: is a folder");
  expect_input_error([&] { (void)export_session(db, ExportFormat::csv, ExportWhat::passes, db); }, "out",
                     "is a file; a CSV export writes a folder");
}

TEST_F(Export, ADatabaseThatIsNotASessionIsRefusedNamingIt) {
  const std::string text = dir.file("notes.txt");
  std::ofstream(text) << "not a database, just some text that is long enough to fill a page header........\n";
  expect_input_error([&] { (void)export_session(text, ExportFormat::json, ExportWhat::passes, dir.file("a.json")); },
                     "db", "db = " + text + ": not a reckon session database");
  const std::string other = dir.file("other.db");
  {
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(other.c_str(), &h), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(h, "CREATE TABLE t(x); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(h);
  }
  expect_input_error([&] { (void)export_session(other, ExportFormat::csv, ExportWhat::passes, dir.file("c")); }, "db",
                     "db = " + other + ": not a reckon session database (PRAGMA application_id = 0)");
  expect_input_error(
      [&] { (void)export_session(dir.file("absent.db"), ExportFormat::mat, ExportWhat::passes, dir.file("m.mat")); },
      "db", "db = " + dir.file("absent.db"));
  const std::string empty = dir.file("empty.db");
  { SessionRecorder rec(empty); }  // the schema, but no begin_session
  expect_input_error([&] { (void)export_session(empty, ExportFormat::json, ExportWhat::passes, dir.file("a.json")); },
                     "db", "db = " + empty + ": not a reckon session database: it holds no session");
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.json")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("c")));
}

}  // namespace
}  // namespace reckon::record
