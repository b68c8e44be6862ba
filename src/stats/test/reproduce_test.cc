// Every number of Appendix F that the published raw data support, to its
// printed digits; the 12 that they cannot support are known and explained.
#include "stats/reproduce.h"

#include <gtest/gtest.h>

#include <cmath>

namespace reckon::stats {
namespace {

const std::filesystem::path kThesis = RECKON_THESIS_DATA_DIR;

TEST(Reproduce, DescriptiveTablesMatchThePrintedDigits) {
  const StatsReproduction r = reproduce_stats(kThesis);
  ASSERT_EQ(r.tables.size(), 13u);
  std::size_t values = 0, exact = 0, rounding = 0, known = 0;
  for (const auto& t : r.tables)
    for (const auto& v : t.values) {
      ++values;
      SCOPED_TRACE(v.table + " " + v.group + " " + v.key + " " + v.statistic + " published " + v.published_text);
      ASSERT_TRUE(v.ours.has_value());
      EXPECT_NE(v.agreement, Agreement::differs) << "ours " << *v.ours;
      if (v.agreement == Agreement::exact) ++exact;
      if (v.agreement == Agreement::within_rounding) {
        ++rounding;
        EXPECT_LE(std::fabs(*v.difference), 1.15e-4);  // README: at most 1.14 units of the last digit
      }
      if (v.agreement == Agreement::not_reproducible) {
        ++known;
        // README: only the RP lower bounds of F.16-F.19, computed with t = 2.920 (df 2).
        EXPECT_EQ(v.group, "RP");
        EXPECT_EQ(v.statistic, "lower_ci");
        EXPECT_TRUE(v.table == "F.16" || v.table == "F.17" || v.table == "F.18" || v.table == "F.19");
        EXPECT_NE(v.reason.find("t = 2.920 (df = 2)"), std::string::npos) << v.reason;
      }
    }
  EXPECT_EQ(values, 1365u);  // 195 rows x 7 statistics
  EXPECT_EQ(known, 12u);
  EXPECT_EQ(exact + rounding + known, values);
  EXPECT_EQ(rounding, 42u);
}

TEST(Reproduce, ExampleValuesOfTableF16) {
  // F.16 RP 67 ms: mean 3.0000, CI printed 2.2461 / 3.5203; the symmetric
  // interval from the raw data is 2.4797 / 3.5203.
  const StatsReproduction r = reproduce_stats(kThesis);
  for (const auto& v : r.tables[9].values) {
    if (v.group != "RP" || v.key != "67") continue;
    if (v.statistic == "lower_ci") {
      EXPECT_NEAR(*v.ours, 2.4797, 5e-5);
      EXPECT_EQ(v.agreement, Agreement::not_reproducible);
    }
    if (v.statistic == "upper_ci") {
      EXPECT_EQ(v.agreement, Agreement::exact);
    }
  }
}

TEST(Reproduce, ResponseSurfaceModels) {
  const StatsReproduction r = reproduce_stats(kThesis);
  ASSERT_EQ(r.models.size(), 8u);
  for (const auto& m : r.models) {
    SCOPED_TRACE(m.spec.id);
    // F.6: with the RP-type block, forward selection also admits Cm_de
    // (p = 0.089 < 0.10); the thesis stops at Cm_q. Every other term set agrees.
    EXPECT_EQ(m.same_terms, m.spec.id != "F.6") << "our refit: " << m.ours_printed;
    for (const auto& t : m.terms) {
      SCOPED_TRACE(t.name);
      const bool aero_intercept = !m.spec.natural.empty() && t.name == "intercept";
      if (aero_intercept) {
        EXPECT_EQ(t.agreement, Agreement::differs) << t.ours;  // F.3-F.6, see docs/stats.md
      } else {
        EXPECT_EQ(t.agreement, Agreement::exact) << t.ours;
      }
    }
  }
  // Our intercepts of F.3-F.6 in the printed units (mean response minus the
  // nominal-derivative offset).
  EXPECT_NEAR(r.models[0].terms[0].ours, 1.7500, 5e-5);
  EXPECT_NEAR(r.models[1].terms[0].ours, 3.1667, 5e-5);
  EXPECT_NEAR(r.models[2].terms[0].ours, 1.2220, 5e-5);
  EXPECT_NEAR(r.models[3].terms[0].ours, 0.83825, 5e-5);
}

}  // namespace
}  // namespace reckon::stats
