// A time-varying link in the loop (issue 7 items 7-8): delay profiles,
// the tracking horizon, dropouts (hold and "link lost"), reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "airframe/catalogue.h"
#include "common/error.h"
#include <filesystem>

#include "sim/experiment.h"
#include "sim/link_study.h"
#include "sim/monte_carlo.h"

namespace reckon::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The Section 5.5 loop (as reproduce sim / reproduce link) with the Kalman
// predictor and a link.
LoopConfig loop(const std::string& spec = "kalman:measure=alpha-q-theta-kalman,deadband=on") {
  LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.task = load_named_task("mil1797a-1a");
  c.pilot.kind = PilotKind::crossover;
  c.pilot.omega_c_rad_s = 1.5;
  c.pilot.delay_s = 0.25;
  c.pilot.neuromuscular_s = 0.1;
  c.pilot = resolve_pilot(c.pilot, c.aircraft.pilot_model());
  c.delays.downlink_s = 0.033;
  c.delays.uplink_s = c.aircraft.delay_s - 0.033;
  c.delays.mode = AdditionalDelayMode::interpolated;
  c.turbulence.kind = TurbulenceKind::von_karman_5_1;
  c.turbulence.sigma_w_m_s = 0.3048;
  c.gust.peak_m_s = 4 * 0.3048;
  c.gust.start_s = 20;
  c.plant.noise_theta_rad = std::sqrt(1.0 / 30) * kDeg;
  c.plant.noise_alpha_rad = std::sqrt(1.0 / 30) * kDeg;
  c.plant.noise_q_rad_s = std::sqrt(1.0 / 20) * kDeg;
  if (!spec.empty()) c.compensator = make_compensator_hook(spec, c.aircraft, {});
  return c;
}

const link::DelayProfile kRamp = link::DelayProfile::points({{0.0, 0.1}, {45.0, 0.4}});

TEST(LinkLoop, BadConfigurationsNameTheField) {
  LoopConfig c = loop();
  c.link.added_delay = kRamp;
  c.delays.mode = AdditionalDelayMode::frames;
  try {
    Simulation s(c);
    ADD_FAILURE() << "frames mode accepted with a varying delay";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "delays.mode");
  }
  c = loop();
  c.link.dropouts = {{5.0, 4.0}};
  EXPECT_THROW(Simulation s(c), InputError);
  c = loop("velocity");
  c.link.added_delay = kRamp;
  c.link.horizon = HorizonPolicy::tracking;
  try {
    Simulation s(c);
    ADD_FAILURE() << "the velocity predictor accepted a tracking horizon";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "horizon");
  }
}

TEST(LinkLoop, FixedHorizonIsTheScheduleMeanAndOracleFollowsTheShownSample) {
  LoopConfig c = loop();
  c.link.added_delay = kRamp;
  const RunResult f = Simulation(c).run(1);
  EXPECT_NEAR(f.link.horizon_mean_s, 0.25, 1e-12);  // the ramp's time average over the 45 s task
  c.link.horizon = HorizonPolicy::oracle;
  const RunResult o = Simulation(c).run(1);
  // Every frame after the first arrival is fresh: the oracle's horizon is
  // the shown sample's age minus the 33 ms downlink, exactly.
  EXPECT_EQ(o.link.stale_frames, 4);  // 0, 33, 67, 100 ms: before the first sample arrives at 133 ms
  EXPECT_LT(o.link.horizon_rms_error_s, 1e-12);
  EXPECT_NEAR(o.link.horizon_mean_s, 0.25 + 0.5 / 130, 1.5e-3);  // + half a telemetry period of sample age
}

