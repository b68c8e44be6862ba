// No allocation in a compensator's discrete step (DESIGN.md: no allocation
// per simulation step; the station runs the same step every frame). Every
// DiscreteCompensator kind is built from its spec, then stepped inside an
// AllocationGuard through fresh and stale frames, horizon changes and a
// reset. step()'s result is discarded: this test asserts only allocation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cctype>
#include <cmath>
#include <memory>
#include <string>

#include "airframe/catalogue.h"
#include "compensate/spec.h"
#include "support/alloc_guard.h"

namespace rc = reckon::compensate;
using reckon::testing::AllocationGuard;

namespace {

rc::SpecContext uav_context() {
  const auto ac = reckon::airframe::load_catalogue_aircraft("utility-uav");
  rc::SpecContext ctx;
  ctx.plant = ac.pilot_model();
  ctx.aircraft = ac;
  return ctx;
}

constexpr double kFrameS = 1.0 / 30;

// The discrete face for a 0.2 s additional delay, prepared for horizon
// changes where the kind allows them (that allocates the gains table, once).
std::unique_ptr<rc::DiscreteCompensator> prepared(const std::string& spec) {
  auto step = rc::parse_compensator_spec(spec, uav_context())->discretise(kFrameS, 0.2);
  if (step->horizon_adjustable()) step->allow_horizon_changes(0.5);
  return step;
}

// 600 frames (20 s at 30 Hz) of a pitch tracking motion; every 7th frame is
// stale (no new telemetry), frames 300-330 a dropout.
void fly(rc::DiscreteCompensator& c) {
  for (int k = 0; k < 600; ++k) {
    const double t = k * kFrameS;
    rc::StationFrame f;
    f.stick = 0.2 * std::sin(1.3 * t) + 0.05 * std::sin(4.1 * t);
    f.alpha_delayed_rad = 0.01 * std::sin(1.3 * t - 0.4);
    f.q_delayed_rad_s = 0.03 * std::cos(1.3 * t - 0.6);
    f.theta_delayed_rad = 0.02 * std::sin(1.3 * t - 0.8);
    f.fresh = k % 7 != 0 && !(k >= 300 && k < 330);
    if (c.horizon_adjustable()) c.set_horizon_s(0.1 + 0.4 * (k % 90) / 90.0);
    static_cast<void>(c.step(f));
    if (k == 450) c.reset();
  }
}

struct Case {
  const char* spec;
};

class CompensatorStep : public ::testing::TestWithParam<Case> {};

TEST_P(CompensatorStep, DoesNotAllocate) {
  const std::string spec = GetParam().spec;
  const auto step = prepared(spec);
  AllocationGuard guard;
  fly(*step);
  EXPECT_EQ(guard.count(), 0) << spec << ": allocations in 600 frames";
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, CompensatorStep,
    ::testing::Values(Case{"predictor:delay=0.2"}, Case{"predictor:delay=0.2,predict=q"},
                      Case{"predictor:delay=0.2,deadband=on,limits=on"}, Case{"predictor:delay=0.2+washout:tau=1"},
                      Case{"observer:delay=0.2"}, Case{"observer:delay=0.2,measure=theta,speed=3"},
                      Case{"kalman:measure=theta"}, Case{"kalman:measure=alpha-q-theta-kalman+washout:tau=1"},
                      Case{"kalman:measure=alpha-q,deadband=on"}, Case{"leadlag:method=crane,wc=3.5,delay=0.2"},
                      Case{"leadlag:method=franklin-powell,wc=3.5,delay=0.2"}, Case{"velocity:delay=0.2"},
                      Case{"washout:tau=1"}, Case{"none"}),
    [](const ::testing::TestParamInfo<Case>& p) {
      std::string name;
      for (const char* c = p.param.spec; *c; ++c) name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
      return name;
    });

TEST(CompensatorStepGuard, FailsOnAnInjectedEigenTemporary) {
  // The kalman step with one MatrixXd temporary made beside it, as a
  // dynamic-size expression inside a step would: the guard counts it.
  const auto step = prepared("kalman:measure=theta");
  const Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(4, 4) * 0.5;
  AllocationGuard guard;
  fly(*step);
  const Eigen::MatrixXd temporary = phi * phi;
  const auto allocations = guard.count();
  EXPECT_DOUBLE_EQ(temporary.trace(), 1.0);
  EXPECT_GE(allocations, 1) << "the guard missed a MatrixXd temporary";
}

}  // namespace
