// The statistical conclusions Appendix F states in words, regenerated from the
// raw tables: Welch t-tests at each delay and the overall chi-square tests, at
// the thesis's 90 % confidence.
#include <gtest/gtest.h>

#include <set>

#include "stats/chi_square.h"
#include "stats/groups.h"
#include "stats/thesis_tables.h"
#include "stats/welch.h"

namespace reckon::stats {
namespace {

const std::filesystem::path kThesis = RECKON_THESIS_DATA_DIR;

struct Levels {
  std::vector<std::string> keys;
  std::vector<std::vector<double>> a, b;
};

// Samples of `value` at each level of `by` in A (rows where `col` is `va`,
// or Pilot for col == "rp") and B.
Levels split(const Table& ta, const Table& tb, const std::string& value, const std::string& by, const std::string& ga,
             const std::string& gb) {
  Levels out;
  const auto grouping = ga.empty() ? Grouping::none : Grouping::rp;
  const auto sa = split_samples(ta, value, {by}, grouping);
  const auto sb = split_samples(tb, value, {by}, grouping);
  for (const auto& x : sa) {
    if (!ga.empty() && x.group != ga) continue;
    for (const auto& y : sb) {
      if (!gb.empty() && y.group != gb) continue;
      if (std::stod(x.key.at(by)) != std::stod(y.key.at(by))) continue;
      out.keys.push_back(x.key.at(by));
      out.a.push_back(x.values);
      out.b.push_back(y.values);
    }
  }
  return out;
}

std::set<std::string> different_levels(const Levels& l) {
  std::set<std::string> out;
  for (std::size_t i = 0; i < l.keys.size(); ++i)
    if (welch_t_test(l.a[i], l.b[i], 0.10).significant.value_or(false)) out.insert(l.keys[i]);
  return out;
}

bool overall_different(const Levels& l) {
  std::vector<ChiSquareLevel> lv;
  for (std::size_t i = 0; i < l.keys.size(); ++i) lv.push_back({l.keys[i], l.a[i], l.b[i]});
  return chi_square_compare(lv).significant.value();
}

Table simulator_session(int session) {
  Table t = load_raw_table(kThesis, "t5_1_f7_simulator_pior.csv");
  Table out = t;
  out.rows.clear();
  for (const auto& r : t.rows)
    if (r[t.column("session")] == std::to_string(session)) out.rows.push_back(r);
  return out;
}

using S = std::set<std::string>;

TEST(ThesisConclusions, BaselinePilotsAgainstFtes) {
  // F.2.2.1: "baseline Cooper-Harper ratings were different among pilots and
  // FTEs at 33 msec and at 67 msec ... baseline RMSTE was different ... at
  // 67 msec"; chi-square: no overall difference for PIOR, CHR, RMSTE.
  const Table b = load_raw_table(kThesis, "f3_baseline_processed.csv");
  EXPECT_EQ(different_levels(split(b, b, "pior", "tau_d_ms", "Pilot", "FTE")), S{});
  EXPECT_EQ(different_levels(split(b, b, "chr", "tau_d_ms", "Pilot", "FTE")), (S{"33", "67"}));
  EXPECT_EQ(different_levels(split(b, b, "rmste_deg", "tau_d_ms", "Pilot", "FTE")), S{"67"});
  for (const char* v : {"pior", "chr", "rmste_deg"}) EXPECT_FALSE(overall_different(split(b, b, v, "tau_d_ms", "Pilot", "FTE"))) << v;
}

TEST(ThesisConclusions, NoSimulatorLearningCurve) {
  // F.2.3: sessions different at 450 msec only; chi-square: no learning curve.
  const Levels l = split(simulator_session(1), simulator_session(2), "pior", "tau_d_ms", "", "");
  EXPECT_EQ(l.keys.size(), 9u);
  EXPECT_EQ(different_levels(l), S{"450"});
  EXPECT_FALSE(overall_different(l));
}

TEST(ThesisConclusions, PredictorPilotsAgainstFtes) {
  // F.3.2: RMSTE different at 167 msec (the text says RMSDE twice; the first
  // is RMSTE by elimination), RMSDE at 167, 200 and 400 msec; chi-square: no
  // overall difference for PIOR, CHR, RMSTE, RMSDE.
  const Table p = load_raw_table(kThesis, "f9_f10_predictor.csv");
  EXPECT_EQ(different_levels(split(p, p, "pior", "tau_d_ms", "Pilot", "FTE")), S{});
  EXPECT_EQ(different_levels(split(p, p, "chr", "tau_d_ms", "Pilot", "FTE")), S{});
  EXPECT_EQ(different_levels(split(p, p, "rmste_deg", "tau_d_ms", "Pilot", "FTE")), S{"167"});
  EXPECT_EQ(different_levels(split(p, p, "rmsde_deg", "tau_d_ms", "Pilot", "FTE")), (S{"167", "200", "400"}));
  for (const char* v : {"pior", "chr", "rmste_deg", "rmsde_deg"})
    EXPECT_FALSE(overall_different(split(p, p, v, "tau_d_ms", "Pilot", "FTE"))) << v;
}

TEST(ThesisConclusions, BaselineAgainstPredictor) {
  // F.3.2: overall no difference in PIOR and RMSTE, a difference in CHR; the
  // t-tests find PIOR different at 133 and 200 msec.
  const Table b = load_raw_table(kThesis, "f3_baseline_processed.csv");
  const Table p = load_raw_table(kThesis, "f9_f10_predictor.csv");
  EXPECT_EQ(different_levels(split(b, p, "pior", "tau_d_ms", "", "")), (S{"133", "200"}));
  EXPECT_FALSE(overall_different(split(b, p, "pior", "tau_d_ms", "", "")));
  EXPECT_FALSE(overall_different(split(b, p, "rmste_deg", "tau_d_ms", "", "")));
  EXPECT_TRUE(overall_different(split(b, p, "chr", "tau_d_ms", "", "")));
}

TEST(ThesisConclusions, DelayUncertaintyPilotsAgainstFtes) {
  // F.4.1.1: no difference between pilots and FTEs at any compensated delay.
  const Table u = load_raw_table(kThesis, "f15_delay_uncertainty.csv");
  for (const char* v : {"pior", "chr", "rmste_deg", "rmsde_deg"})
    EXPECT_EQ(different_levels(split(u, u, v, "tau_d_comp_ms", "Pilot", "FTE")), S{}) << v;
}

}  // namespace
}  // namespace reckon::stats