TEST(LinkLoop, TrackingHorizonFollowsARampWithTheEwmaLag) {
  // Ramp 100 -> 400 ms over 45 s: slope r = 6.67 ms/s. The EWMA (gain g =
  // 1/16 per 30 Hz frame) lags a ramp by r (1 - g) / (g 30 Hz) = 3.33 ms;
  // the measured latency exceeds d(t) by the shown sample's age within its
  // 7.7 ms telemetry period (mean 3.85 ms) and up to 1 ms of stamp
  // truncation (mean 0.5 ms), and falls short by d's growth over the
  // sample's flight, r (0.033 + d) = 1.89 ms at the mean delay: expected
  // mean horizon - d(t) = -3.33 + 3.85 + 0.5 - 1.89 = -0.87 ms.
  LoopConfig c = loop();
  c.link.added_delay = kRamp;
  c.link.horizon = HorizonPolicy::tracking;
  TimeHistory h;
  Simulation(c).run(3, &h);
  double sum = 0, worst = 0;
  int n = 0;
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    if (h.t[k] < 5) continue;
    const double e = h.horizon_s[k] - kRamp.at(h.t[k]);
    sum += e;
    worst = std::max(worst, std::abs(e));
    ++n;
  }
  EXPECT_NEAR(sum / n, -0.87e-3, 0.5e-3);
  EXPECT_LT(worst, 6e-3);
}

TEST(LinkLoop, TrackingHorizonSettlesAfterAJumpWithItsTimeConstant) {
  // 100 -> 250 ms at 10 s. The first late sample arrives at 10.283 s; from
  // then the EWMA closes the 150 ms gap as (15/16)^n per frame (time
  // constant 1 / (30 ln(16/15)) = 0.52 s): 0.15 (15/16)^6.5 = 99 ms left at
  // 10.5 s, under 1 ms from 13 s on (+ the 4.4 ms mean sample age and stamp bias).
  LoopConfig c = loop();
  const link::DelayProfile jump = link::DelayProfile::points({{0.0, 0.1}, {10.0, 0.1}, {10.0, 0.25}});
  c.link.added_delay = jump;
  c.link.horizon = HorizonPolicy::tracking;
  TimeHistory h;
  Simulation(c).run(5, &h);
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    const double t = h.t[k];
    if (std::abs(t - 10.5) < 1e-9) {
      EXPECT_NEAR(h.horizon_s[k], 0.25 - 0.099, 0.015) << "smoothed, not an oracle";
    }
    if (t >= 13 && t < 20) {
      ASSERT_NEAR(h.horizon_s[k], 0.25 + 0.0044, 3e-3) << t;
    }
  }
}

TEST(LinkLoop, DropoutHoldsThenFreezesTheDisplayAsLinkLost) {
  // 2 s dropout at 20 s and 0.2 s at 30 s on a constant 100 ms link: the
  // last sample before 20 s arrived by 20.0 s, the link is lost after
  // 0.3 s of silence (link::kDefaultLinkTimeout_s) and back at the first
  // frame after 22.0 s: 1.7 s lost, one loss; the short one only makes
  // stale frames (6 at 30 Hz).
  LoopConfig c = loop();
  c.link.added_delay = link::DelayProfile::points({{0.0, 0.1}});
  c.link.dropouts = {{20.0, 22.0}, {30.0, 30.2}};
  TimeHistory h;
  const RunResult r = Simulation(c).run(2, &h);
  EXPECT_EQ(r.link.losses, 1);
  EXPECT_NEAR(r.link.lost_s, 1.7, 2.0 / 30);
  EXPECT_NEAR(r.link.stale_frames, 4 + 60 + 6, 2);
  double frozen = NAN, first_lost = NAN, last_lost = NAN;
  bool moved_while_stale = false;
  for (std::size_t k = 1; k < h.t.size(); ++k) {
    const double t = h.t[k];
    if (h.link_lost[k] > 0) {
      if (std::isnan(frozen)) {
        frozen = h.theta_shown[k];
        first_lost = t;
      }
      ASSERT_EQ(h.theta_shown[k], frozen) << "display moved while the link was lost, t = " << t;
      last_lost = t;
    }
    // Stale but not yet lost: the Kalman predictor keeps predicting from its held estimate.
    if (t > 20.05 && t < 20.25 && h.theta_shown[k] != h.theta_shown[k - 1]) moved_while_stale = true;
    if (t > 29 && t < 31) {
      ASSERT_EQ(h.link_lost[k], 0.0) << t;
    }
  }
  EXPECT_NEAR(first_lost, 20.3, 0.05);
  EXPECT_NEAR(last_lost, 22.0, 0.05);
  EXPECT_TRUE(moved_while_stale);
}

