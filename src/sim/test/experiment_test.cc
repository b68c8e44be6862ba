// Experiment files and the compensator seam.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "lti/time_response.h"
#include "sim/experiment.h"
#include "sim/monte_carlo.h"
#include "test_ocm_model.h"

namespace reckon::sim {
namespace {

const char* kGood = R"(
name = "test"
aircraft = "utility-uav"
seed = 3
runs = 4
duration_s = 8
[delays]
additional_ms = 100
[pilot]
model = "crossover"
omega_c_rad_s = 1.5
delay_s = 0.25
[task]
name = "mil1797a-1a"
[turbulence]
model = "von_karman_5_1"
sigma_w_ft_s = 1.0
[gust]
peak_ft_s = 4
start_s = 2
[sensor_noise]
theta_deg = 0.1
[meta]
anything = "goes"
)";

std::string field_of(const std::string& text) {
  try {
    parse_experiment(text, {});
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(Experiment, ParsesAllSections) {
  const Experiment e = parse_experiment(kGood, {});
  EXPECT_EQ(e.name, "test");
  EXPECT_EQ(e.runs, 4);
  EXPECT_EQ(e.seed, 3u);
  EXPECT_DOUBLE_EQ(e.config.delays.additional_s, 0.1);
  EXPECT_NEAR(e.config.delays.uplink_s, 0.150, 1e-12);
  EXPECT_NEAR(e.config.delays.downlink_s, 0.033, 1e-12);
  EXPECT_EQ(e.config.pilot.kind, PilotKind::crossover);
  EXPECT_GT(e.config.pilot.gain, 0);  // resolved from omega_c
  EXPECT_TRUE(e.config.task.synthetic);
  EXPECT_NEAR(e.config.gust.peak_m_s, 4 * 0.3048, 1e-12);
  EXPECT_NEAR(e.config.plant.noise_theta_rad, 0.1 * std::numbers::pi / 180, 1e-15);
  Simulation sim(e.config);
  const RunResult r = sim.run(derive_seed(3, 0, 0));
  EXPECT_GT(r.metrics.rmste_rad, 0);
  EXPECT_LT(r.metrics.rmste_rad, 0.1);
  EXPECT_FALSE(r.metrics.diverged);
}

TEST(Experiment, BadFilesNameTheField) {
  EXPECT_EQ(field_of(replace(kGood, "omega_c_rad_s = 1.5", "omega_c_rad_s = -1")), "pilot.omega_c_rad_s");
  EXPECT_EQ(field_of(replace(kGood, "omega_c_rad_s = 1.5", "omega_c_rad_z = 1.5")), "pilot.omega_c_rad_z");
  EXPECT_EQ(field_of(replace(kGood, "additional_ms = 100", "additional_ms = -5")), "delays.additional_s");
  EXPECT_EQ(field_of(replace(kGood, "additional_ms = 100", "additional_ms = \"lots\"")), "delays.additional_ms");
  EXPECT_EQ(field_of(replace(kGood, "model = \"von_karman_5_1\"", "model = \"karman\"")), "turbulence.model");
  EXPECT_EQ(field_of(replace(kGood, "runs = 4", "runs = 0")), "runs");
  EXPECT_EQ(field_of(replace(kGood, "runs = 4", "rnus = 4")), "rnus");
  EXPECT_EQ(field_of(replace(kGood, "name = \"mil1797a-1a\"", "name = \"nope\"")), "task.name");
  EXPECT_EQ(field_of(replace(kGood, "aircraft = \"utility-uav\"", "")), "aircraft");
  EXPECT_EQ(field_of(replace(kGood, "theta_deg = 0.1", "theta_deg = -0.1")), "sensor_noise.theta");
  EXPECT_EQ(field_of(replace(kGood, "peak_ft_s = 4", "peak_ft_s = 4\npeak_m_s = 1")), "gust.peak_ft_s");
  EXPECT_EQ(field_of(replace(kGood, "[pilot]", "[pilot]\nstick_limit = 0")), "pilot.stick_limit");
  EXPECT_EQ(field_of(replace(kGood, "[delays]", "[delays]\nmode = \"video\"")), "delays.mode");
  EXPECT_EQ(field_of(replace(kGood, "[delays]", "[rates]\ndisplay_hz = 0\n[delays]")), "rates.display_hz");
  // TOML syntax error: the source name and line.
  EXPECT_EQ(field_of(replace(kGood, "seed = 3", "seed = = 3")), "experiment:4");
  // No pilot table.
  const std::string no_pilot = replace(replace(replace(replace(kGood, "[pilot]\n", ""), "model = \"crossover\"\n", ""),
                                               "omega_c_rad_s = 1.5\n", ""),
                                       "delay_s = 0.25\n", "");
  EXPECT_EQ(field_of(no_pilot), "pilot");
}

// A resolver standing in for the application's (apps/reckon/sim_pilots.cc):
// it records what the experiment asked and returns a small OCM pilot.
struct RecordingResolver {
  std::shared_ptr<PilotRequest> seen = std::make_shared<PilotRequest>();
  std::shared_ptr<LoopConfig> loop = std::make_shared<LoopConfig>();
  PilotResolver fn() const {
    auto s = seen;
    auto l = loop;
    return [s, l](const PilotRequest& rq, const LoopConfig& c) {
      *s = rq;
      *l = c;
      PilotSpec p = c.pilot;
      if (rq.kind == PilotRequestKind::ocm) {
        p.ocm = testing::small_ocm_model();
      } else {
        p.gain = 0.5;
        p.lead_s = 0.4;
      }
      return p;
    };
  }
};

std::string field_with_resolver(const std::string& text, const PilotResolver& r) {
  try {
    parse_experiment(text, {}, "experiment", r);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

const char* kOcm = R"(
aircraft = "utility-uav"
[pilot]
model = "ocm"
[task]
name = "ocm_forcing"
sigma_deg = 2
bandwidth_rad_s = 1.5
duration_s = 20
)";

TEST(Experiment, AnalysedPilotsAreResolvedWithTheirDefaults) {
  const RecordingResolver recorder;
  const Experiment e = parse_experiment(kOcm, {}, "experiment", recorder.fn());
  EXPECT_EQ(e.config.pilot.kind, PilotKind::ocm);
  EXPECT_EQ(recorder.seen->kind, PilotRequestKind::ocm);
  EXPECT_DOUBLE_EQ(recorder.seen->forcing_bandwidth_rad_s, 1.5);  // the task's omega_w
  EXPECT_DOUBLE_EQ(recorder.seen->observation_delay_s, 0.2);
  EXPECT_DOUBLE_EQ(e.config.pilot.rate_window_s, 1.0 / 30);  // one display frame
  // The remnant scale: the task's RMS command, sigma = 2 deg (zero table).
  EXPECT_NEAR(e.config.pilot.command_rms_rad, 2 * std::numbers::pi / 180, 1e-15);
  // A sweep point asks again, at its delay.
  config_at_delay(e, 0.1);
  EXPECT_DOUBLE_EQ(recorder.loop->delays.additional_s, 0.1);
  // Neal-Smith from the analysis.
  const std::string ns = replace(replace(kOcm, "model = \"ocm\"", "model = \"neal_smith\"\nfrom = \"analysis\"\ncategory = \"C\""),
                                 "name = \"ocm_forcing\"", "name = \"smoothed_step\"");
  const std::string ns_ok = replace(replace(ns, "sigma_deg = 2\n", ""), "bandwidth_rad_s = 1.5\n", "");
  const Experiment n = parse_experiment(ns_ok, {}, "experiment", recorder.fn());
  EXPECT_EQ(recorder.seen->kind, PilotRequestKind::neal_smith_analysis);
  EXPECT_EQ(recorder.seen->category, airframe::Category::C);
  EXPECT_DOUBLE_EQ(n.config.pilot.gain, 0.5);
  EXPECT_DOUBLE_EQ(n.config.pilot.fast_pole_rad_s, 20.0);
}

TEST(Experiment, BadAnalysedPilotFieldsNameTheField) {
  const RecordingResolver recorder;
  const PilotResolver r = recorder.fn();
  // Without the application's resolver.
  EXPECT_EQ(field_of(kOcm), "pilot.model");
  auto ocm_with = [&](const std::string& line) { return replace(kOcm, "model = \"ocm\"", "model = \"ocm\"\n" + line); };
  EXPECT_EQ(field_with_resolver(ocm_with("delay_s = -0.1"), r), "pilot.delay_s");
  EXPECT_EQ(field_with_resolver(ocm_with("pade_order = 0"), r), "pilot.pade_order");
  EXPECT_EQ(field_with_resolver(ocm_with("motor_noise_ratio = 0"), r), "pilot.motor_noise_ratio");
  EXPECT_EQ(field_with_resolver(ocm_with("remnant_db = -20"), r), "pilot.remnant_db");
  EXPECT_EQ(field_with_resolver(ocm_with("remnant = \"yes\""), r), "pilot.remnant");
  EXPECT_EQ(field_with_resolver(ocm_with("command_rms_deg = -1"), r), "pilot.command_rms_deg");
  EXPECT_EQ(field_with_resolver(ocm_with("from = \"analysis\""), r), "pilot.from");
  EXPECT_EQ(field_with_resolver(ocm_with("lead_s = 0.5"), r), "pilot.lead_s");
  EXPECT_EQ(field_with_resolver(replace(kOcm, "bandwidth_rad_s = 1.5", "bandwidth_rad_s = 0"), r), "task.bandwidth_rad_s");
  EXPECT_EQ(field_with_resolver(replace(kOcm, "sigma_deg = 2", "sigma_deg = -2"), r), "task.sigma_deg");
  // The remnant scales with the command: a zero command needs it given.
  const std::string gust = replace(replace(replace(kOcm, "name = \"ocm_forcing\"", "name = \"gust_rejection\""), "sigma_deg = 2\n", ""),
                                   "bandwidth_rad_s = 1.5\n", "");
  EXPECT_EQ(field_with_resolver(gust, r), "pilot.command_rms_deg");
  EXPECT_EQ(field_with_resolver(replace(gust, "model = \"ocm\"", "model = \"ocm\"\ncommand_rms_deg = 1"), r), "(no error)");
  // Neal-Smith from the analysis.
  auto ns_with = [&](const std::string& line) {
    return replace(kGood, "model = \"crossover\"\nomega_c_rad_s = 1.5\ndelay_s = 0.25",
                   "model = \"neal_smith\"\nfrom = \"analysis\"" + line);
  };
  EXPECT_EQ(field_with_resolver(ns_with(""), r), "(no error)");
  EXPECT_EQ(field_of(ns_with("")), "pilot.model");
  EXPECT_EQ(field_with_resolver(ns_with("\ngain = 2"), r), "pilot.gain");
  EXPECT_EQ(field_with_resolver(ns_with("\ndelay_s = 0.3"), r), "pilot.delay_s");
  EXPECT_EQ(field_with_resolver(ns_with("\ncategory = \"D\""), r), "pilot.category");
  EXPECT_EQ(field_with_resolver(ns_with("\nvariant = \"new\""), r), "pilot.variant");
  EXPECT_EQ(field_with_resolver(ns_with("\ndroop_db = 1"), r), "pilot.droop_db");
  EXPECT_EQ(field_with_resolver(ns_with("\nbandwidth_rad_s = -1"), r), "pilot.bandwidth_rad_s");
  EXPECT_EQ(field_with_resolver(ns_with("\nfast_pole_rad_s = 0"), r), "pilot.fast_pole_rad_s");
  EXPECT_EQ(field_with_resolver(replace(ns_with(""), "from = \"analysis\"", "from = \"table\""), r), "pilot.from");
  EXPECT_EQ(field_with_resolver(replace(kGood, "model = \"crossover\"", "model = \"ocm_pilot\""), r), "pilot.model");
}

TEST(Experiment, BadCompensatorSpecNamesField) {
  const std::string bad = std::string(kGood) + "[compensator]\nspec = \"kalman:measure=gamma\"\n";
  EXPECT_EQ(field_of(bad), "compensator.spec");
}

TEST(Compensator, ConstantInputPredictorRunMatchesUndelayedPlant) {
  // Open-loop stick step at t = 0 held constant; plant sees it 150 ms later.
  // A state predictor whose horizon is the whole loop delay shows, at every
  // display frame after the input has been constant over a full horizon,
  // exactly the undelayed plant's pitch (eq. 4.10 is exact for a constant
  // input).
  LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.open_loop = true;
  c.pilot.gain = 0.05;
  c.task.name = "step";
  c.task.t_s = {0.0, 4.0};
  c.task.command_rad = {1.0, 1.0};
  c.task.segment = {"hold", "hold"};
  c.plant.deadband = false;
  c.plant.limits = false;
  c.rates.telemetry_hz = 120;
  c.delays.uplink_s = 0.150;
  c.delays.downlink_s = 0.025;
  c.delays.additional_s = 0.1;  // 3 frames
  c.delays.interpolation = DelayInterpolation::hold;
  const double total = 0.275;
  c.compensator = make_compensator_hook("predictor:delay=0.275", c.aircraft, {});
  Simulation sim(c);
  EXPECT_NEAR(sim.rmste_shift_s(), total, 1e-12);
  TimeHistory h;
  sim.run(1, &h);
  lti::StateSpace pm = c.aircraft.pilot_model();
  pm.set_delay_s(0.0);
  const std::vector<double> t(h.t.begin(), h.t.end());
  const lti::Matrix y = lti::step_response(pm, t);
  int checked = 0;
  for (std::size_t k = 0; k < t.size(); k += 4) {  // display frames: every 4th stick sample
    if (t[k] < total + 1e-9) continue;
    ASSERT_NEAR(h.theta_shown[k], 0.05 * y(0, static_cast<Eigen::Index>(k)), 1e-10) << "t=" << t[k];
    ++checked;
  }
  EXPECT_GT(checked, 100);
  // Before that the prediction is wrong (the input was not constant).
  EXPECT_GT(std::abs(h.theta_shown[32] - 0.05 * y(0, 32)), 1e-4);
}

TEST(Compensator, KalmanVariantsFlyAndBeatNoCompensationAt200ms) {
  Experiment e = parse_experiment(replace(kGood, "additional_ms = 100", "additional_ms = 200"), {});
  std::vector<PointSpec> pts{{0, e.config}};
  LoopConfig comp = e.config;
  comp.compensator = make_compensator_hook("kalman:measure=alpha-q-theta-kalman,deadband=on", comp.aircraft, {});
  pts.push_back({0, comp});  // same seeds: paired comparison
  const auto res = run_points(pts, 4, 11, 2);
  const double unc = summarise(res[0]).rmste_deg.mean, cmp = summarise(res[1]).rmste_deg.mean;
  EXPECT_LT(cmp, unc);
  EXPECT_NEAR(res[1].rmste_shift_s, 0.2, 1e-12);
}

}  // namespace
}  // namespace reckon::sim
