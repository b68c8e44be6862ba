// The simulated UAV's plant: dead zone, travel limit, steady pitch rate from
// the short-period DC gain, noise statistics, seeded reproducibility.
#include <gtest/gtest.h>

#include <cmath>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "uav_plant.h"

using namespace reckon;

namespace {
constexpr double kDeg = M_PI / 180.0;
airframe::Aircraft uav_aircraft() { return airframe::load_catalogue_aircraft("utility-uav"); }
}  // namespace

TEST(UavPlant, StickInsideTheDeadZoneGivesNoResponse) {
  const auto ac = uav_aircraft();
  uav::UavPlant p(ac, 130, {}, {}, 1);
  p.set_stick(0.9 * ac.elevator_deadband_rad / ac.stick_gain);
  for (int i = 0; i < 1300; ++i) p.step();
  const auto t = p.telemetry();
  EXPECT_EQ(t.elevator_rad, 0.0);
  EXPECT_EQ(t.theta_rad, 0.0);
  EXPECT_EQ(t.q_rad_s, 0.0);
}

TEST(UavPlant, TravelLimitThenDeadZone) {
  const auto ac = uav_aircraft();  // 20 deg limit, 0.25 deg dead zone, 20 deg per unit stick
  uav::UavPlant p(ac, 130, {}, {}, 1);
  p.set_stick(2.0);  // twice full aft stick
  EXPECT_NEAR(p.elevator_command_rad(), -40 * kDeg, 1e-12);
  EXPECT_NEAR(p.elevator_rad(), -(20 - 0.25) * kDeg, 1e-12);
  p.set_stick(-0.1);
  EXPECT_NEAR(p.elevator_rad(), (2 - 0.25) * kDeg, 1e-12);
  EXPECT_THROW(p.set_stick(NAN), InputError);
}

TEST(UavPlant, SteadyPitchRateMatchesShortPeriodDcGain) {
  const auto ac = uav_aircraft();
  uav::UavPlant p(ac, 130, {}, {}, 1);
  p.set_stick(0.1);  // 2 deg aft command -> -1.75 deg elevator after the dead zone
  for (int i = 0; i < 130 * 30; ++i) p.step();
  const lti::StateSpace sp = ac.short_period();  // u = delta_e, y = q
  const double dc = (sp.D() - sp.C() * sp.A().inverse() * sp.B())(0, 0);
  const double q_ss = dc * (-1.75 * kDeg);
  EXPECT_GT(q_ss, 0.0);  // aft stick pitches the nose up
  EXPECT_NEAR(p.telemetry().true_q_rad_s, q_ss, 1e-6 * std::abs(q_ss));
}

TEST(UavPlant, SensorNoiseHasTheRequestedStandardDeviation) {
  const auto ac = uav_aircraft();
  uav::SensorNoise n;
  n.pitch_rad = 0.01;
  n.pitch_rate_rad_s = 0.05;
  uav::UavPlant p(ac, 130, {}, n, 5);
  const int N = 20000;
  double s = 0, s2 = 0, r2 = 0;
  for (int i = 0; i < N; ++i) {
    const auto t = p.telemetry();
    const double e = t.theta_rad - t.true_theta_rad;
    s += e;
    s2 += e * e;
    r2 += std::pow(t.q_rad_s - t.true_q_rad_s, 2);
  }
  EXPECT_NEAR(std::sqrt(s2 / N), 0.01, 0.01 * 0.03);  // 3% ~ 4 standard errors
  EXPECT_NEAR(std::sqrt(r2 / N), 0.05, 0.05 * 0.03);
  EXPECT_NEAR(s / N, 0.0, 4 * 0.01 / std::sqrt(N));
}

TEST(UavPlant, TurbulenceIsSeededAndMovesTheAircraft) {
  const auto ac = uav_aircraft();
  auto run = [&](std::uint64_t seed) {
    uav::UavPlant p(ac, 130, uav::turbulence_level("--turbulence", "moderate"), {}, seed);
    for (int i = 0; i < 1300; ++i) p.step();
    return p.telemetry().true_theta_rad;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
  EXPECT_GT(std::abs(run(3)), 1e-6);
  EXPECT_THROW(uav::turbulence_level("--turbulence", "stormy"), InputError);
  EXPECT_THROW(uav::UavPlant(ac, 0, {}, {}, 1), InputError);
}
