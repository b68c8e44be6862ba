// Inputs for identification (issue 18 item 2): the pulse trains, their
// checked keys, and an experiment flying one open loop.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "lti/discretise.h"
#include "sim/engine.h"
#include "sim/experiment.h"
#include "sim/identification_input.h"

namespace reckon::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(IdentificationInput, DoubletAnd3211Pulses) {
  const InputDesign d{InputShape::doublet, 2.0, 0.5, 1.0};
  EXPECT_EQ(d.value(0.99), 0.0);
  EXPECT_EQ(d.value(1.2), 2.0);
  EXPECT_EQ(d.value(1.7), -2.0);
  EXPECT_EQ(d.value(2.01), 0.0);
  EXPECT_DOUBLE_EQ(d.duration_s(), 1.0);
  const InputDesign m{InputShape::three_two_one_one, 1.0, 0.5, 0.0};
  const double expect[] = {1, 1, 1, -1, -1, 1, -1, 0};  // mid-pulse samples every 0.5 s
  for (int i = 0; i < 8; ++i) EXPECT_EQ(m.value(0.25 + 0.5 * i), expect[i]) << i;
  EXPECT_DOUBLE_EQ(m.duration_s(), 3.5);
  EXPECT_THROW((InputDesign{InputShape::doublet, 1.0, 0.0, 0.0}.validate()), InputError);
  EXPECT_THROW(parse_input_shape("triplet"), InputError);
}

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

TEST(IdentificationInput, SpecAndRangesNameTheKey) {
  const InputDesign d = parse_identification_input("3211:pulse_s=0.25,amplitude_deg=-1.5", "--input");
  EXPECT_EQ(d.shape, InputShape::three_two_one_one);
  EXPECT_DOUBLE_EQ(d.amplitude, -1.5 * kDeg);
  EXPECT_DOUBLE_EQ(d.pulse_width_s, 0.25);
  EXPECT_DOUBLE_EQ(d.start_s, 1.0);
  // The stick that commands it: delta_e = -K_G x_s.
  EXPECT_DOUBLE_EQ(input_stick(d, 0.35, 1.1), 1.5 * kDeg / 0.35);
  auto spec = [](const std::string& s) { return field_of([&] { parse_identification_input(s, "--input"); }); };
  EXPECT_EQ(spec("doublet:amplitude_deg=0"), "--input amplitude_deg");
  EXPECT_EQ(spec("doublet:amplitude_deg=31"), "--input amplitude_deg");
  EXPECT_EQ(spec("doublet:amplitude_deg=2,pulse_s=0"), "--input pulse_s");
  EXPECT_EQ(spec("doublet:amplitude_deg=2,start_s=-1"), "--input start_s");
  EXPECT_EQ(spec("doublet:amplitude_deg=2,start_s=x"), "--input start_s");
  EXPECT_EQ(spec("doublet:pulse_s=1"), "--input amplitude_deg");
  EXPECT_EQ(spec("triplet:amplitude_deg=2"), "--input kind");
  EXPECT_EQ(spec("doublet:amplitude_deg=2,width=1"), "--input");
  // The [input] text round-trips through the experiment parser.
  const Experiment e = parse_experiment("aircraft = \"utility-uav\"\nduration_s = 4\n" + input_toml(d), {});
  ASSERT_TRUE(e.config.input);
  EXPECT_EQ(e.config.input->shape, d.shape);
  EXPECT_NEAR(e.config.input->amplitude, d.amplitude, 1e-17);
}

const char* kInputExperiment = R"(
aircraft = "utility-uav"
duration_s = 6
[input]
kind = "doublet"
amplitude_deg = 2
pulse_s = 0.5
start_s = 1.0041666666666667
[plant]
deadband = false
limits = false
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(IdentificationInput, ExperimentKeysAreChecked) {
  auto field = [](const std::string& text) { return field_of([&] { parse_experiment(text, {}); }); };
  EXPECT_EQ(field(std::string(kInputExperiment) + "[pilot]\nmodel = \"crossover\"\n"), "pilot");
  EXPECT_EQ(field(replaced(kInputExperiment, "amplitude_deg = 2", "amplitude_deg = 0")), "input.amplitude_deg");
  EXPECT_EQ(field(replaced(kInputExperiment, "amplitude_deg = 2", "amplitude_deg = 45")), "input.amplitude_deg");
  EXPECT_EQ(field(replaced(kInputExperiment, "amplitude_deg = 2", "")), "input.amplitude_deg");
  EXPECT_EQ(field(replaced(kInputExperiment, "pulse_s = 0.5", "pulse_s = -0.5")), "input.pulse_s");
  EXPECT_EQ(field(replaced(kInputExperiment, "start_s = 1.0041666666666667", "start_s = 1e9")), "input.start_s");
  EXPECT_EQ(field(replaced(kInputExperiment, "kind = \"doublet\"", "kind = \"sweep\"")), "input.kind");
  EXPECT_EQ(field(replaced(kInputExperiment, "pulse_s = 0.5", "pulse_ms = 500")), "input.pulse_ms");
}

TEST(IdentificationInput, ExperimentFliesTheInputOpenLoop) {
  // The engine's elevator is the input delayed by the uplink (18 stick
  // samples of 150 ms), recorded at the stick sample after it acts; its
  // pitch is the exact zero-order-hold response of the aircraft's pitch
  // model to that elevator, computed here from lti's discretisation alone.
  const Experiment e = parse_experiment(kInputExperiment, {});
  ASSERT_TRUE(e.config.input && e.config.open_loop);
  Simulation sim(e.config);
  TimeHistory h;
  sim.run(e.seed, &h);
  const int hz = e.config.rates.stick_hz;
  const int up = static_cast<int>(std::lround(e.config.delays.uplink_s * hz));
  ASSERT_EQ(up, 18);
  const InputDesign& in = *e.config.input;
  int moved = 0;
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    EXPECT_DOUBLE_EQ(h.stick[k], input_stick(in, e.config.aircraft.stick_gain, h.t[k])) << k;
    const double want = k >= static_cast<std::size_t>(up) + 1 ? in.value(static_cast<double>(k - up - 1) / hz) : 0.0;
    EXPECT_NEAR(h.elevator[k], want, 1e-15) << k;
    moved += h.elevator[k] != 0.0;
  }
  EXPECT_EQ(moved, 120);  // two pulses of 60 samples
  const lti::StateSpace pm = e.config.aircraft.pitch_model();
  const lti::DiscreteStateSpace d = lti::c2d_zoh(pm, 1.0 / hz);
  int theta_out = -1;
  for (int i = 0; i < pm.n_outputs(); ++i)
    if (pm.outputs[static_cast<std::size_t>(i)].name == "theta") theta_out = i;
  ASSERT_GE(theta_out, 0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(pm.n_states());
  double peak = 0;
  for (std::size_t k = 0; k + 1 < h.t.size(); ++k) {
    const double theta = (d.Cd.row(theta_out) * x)(0) + d.Dd(theta_out, 0) * h.elevator[k];
    peak = std::max(peak, std::abs(theta));
    EXPECT_NEAR(h.theta[k], theta, 1e-9 * 0.05) << k;
    x = d.Ad * x + d.Bd.col(0) * h.elevator[k + 1];  // the elevator over [t_k, t_k+1)
  }
  EXPECT_GT(peak, 0.5 * kDeg);  // the doublet moved the aircraft
}

}  // namespace
}  // namespace reckon::sim
