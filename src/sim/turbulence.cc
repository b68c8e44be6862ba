#include "sim/turbulence.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "lti/matrix_exponential.h"
#include "lti/transfer_function.h"

namespace reckon::sim {

std::string to_string(TurbulenceKind k) {
  switch (k) {
    case TurbulenceKind::none: return "none";
    case TurbulenceKind::von_karman_5_1: return "von_karman_5_1";
    case TurbulenceKind::dryden: return "dryden";
    case TurbulenceKind::thesis_monic_5_1: return "thesis_monic_5_1";
  }
  return "none";
}

TurbulenceKind turbulence_kind_from_string(const std::string& field, const std::string& s) {
  if (s == "none") return TurbulenceKind::none;
  if (s == "von_karman_5_1") return TurbulenceKind::von_karman_5_1;
  if (s == "dryden") return TurbulenceKind::dryden;
  if (s == "thesis_monic_5_1") return TurbulenceKind::thesis_monic_5_1;
  throw InputError(field, s, "must be none, von_karman_5_1, dryden or thesis_monic_5_1");
}

void TurbulenceSpec::validate() const {
  if (kind == TurbulenceKind::none) return;
  if (!(scale_length_m > 0) || !std::isfinite(scale_length_m))
    throw InputError("turbulence.scale_length", format_number(scale_length_m), "must be > 0");
  if (kind == TurbulenceKind::thesis_monic_5_1) {
    if (!(intensity >= 0) || !std::isfinite(intensity))
      throw InputError("turbulence.intensity", format_number(intensity), "must be finite and >= 0");
  } else if (!(sigma_w_m_s >= 0) || !std::isfinite(sigma_w_m_s)) {
    throw InputError("turbulence.sigma_w", format_number(sigma_w_m_s), "must be finite and >= 0");
  }
}

lti::StateSpace turbulence_filter(const TurbulenceSpec& spec, double V) {
  spec.validate();
  if (!(V > 0)) throw InputError("airspeed_m_s", format_number(V), "must be > 0");
  const double L = spec.scale_length_m;
  const double T = L / V;
  lti::TransferFunction tf;
  switch (spec.kind) {
    case TurbulenceKind::none:
      throw InputError("turbulence.model", "none", "has no forming filter");
    case TurbulenceKind::von_karman_5_1: {
      const double k = spec.sigma_w_m_s * std::sqrt(L / (std::numbers::pi * V));
      tf.num = lti::Vector(3);
      tf.num << k * 0.3398 * T * T, k * 2.7478 * T, k;
      tf.den = lti::Vector(4);
      tf.den << 0.1539 * T * T * T, 1.9754 * T * T, 2.9958 * T, 1.0;
      break;
    }
    case TurbulenceKind::dryden: {
      const double k = spec.sigma_w_m_s * std::sqrt(L / (std::numbers::pi * V));
      tf.num = lti::Vector(2);
      tf.num << k * std::sqrt(3.0) * T, k;
      tf.den = lti::Vector(3);
      tf.den << T * T, 2 * T, 1.0;
      break;
    }
    case TurbulenceKind::thesis_monic_5_1: {
      const double a = V / L;
      Eigen::VectorXcd z(2), p(3);
      z << -0.38 * a, -7.7 * a;
      p << -0.48 * a, -1.22 * a, -11.1 * a;
      tf.num = lti::poly_from_roots(z);
      tf.den = lti::poly_from_roots(p);
      break;
    }
  }
  lti::StateSpace ss = lti::to_state_space(tf);
  ss.name = "turbulence_" + to_string(spec.kind);
  return ss;
}

double noise_intensity(const TurbulenceSpec& spec) {
  return spec.kind == TurbulenceKind::thesis_monic_5_1 ? spec.intensity : std::numbers::pi;
}

lti::Matrix lyapunov(const lti::Matrix& A, const lti::Matrix& Q) {
  const auto n = A.rows();
  const lti::Matrix I = lti::Matrix::Identity(n, n);
  // vec(AP + PA') = (I (x) A + A (x) I) vec(P)
  lti::Matrix K = lti::Matrix::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += I(i, j) * A;
      K.block(i * n, j * n, n, n) += A(i, j) * I;
    }
  const lti::Vector q = Eigen::Map<const lti::Vector>(Q.data(), n * n);
  const lti::Vector p = K.fullPivLu().solve(-q);
  lti::Matrix P = Eigen::Map<const lti::Matrix>(p.data(), n, n);
  return 0.5 * (P + P.transpose());
}

double turbulence_variance(const TurbulenceSpec& spec, double V) {
  if (spec.kind == TurbulenceKind::none) return 0.0;
  const lti::StateSpace f = turbulence_filter(spec, V);
  const lti::Matrix P = lyapunov(f.A(), noise_intensity(spec) * f.B() * f.B().transpose());
  return (f.C() * P * f.C().transpose())(0, 0);
}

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
  Lp_ = psd_factor(lyapunov(A, BWB));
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

void GustSpec::validate() const {
  if (!std::isfinite(peak_m_s)) throw InputError("gust.peak", format_number(peak_m_s), "must be finite");
  if (!(start_s >= 0) || !std::isfinite(start_s)) throw InputError("gust.start_s", format_number(start_s), "must be >= 0");
  if (!(omega_rad_s > 0) || !std::isfinite(omega_rad_s))
    throw InputError("gust.omega_rad_s", format_number(omega_rad_s), "must be > 0");
  if (shape != "bump" && shape != "ramp") throw InputError("gust.shape", shape, "must be bump or ramp");
}

double GustSpec::value(double t) const {
  if (peak_m_s == 0.0 || t <= start_s) return 0.0;
  const double x = omega_rad_s * (t - start_s);
  if (shape == "ramp") return x >= std::numbers::pi ? peak_m_s : 0.5 * peak_m_s * (1 - std::cos(x));
  return x >= 2 * std::numbers::pi ? 0.0 : 0.5 * peak_m_s * (1 - std::cos(x));
}

}  // namespace reckon::sim
