#include "lti/state_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "lti/connect.h"
#include "lti/frequency_response.h"
#include "lti/transfer_function.h"
#include "lti_test_util.h"

namespace reckon::lti {
namespace {
using test::M;

TEST(StateSpace, RejectsMismatchedShapesNamingTheMatrix) {
  try {
    StateSpace(M({{1, 2}, {3, 4}}), M({{1}, {2}, {3}}), M({{1, 0}}), M({{0}}));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "B");
    EXPECT_EQ(e.value(), "3x1");
  }
  EXPECT_THROW(StateSpace(M({{1, 2}}), M({{1}}), M({{1}}), M({{0}})), InputError);           // A not square
  EXPECT_THROW(StateSpace(M({{1}}), M({{1}}), M({{1, 0}}), M({{0}})), InputError);           // C columns
  EXPECT_THROW(StateSpace(M({{1}}), M({{1}}), M({{1}}), M({{0, 0}})), InputError);           // D shape
}

TEST(StateSpace, RejectsNaNInfAndNegativeDelay) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    StateSpace(M({{-1, 0}, {0, nan}}), M({{1}, {0}}), M({{1, 0}}), M({{0}}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "A[1][1]");
    EXPECT_EQ(e.value(), "NaN");
  }
  EXPECT_THROW(StateSpace(M({{-1}}), M({{std::numeric_limits<double>::infinity()}}), M({{1}}), M({{0}})), InputError);
  EXPECT_THROW(StateSpace(M({{-1}}), M({{1}}), M({{1}}), M({{0}}), -0.1), InputError);
}

TEST(TransferFunction, RoundTripThroughStateSpace) {
  // (2s + 3) / (s^2 + 4s + 5) e^{-0.1 s}
  TransferFunction tf{(Vector(2) << 2, 3).finished(), (Vector(3) << 1, 4, 5).finished(), 0.1};
  const StateSpace ss = to_state_space(tf);
  EXPECT_DOUBLE_EQ(ss.delay_s(), 0.1);
  const TransferFunction back = to_transfer_function(ss);
  ASSERT_EQ(back.den.size(), 3);
  ASSERT_EQ(back.num.size(), 2);
  EXPECT_NEAR(back.num(0), 2, 1e-12);
  EXPECT_NEAR(back.num(1), 3, 1e-12);
  EXPECT_NEAR(back.den(1), 4, 1e-12);
  EXPECT_NEAR(back.den(2), 5, 1e-12);
  // Frequency response of the realisation equals the polynomial ratio.
  for (double w : {0.1, 1.0, 10.0}) {
    const auto g = freq_response(ss, w, 0.0) * std::polar(1.0, w * 0.1);
    const auto h = tf.eval({0, w});
    EXPECT_NEAR(std::abs(g - h), 0, 1e-12);
  }
}

TEST(TransferFunction, ProperWithFeedthroughAndImproperRejected) {
  TransferFunction tf{(Vector(2) << 3, 1).finished(), (Vector(2) << 1, 2).finished(), 0};  // (3s+1)/(s+2)
  const StateSpace ss = to_state_space(tf);
  EXPECT_NEAR(ss.D()(0, 0), 3, 1e-15);
  const TransferFunction back = to_transfer_function(ss);
  EXPECT_NEAR(back.num(0), 3, 1e-12);
  EXPECT_NEAR(back.num(1), 1, 1e-12);
  TransferFunction improper{(Vector(3) << 1, 0, 0).finished(), (Vector(2) << 1, 1).finished(), 0};
  EXPECT_THROW(to_state_space(improper), InputError);
}

TEST(Connect, UnityFeedbackAroundIntegratorIsFirstOrderLag) {
  const StateSpace cl = feedback(test::integrator(), gain(M({{1}})));
  const TransferFunction tf = to_transfer_function(cl);
  EXPECT_NEAR(tf.num(tf.num.size() - 1), 1, 1e-12);
  EXPECT_NEAR(tf.den(1), 1, 1e-12);
}

TEST(Connect, FeedbackWithDirectTermsMatchesClosedForm) {
  // G = (s+2)/(s+1) (D = 1), H = 0.5: T = G / (1 + 0.5 G) checked pointwise.
  TransferFunction g{(Vector(2) << 1, 2).finished(), (Vector(2) << 1, 1).finished(), 0};
  const StateSpace G = to_state_space(g);
  const StateSpace cl = feedback(G, gain(M({{0.5}})));
  for (double w : {0.01, 0.7, 30.0}) {
    const auto gv = g.eval({0, w});
    EXPECT_NEAR(std::abs(freq_response(cl, w) - gv / (1.0 + 0.5 * gv)), 0, 1e-12);
  }
  // Positive feedback, series and parallel.
  const StateSpace pos = feedback(G, gain(M({{0.25}})), +1);
  const StateSpace ser = series(G, test::lag(3.0));
  const StateSpace par = parallel(G, test::lag(3.0));
  for (double w : {0.3, 5.0}) {
    const auto gv = g.eval({0, w});
    const auto lv = 3.0 / std::complex<double>(3, w);
    EXPECT_NEAR(std::abs(freq_response(pos, w) - gv / (1.0 - 0.25 * gv)), 0, 1e-12);
    EXPECT_NEAR(std::abs(freq_response(ser, w) - gv * lv), 0, 1e-12);
    EXPECT_NEAR(std::abs(freq_response(par, w) - (gv + lv)), 0, 1e-12);
  }
}

TEST(Connect, AlgebraicLoopAndDelayedFeedbackAreErrors) {
  EXPECT_THROW(feedback(gain(M({{1}})), gain(M({{1}})), +1), NumericalError);
  StateSpace delayed = test::lag(1.0);
  delayed.set_delay_s(0.1);
  EXPECT_THROW(feedback(delayed, gain(M({{1}}))), InputError);
  // Series adds delays.
  EXPECT_DOUBLE_EQ(series(delayed, delayed).delay_s(), 0.2);
}

}  // namespace
}  // namespace reckon::lti
