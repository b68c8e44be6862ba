// The Section 5.5 reproduction: shape, published numbers, and the pattern
// the physics gives (small Monte Carlo count).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/experiment.h"
#include "sim/reproduce.h"

namespace reckon::sim {
namespace {

TEST(Reproduce, Section55PatternAndPublishedColumns) {
  ReproduceOptions o;
  o.runs = 3;
  o.threads = 2;
  o.extras = false;
  const Reproduction r = reproduce_section55(o, RECKON_THESIS_DATA_DIR);
  ASSERT_EQ(r.variants.size(), 4u);
  EXPECT_EQ(r.variants[0].feedback, "alpha_q");
  EXPECT_EQ(r.variants[3].feedback, "alpha_q_theta_kalman");
  EXPECT_TRUE(r.task_synthetic);
  ASSERT_EQ(r.margins.size(), 6u);
  EXPECT_GT(r.margins[0].gain_margin_db, r.margins[5].gain_margin_db);  // margins shrink with delay
  for (const auto& v : r.variants) {
    ASSERT_EQ(v.points.size(), 6u);
    EXPECT_FALSE(std::isnan(v.points[0].published_compensated)) << v.name;
    // Uncompensated RMS grows with delay.
    EXPECT_GT(v.points[5].uncompensated.mean, v.points[0].uncompensated.mean + 0.1);
  }
  EXPECT_DOUBLE_EQ(r.variants[0].points[0].published_compensated, 1.4879);
  EXPECT_DOUBLE_EQ(r.variants[3].points[5].published_compensated, 0.9972);
  // The theta-using variants stay flat and beat no compensation at 200 ms.
  for (int k = 1; k < 4; ++k) {
    const auto& p = r.variants[static_cast<std::size_t>(k)].points;
    EXPECT_LT(std::abs(p[5].compensated.mean - p[0].compensated.mean), 0.05) << r.variants[static_cast<std::size_t>(k)].name;
    EXPECT_LT(p[5].compensated.mean, p[5].uncompensated.mean - 0.1);
  }
}

}  // namespace
}  // namespace reckon::sim
