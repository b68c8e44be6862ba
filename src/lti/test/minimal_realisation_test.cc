#include "lti/minimal_realisation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <vector>

#include "common/error.h"
#include "lti/frequency_response.h"
#include "lti_test_util.h"

namespace reckon::lti {
namespace {
using test::M;

std::vector<std::complex<double>> sorted_poles(const StateSpace& s) {
  const Eigen::VectorXcd e = s.A().eigenvalues();
  std::vector<std::complex<double>> v(e.data(), e.data() + e.size());
  std::sort(v.begin(), v.end(), [](auto a, auto b) { return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real(); });
  return v;
}

// 2/(s^2 + 2s + 5) in parallel with 1/(s + 1) and 2/(s + 1) (a duplicated
// mode), plus a mode at -3 neither driven nor seen, D = 0.5. GNU Octave's
// control package (minreal(ss(A, B, C, D))) gives order 3 with poles
// -1 +- 2j and -1, zeros -6.34339976331432 and -1.32830011834284 +-
// 2.09373863769996j, gain 0.5.
TEST(MinimalRealisation, MatchesOctaveMinreal) {
  const StateSpace full(M({{0, 1, 0, 0, 0}, {-5, -2, 0, 0, 0}, {0, 0, -1, 0, 0}, {0, 0, 0, -1, 0}, {0, 0, 0, 0, -3}}),
                        M({{0}, {1}, {1}, {2}, {0}}), M({{2, 0, 1, 1, 0}}), M({{0.5}}));
  const StateSpace m = minimal_realisation(full);
  ASSERT_EQ(m.n_states(), 3);
  const auto p = sorted_poles(m);
  EXPECT_NEAR(p[0].real(), -1.0, 1e-10);
  EXPECT_NEAR(p[0].imag(), -2.0, 1e-10);
  EXPECT_NEAR(std::abs(p[1] - std::complex<double>(-1.0, 0.0)), 0.0, 1e-10);
  EXPECT_NEAR(p[2].real(), -1.0, 1e-10);
  EXPECT_NEAR(p[2].imag(), 2.0, 1e-10);
  EXPECT_DOUBLE_EQ(m.D()(0, 0), 0.5);
  // Same transfer function: (s + 6.3434)(s^2 + 2.6566 s + 6.1480) 0.5 / den.
  for (double w : {0.01, 0.1, 1.0, 2.0, 10.0, 100.0}) {
    const std::complex<double> s(0, w);
    const std::complex<double> z1(-6.34339976331432, 0), z2(-1.32830011834284, 2.09373863769996);
    const std::complex<double> want = 0.5 * (s - z1) * (s - z2) * (s - std::conj(z2)) / ((s * s + 2.0 * s + 5.0) * (s + 1.0));
    EXPECT_NEAR(std::abs(freq_response(m, w) - want), 0.0, 1e-10 * std::abs(want)) << w;
    EXPECT_NEAR(std::abs(freq_response(full, w) - want), 0.0, 1e-10 * std::abs(want)) << w;
  }
}

// Two integrators in parallel (the alpha-q Kalman predictor's duplicated
// q -> theta integration): one survives. A minimal system is left whole.
TEST(MinimalRealisation, DuplicatedIntegratorAndAlreadyMinimal) {
  const StateSpace two(M({{0, 0}, {0, 0}}), M({{1}, {1}}), M({{1, 3}}), M({{0}}), 0.25);
  const StateSpace one = minimal_realisation(two);
  ASSERT_EQ(one.n_states(), 1);
  EXPECT_NEAR(one.A()(0, 0), 0.0, 1e-14);
  EXPECT_NEAR((one.C() * one.B())(0, 0), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(one.delay_s(), 0.25);
  const StateSpace minimal(M({{0, 1}, {-4, -0.8}}), M({{0}, {4}}), M({{1, 0}}), M({{0}}));
  const StateSpace same = minimal_realisation(minimal);
  EXPECT_EQ(same.n_states(), 2);
  EXPECT_NEAR(std::abs(freq_response(same, 1.7) - freq_response(minimal, 1.7)), 0.0, 1e-12);
  EXPECT_THROW(minimal_realisation(minimal, -1.0), InputError);
}

}  // namespace
}  // namespace reckon::lti