TEST(LinkExperiment, ExampleFileAndBadLinkTables) {
  // The documented example (src/sim/examples/link-tracking-1a.toml).
  const std::filesystem::path file =
      std::filesystem::path(RECKON_DATA_DIR).parent_path() / "src" / "sim" / "examples" / "link-tracking-1a.toml";
  const Experiment e = load_experiment(file);
  const LinkConditions& L = e.config.link;
  ASSERT_TRUE(L.active());
  EXPECT_DOUBLE_EQ(L.added_delay->at(22.5), 0.25);
  EXPECT_DOUBLE_EQ(L.added_delay->max_s(), 0.4);
  ASSERT_EQ(L.dropouts.size(), 1u);
  EXPECT_DOUBLE_EQ(L.dropouts[0].start_s, 20.0);
  EXPECT_DOUBLE_EQ(L.dropouts[0].end_s, 22.0);
  EXPECT_EQ(L.horizon, HorizonPolicy::tracking);
  const RunResult r = Simulation(e.config).run(derive_seed(e.seed, 0, 0));
  EXPECT_EQ(r.link.losses, 1);
  EXPECT_NEAR(r.link.lost_s, 1.7, 2.0 / 30);
  EXPECT_NEAR(r.link.horizon_mean_s, 0.25, 0.01);  // tracks the ramp (mean 250 ms + sample age)

  const std::string head =
      "aircraft = \"utility-uav\"\n[delays]\nmode = \"interpolated\"\n[pilot]\nmodel = \"neal_smith\"\ngain = 1\n";
  auto field_of = [&](const std::string& link) {
    try {
      parse_experiment(head + "[link]\n" + link, {});
    } catch (const InputError& err) {
      return err.field();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(field_of("delay_points_s = [[0, 0.1], [1]]\n"), "link.delay_points_s");
  EXPECT_EQ(field_of("delay_points_s = [[1, 0.1], [0, 0.2]]\n"), "link.delay_points_s t_s");
  EXPECT_EQ(field_of("dropouts_s = [[5, 4]]\n"), "link.dropouts");
  EXPECT_EQ(field_of("horizon = \"psychic\"\n"), "link.horizon");
  EXPECT_EQ(field_of("horizn = \"fixed\"\n"), "link.horizn");
  EXPECT_EQ(field_of("timeout_s = 0\n"), "link.timeout_s");
  EXPECT_EQ(field_of("delay_points_s = [[0, 0.1]]\n"), "(accepted)");
}

TEST(LinkLoop, SameSeedSameResultsWhateverTheThreads) {
  std::vector<PointSpec> pts;
  for (HorizonPolicy p : {HorizonPolicy::fixed, HorizonPolicy::tracking}) {
    LoopConfig c = loop();
    c.link.added_delay = kRamp;
    c.link.dropouts = {{20.0, 21.0}};
    c.link.horizon = p;
    pts.push_back({pts.size(), c});
  }
  const auto one = run_points(pts, 6, 11, 1), two = run_points(pts, 6, 11, 2);
  for (std::size_t p = 0; p < pts.size(); ++p)
    for (std::size_t r = 0; r < 6; ++r) {
      EXPECT_EQ(one[p].runs[r].metrics.rmste_rad, two[p].runs[r].metrics.rmste_rad);
      EXPECT_EQ(one[p].runs[r].link.horizon_mean_s, two[p].runs[r].link.horizon_mean_s);
      EXPECT_EQ(one[p].runs[r].link.lost_s, two[p].runs[r].link.lost_s);
    }
  // Different runs do differ (the noise is there).
  EXPECT_NE(one[1].runs[0].metrics.rmste_rad, one[1].runs[1].metrics.rmste_rad);
}

}  // namespace
}  // namespace reckon::sim
