#include "sim/turbulence.h"

#include <cmath>

#include "common/error.h"
#include "lti/lyapunov.h"
#include "lti/matrix_exponential.h"

namespace reckon::sim {

namespace {
// Cholesky factor of a symmetric positive semi-definite matrix (LDLT, negative
// round-off pivots clipped to zero).
lti::Matrix psd_factor(const lti::Matrix& S) {
  Eigen::LDLT<lti::Matrix> ldlt(S);
  lti::Matrix L = ldlt.matrixL();
  lti::Vector d = ldlt.vectorD();
  for (Eigen::Index i = 0; i < d.size(); ++i) d(i) = d(i) > 0 ? std::sqrt(d(i)) : 0.0;
  lti::Matrix F = ldlt.transpositionsP().transpose() * (L * d.asDiagonal());
  return F;
}
}  // namespace

DiscreteTurbulence::DiscreteTurbulence(const TurbulenceSpec& spec, double V, double dt_s) : dt_(dt_s) {
  if (spec.kind == TurbulenceKind::none) return;
  if (!(dt_s > 0)) throw InputError("turbulence dt_s", format_number(dt_s), "must be > 0");
  const lti::StateSpace f = turbulence_filter(spec, V);
  n_ = f.n_states();
  if (n_ > kMaxStates) throw InputError("turbulence", to_string(spec.kind), "filter too large");
  const lti::Matrix& A = f.A();
  const lti::Matrix BWB = noise_intensity(spec) * f.B() * f.B().transpose();
  // Van Loan: expm([[-A, BWB], [0, A']] dt) = [[., F12], [0, F22]];
  // Ad = F22', Qd = Ad F12.
  lti::Matrix M = lti::Matrix::Zero(2 * n_, 2 * n_);
  M.topLeftCorner(n_, n_) = -A;
  M.topRightCorner(n_, n_) = BWB;
  M.bottomRightCorner(n_, n_) = A.transpose();
  const lti::Matrix E = lti::expm(M * dt_s);
  const lti::Matrix Ad = E.bottomRightCorner(n_, n_).transpose();
  lti::Matrix Qd = Ad * E.topRightCorner(n_, n_);
  Qd = 0.5 * (Qd + Qd.transpose());
  Ad_ = Ad;
  Lq_ = psd_factor(Qd);
  Lp_ = psd_factor(lti::lyapunov_continuous(A, BWB));
  c_ = f.C().row(0).transpose();
  z_ = VecX::Zero(n_);
}

void DiscreteTurbulence::reset(Rng& rng) {
  if (n_ == 0) return;
  VecX w(n_);
  for (int i = 0; i < n_; ++i) w(i) = rng.normal();
  z_.noalias() = Lp_ * w;
}

double DiscreteTurbulence::output() const {
  double y = 0.0;
  with_state_count(n_, [&](auto size) {
    for_each_state<decltype(size)::value>(n_, [&](int i) { y += c_(i) * z_(i); });
  });
  return y;
}

void DiscreteTurbulence::advance(Rng& rng) {
  if (n_ == 0) return;
  with_state_count(n_, [&](auto size) {
    constexpr int N = decltype(size)::value;
    const int n = N > 0 ? N : n_;
    double w[N > 0 ? N : kMaxStates], a[N > 0 ? N : kMaxStates], b[N > 0 ? N : kMaxStates];
    for_each_state<N>(n, [&](int i) { w[i] = rng.normal(); });
    small_matvec_sized<N>(Ad_.data(), n, z_.data(), a);
    small_matvec_sized<N>(Lq_.data(), n, w, b);
    double* z = z_.data();
    for_each_state<N>(n, [&](int i) { z[i] = a[i] + b[i]; });
  });
}

}  // namespace reckon::sim
