// `reckon stats ... --db`: a session database written through
// SessionRecorder (as the station writes it) is analysed as the equivalent
// CSV table is. The test writes both from the same values: the database
// through the recorder, the CSV with the pass_summary columns in %.17g. It
// checks read_session_passes cell by cell, then runs the reckon binary on
// both and compares the statistics, and checks a small case by hand
// (means, standard deviations and the 90 % confidence intervals with the
// thesis's printed t values, t(0.95, 1) = 6.314 and t(0.95, 2) = 2.920).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/number.h"
#include "record/session_recorder.h"
#include "studies/session_table.h"

namespace reckon::studies {
namespace {

using nlohmann::json;
using namespace reckon::record;

class TempDir {
 public:
  TempDir() {
    std::string t = (std::filesystem::temp_directory_path() / "reckon-session-stats-XXXXXX").string();
    if (!mkdtemp(t.data())) std::abort();
    path_ = t;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// One analysed pass: what the test hands the recorder and writes in the CSV.
struct Flown {
  int point, rp;
  double delay_s;
  const char* task;
  PassMetrics m;
  int chr, pior;
};

// RP 1 is a pilot, RP 4 a flight-test engineer (Appendix F's groups).
const std::vector<Flown> kRated = {
    {1111, 1, 0.033, "1A", {0.2134, 1.1, 1.25, 91.5, 99.25}, 3, 1},
    {1141, 4, 0.033, "1A", {0.2155, 1.3, 1.5, 85.0, 98.0}, 4, 2},
    {1112, 1, 0.100, "1A", {0.3141, 2.2, 2.75, 60.125, 90.5}, 5, 3},
    {1142, 4, 0.100, "1A", {0.3298, 2.9, 3.0625, 55.5, 88.0}, 7, 4},
    {1112, 1, 0.100, "1A", {0.3302, 2.45, 2.5, 70.0, 92.0}, 6, 3},
    {1141, 4, 0.033, "1A", {0.2201, 1.2000000000000002, 1.625, 80.0, 96.0}, 4, 1},
};

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

class SessionStats : public ::testing::Test {
 protected:
  void SetUp() override {
    db = dir.file("s.db");
    csv = dir.file("s.csv");
    {
      SessionRecorder rec(db);
      rec.begin_session({});
      rec.add_pilot({1, 2500, PilotRole::pilot});
      rec.add_pilot({4, 300, PilotRole::flight_test_engineer});
      for (int n : {1111, 1112, 1141, 1142}) {
        TestPoint p;
        p.number = n;
        p.added_delay_s = n % 10 == 1 ? 0.033 : 0.100;
        p.planned_order = n % 10;
        rec.add_test_point(p);
      }
      for (const auto& f : kRated) {
        const PassId id = rec.begin_pass(f.point, f.rp);
        Sample s;
        s.t_s = 0.5;
        ASSERT_TRUE(rec.record_sample(id, s));
        rec.end_pass(id, f.m);
        rec.add_rating({id, f.chr, f.pior, "comment, with a comma", 0});
      }
      // Left out of every statistic, each for its own reason: a pass rated
      // CHR 10 and then voided (it would move the 100 ms mean), a complete
      // pass never rated, and a pass the station was killed in.
      const PassId voided = rec.begin_pass(1142, 4);
      rec.end_pass(voided, {0.3, 9.0, 9.0, 1.0, 2.0});
      rec.add_rating({voided, 10, 6, "lost control", 0});
      rec.void_pass(voided, "stick unplugged");
      const PassId unrated = rec.begin_pass(1111, 1);
      rec.end_pass(unrated, {0.2, 8.0, 8.0, 1.0, 2.0});
      const PassId killed = rec.begin_pass(1112, 1);
      Sample s;
      ASSERT_TRUE(rec.record_sample(killed, s));
      rec.flush();
    }
    SessionRecorder again(db);
    ASSERT_EQ(again.resume().marked_incomplete.size(), 1u);

    // The equivalent CSV: the pass_summary columns the analyses use.
    std::ofstream out(csv);
    out << "test_point,tau_d_ms,tau_d_true_ms,rp,group,task,pior,chr,rmste_deg,rmsde_deg,pct_desired,pct_adequate\n";
    for (const auto& f : kRated)
      out << f.point << ',' << g17(f.delay_s * 1000.0) << ',' << g17(f.m.achieved_delay_s * 1000.0) << ',' << f.rp
          << ',' << (f.rp <= 3 ? "Pilot" : "FTE") << ',' << f.task << ',' << f.pior << ',' << f.chr << ','
          << g17(f.m.rmste_deg) << ',' << g17(f.m.rmsde_deg) << ',' << g17(f.m.percent_desired) << ','
          << g17(f.m.percent_adequate) << '\n';
    // The unrated complete pass: its metrics, no rating.
    out << "1111," << g17(unrated_delay_ms()) << ",200,1,Pilot,1A,,,8,8,1,2\n";
  }

  // Test point 1111's planned delay (the unrated pass flew it).
  static double unrated_delay_ms() {
    for (const auto& f : kRated)
      if (f.point == 1111) return f.delay_s * 1000.0;
    return -1;
  }

  // Runs reckon with `args` and returns its one JSON document (stderr to a file).
  json reckon(const std::string& args, int expect_exit = 0) {
    const std::string err = dir.file("stderr.txt");
    const std::string cmd = std::string("'") + RECKON_BIN + "' " + args + " 2>'" + err + "'";
    FILE* p = popen(cmd.c_str(), "r");
    EXPECT_NE(p, nullptr);
    std::string out;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int status = pclose(p);
    std::ifstream e(err);
    last_stderr.assign(std::istreambuf_iterator<char>(e), {});
    EXPECT_TRUE(WIFEXITED(status)) << cmd;
    EXPECT_EQ(WEXITSTATUS(status), expect_exit) << cmd << ": " << last_stderr;
    if (expect_exit != 0) return {};
    return json::parse(out);
  }

  TempDir dir;
  std::string db, csv, last_stderr;
};

TEST_F(SessionStats, TableHoldsTheRatedCompletePassesExactly) {
  const SessionPasses s = read_session_passes(db);
  EXPECT_EQ(s.excluded.voided, 1u);
  EXPECT_EQ(s.excluded.incomplete, 1u);
  EXPECT_EQ(s.excluded.open, 0u);
  EXPECT_EQ(s.unrated, 1u);
  ASSERT_EQ(s.table.rows.size(), kRated.size() + 1);
  // The unrated pass (flown after the rated ones): its metrics, empty ratings.
  const std::size_t u = kRated.size();
  EXPECT_EQ(s.table.text(u, s.table.column("chr")), "");
  EXPECT_EQ(s.table.text(u, s.table.column("pior")), "");
  EXPECT_EQ(*s.table.number(u, s.table.column("rmste_deg")), 8.0);
  EXPECT_EQ(*s.table.number(u, s.table.column("tau_d_ms")), unrated_delay_ms());
  const auto col = [&](const char* c) { return s.table.column(c); };
  for (std::size_t i = 0; i < kRated.size(); ++i) {
    const Flown& f = kRated[i];
    EXPECT_EQ(s.table.text(i, col("test_point")), std::to_string(f.point));
    EXPECT_EQ(s.table.text(i, col("rp")), std::to_string(f.rp));
    EXPECT_EQ(s.table.text(i, col("group")), f.rp <= 3 ? "Pilot" : "FTE");
    EXPECT_EQ(s.table.text(i, col("task")), f.task);
    EXPECT_EQ(s.table.text(i, col("kind")), "matrix");
    EXPECT_EQ(s.table.text(i, col("compensation")), "none");
    EXPECT_EQ(s.table.text(i, col("comment")), "comment, with a comma");
    // Every number is the double handed to the recorder (== , not near).
    EXPECT_EQ(*s.table.number(i, col("tau_d_ms")), f.delay_s * 1000.0);
    EXPECT_EQ(*s.table.number(i, col("tau_d_true_ms")), f.m.achieved_delay_s * 1000.0);
    EXPECT_EQ(*s.table.number(i, col("rmste_deg")), f.m.rmste_deg);
    EXPECT_EQ(*s.table.number(i, col("rmsde_deg")), f.m.rmsde_deg);
    EXPECT_EQ(*s.table.number(i, col("pct_desired")), f.m.percent_desired);
    EXPECT_EQ(*s.table.number(i, col("pct_adequate")), f.m.percent_adequate);
    EXPECT_EQ(*s.table.number(i, col("chr")), f.chr);
    EXPECT_EQ(*s.table.number(i, col("pior")), f.pior);
  }
  // 1.2000000000000002 needs 17 digits: SQLite's own text (15) would lose it.
  EXPECT_EQ(s.table.text(5, col("rmste_deg")), "1.2000000000000002");
}

TEST_F(SessionStats, DescribeByHand) {
  // CHR at 33 ms: 3, 4, 4; at 100 ms: 5, 7, 6 (the voided CHR 10 left out).
  const json d = reckon("stats describe --db '" + db + "' --value chr --by tau_d_ms --json");
  EXPECT_EQ(d["excluded_passes"], json({{"voided", 1}, {"incomplete", 1}, {"open", 0}}));
  EXPECT_EQ(d["unrated_passes"], 1);
  EXPECT_EQ(d["db"], db);
  ASSERT_EQ(d["rows"].size(), 2u);
  const json& a = d["rows"][0];
  const json& b = d["rows"][1];
  EXPECT_EQ(a["key"]["tau_d_ms"], 33);
  EXPECT_EQ(a["n"], 3);
  const double mean_a = 11.0 / 3.0, std_a = std::sqrt((2 * std::pow(1.0 / 3.0, 2) + std::pow(2.0 / 3.0, 2)) / 2);
  EXPECT_NEAR(a["mean"].get<double>(), mean_a, 1e-12);
  EXPECT_NEAR(a["std"].get<double>(), std_a, 1e-12);  // 0.57735
  EXPECT_NEAR(a["lower_ci"].get<double>(), mean_a - 2.920 * std_a / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(a["upper_ci"].get<double>(), mean_a + 2.920 * std_a / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(b["key"]["tau_d_ms"], 100);
  EXPECT_EQ(b["n"], 3);
  EXPECT_NEAR(b["mean"].get<double>(), 6.0, 1e-12);
  EXPECT_NEAR(b["std"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(b["lower_ci"].get<double>(), 6.0 - 2.920 / std::sqrt(3.0), 1e-12);  // 4.31414
  EXPECT_NEAR(b["upper_ci"].get<double>(), 6.0 + 2.920 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(b["min"], 5.0);
  EXPECT_EQ(b["max"], 7.0);

  // Pilot (RP 1) at 33 ms: CHR 3 alone; FTE (RP 4): 4, 4 (std 0, CI a point).
  const json g = reckon("stats describe --db '" + db + "' --value chr --by tau_d_ms --groups rp --json");
  bool seen_fte = false, seen_pilot = false;
  for (const auto& r : g["rows"]) {
    if (r["key"]["tau_d_ms"] != 33) continue;
    if (r["group"] == "FTE") {
      seen_fte = true;
      EXPECT_EQ(r["n"], 2);
      EXPECT_EQ(r["mean"], 4.0);
      EXPECT_EQ(r["std"], 0.0);
    }
    if (r["group"] == "Pilot") {
      seen_pilot = true;
      EXPECT_EQ(r["n"], 1);
      EXPECT_EQ(r["mean"], 3.0);
      EXPECT_TRUE(r["std"].is_null());  // N = 1: undefined, not NaN
    }
  }
  EXPECT_TRUE(seen_fte && seen_pilot);
  // The recorded roles (RP 1 pilot, RP 4 flight-test engineer) group alike.
  const json role = reckon("stats describe --db '" + db + "' --value chr --by tau_d_ms --groups role --json");
  EXPECT_EQ(role["rows"], g["rows"]);

  // Two pilots' worth by hand (6.314 for N = 2): RMSTE of RP 4 at 33 ms,
  // 1.3 and 1.2000000000000002.
  const json t = reckon("stats describe --db '" + db +
                        "' --value rmste_deg --by tau_d_ms,rp --exclude tau_d_ms=100 --json");
  ASSERT_EQ(t["rows"].size(), 2u);
  const json& r4 = t["rows"][1];
  EXPECT_EQ(r4["key"]["rp"], 4);
  const double m4 = (1.3 + 1.2000000000000002) / 2, s4 = std::fabs(1.3 - 1.2000000000000002) / std::sqrt(2.0);
  EXPECT_NEAR(r4["mean"].get<double>(), m4, 1e-14);
  EXPECT_NEAR(r4["std"].get<double>(), s4, 1e-14);
  EXPECT_NEAR(r4["upper_ci"].get<double>(), m4 + 6.314 * s4 / std::sqrt(2.0), 1e-13);
}

TEST_F(SessionStats, EveryAnalysisMatchesTheEquivalentCsv) {
  const std::vector<std::string> analyses = {
      "stats describe --value chr --by tau_d_ms --groups rp",
      "stats describe --value rmste_deg --by tau_d_ms,task",
      "stats describe --value pct_desired --by test_point --t-values exact",
      "stats ttest --value chr --compare rp --by tau_d_ms",
      "stats ttest --value rmste_deg --compare group=Pilot,FTE --by tau_d_ms",
      "stats chi2 --value pior --compare rp --by tau_d_ms",
      "stats rsm --response rmste_deg --factors tau_d_ms,group:Pilot/FTE --select none",
  };
  for (const auto& a : analyses) {
    SCOPED_TRACE(a);
    json from_db = reckon(a + " --db '" + db + "' --json");
    json from_csv = reckon(a + " --data '" + csv + "' --json");
    // Where the rows came from differs; nothing else may.
    EXPECT_EQ(from_db["excluded_passes"]["voided"], 1);
    EXPECT_EQ(from_db["unrated_passes"], 1);
    for (const char* k : {"db", "data", "table", "excluded_passes", "unrated_passes"}) {
      from_db.erase(k);
      from_csv.erase(k);
    }
    EXPECT_EQ(from_db, from_csv);
  }
}

TEST_F(SessionStats, BadInputIsOneLineNamingTheField) {
  reckon("stats describe --db '" + dir.file("none.db") + "' --value chr --json", 2);
  EXPECT_NE(last_stderr.find("db = " + dir.file("none.db")), std::string::npos) << last_stderr;
  reckon("stats describe --db '" + csv + "' --value chr --json", 2);  // a CSV is not a session database
  EXPECT_NE(last_stderr.find("not a reckon session database"), std::string::npos) << last_stderr;
  reckon("stats describe --db '" + db + "' --value cooper --json", 2);
  EXPECT_NE(last_stderr.find("column = 'cooper'"), std::string::npos) << last_stderr;
  EXPECT_NE(last_stderr.find("pass_summary"), std::string::npos) << last_stderr;
  EXPECT_EQ(std::count(last_stderr.begin(), last_stderr.end(), '\n'), 1) << last_stderr;
}

}  // namespace
}  // namespace reckon::studies
