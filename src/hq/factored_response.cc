#include "hq/factored_response.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "lti/system_balancing.h"

namespace reckon::hq {

using cd = std::complex<double>;

PartialFractions::PartialFractions(const lti::Matrix& A, const lti::Matrix& B, const lti::Matrix& c)
    : n_(static_cast<int>(A.rows())), k_(static_cast<int>(B.cols())) {
  RECKON_DEMAND(A.cols() == A.rows() && B.rows() == A.rows() && c.rows() == 1 && c.cols() == A.rows(),
                "PartialFractions: A n x n, B n x k, c 1 x n");
  if (n_ == 0) return;
  const auto n = static_cast<Eigen::Index>(n_), k = static_cast<Eigen::Index>(k_);
  // In balanced coordinates (TB01ID), where the eigenvectors' condition is
  // that of the modes rather than of the states' units.
  lti::Matrix A_bal = A, B_bal = B, c_bal = c;
  lti::balance_system(A_bal, B_bal, c_bal);
  const Eigen::EigenSolver<lti::Matrix> es(A_bal, true);
  if (es.info() != Eigen::Success) return;
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::MatrixXcd V_inv = Eigen::PartialPivLU<Eigen::MatrixXcd>(V).inverse();
  const double cond = V.cwiseAbs().colwise().sum().maxCoeff() * V_inv.cwiseAbs().colwise().sum().maxCoeff();
  if (!std::isfinite(cond) || cond > kMaxCondition) return;
  const Eigen::RowVectorXcd cv = c_bal.cast<cd>() * V;
  const Eigen::MatrixXcd wb = V_inv * B_bal.cast<cd>();
  lambda_.resize(static_cast<std::size_t>(n));
  residue_.resize(static_cast<std::size_t>(n * k));
  residue_abs_.resize(static_cast<std::size_t>(n * k));
  residue_eig_.resize(static_cast<std::size_t>(n * k));
  const double a_norm = A_bal.norm(), c_norm = c_bal.norm();
  for (Eigen::Index j = 0; j < n; ++j) {
    lambda_[static_cast<std::size_t>(j)] = es.eigenvalues()(j);
    // kappa_j = |v_j| |v^j| (|v_j| = 1): the eigenvalue's condition number.
    const double kappa = V_inv.row(j).norm() * V.col(j).norm();
    for (Eigen::Index i = 0; i < k; ++i) {
      const cd r = cv(j) * wb(j, i);
      residue_[static_cast<std::size_t>(j * k + i)] = r;
      residue_abs_[static_cast<std::size_t>(j * k + i)] = kappa * c_norm * B_bal.col(i).norm();
      residue_eig_[static_cast<std::size_t>(j * k + i)] = kappa * a_norm * std::abs(r);
    }
  }
  round_off_ = std::numeric_limits<double>::epsilon() * static_cast<double>(n);
}

std::vector<double> PartialFractions::check_frequencies() const {
  std::vector<double> out;
  if (lambda_.empty()) return out;
  double top = 0.0;
  for (const cd& l : lambda_) top = std::max(top, std::abs(l));
  out.push_back(10.0 * top + 1.0);
  for (const cd& l : lambda_) out.push_back(std::max(std::abs(l.imag()), 1e-3 * (top + 1.0)));
  return out;
}

bool PartialFractions::operator()(double w, cd* out) const {
  if (lambda_.empty()) return false;
  const int n = n_, k = k_;
  thread_local std::vector<cd> inverse;
  thread_local std::vector<double> inverse_abs;
  if (inverse.size() < static_cast<std::size_t>(n)) {
    inverse.resize(static_cast<std::size_t>(n));
    inverse_abs.resize(static_cast<std::size_t>(n));
  }
  for (int j = 0; j < n; ++j) {
    const cd& l = lambda_[static_cast<std::size_t>(j)];
    const double re = -l.real(), im = w - l.imag(), d = re * re + im * im;
    inverse[static_cast<std::size_t>(j)] = cd(re / d, -im / d);  // 1 / (jw - lambda_j)
    inverse_abs[static_cast<std::size_t>(j)] = 1.0 / std::sqrt(d);
  }
  for (int i = 0; i < k; ++i) {
    cd sum = 0.0;
    double bound = 0.0;
    for (int j = 0; j < n; ++j) {
      const auto at = static_cast<std::size_t>(j * k + i);
      const double ia = inverse_abs[static_cast<std::size_t>(j)];
      sum += residue_[at] * inverse[static_cast<std::size_t>(j)];
      bound += (residue_abs_[at] + residue_eig_[at] * ia) * ia;
    }
    if (!(round_off_ * bound <= kTolerance * std::abs(sum))) return false;
    out[i] = sum;
  }
  return true;
}

FactoredResponse::FactoredResponse(const lti::DelayedSystem& sys, Evaluation evaluation) {
  for (const lti::DelayedTerm& t : sys.terms()) {
    Path p;
    p.n = t.sys.n_states();
    p.d = t.sys.D()(0, 0);
    p.delay_s = t.sys.delay_s() + t.delay_s;
    if (p.n > 0) {
      const Eigen::HessenbergDecomposition<lti::Matrix> hd(t.sys.A());
      const lti::Matrix Q = hd.matrixQ();
      const lti::Matrix H = hd.matrixH();
      const lti::Vector b = Q.transpose() * t.sys.B().col(0);
      const lti::Vector c = (t.sys.C().row(0) * Q).transpose();
      const auto n = static_cast<Eigen::Index>(p.n);
      p.H.resize(static_cast<std::size_t>(n * n));
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) p.H[static_cast<std::size_t>(i * n + j)] = j >= i - 1 ? H(i, j) : 0.0;
      p.h_norm = H.norm();
      p.cb_norm = b.norm() * c.norm();
      p.b.assign(b.data(), b.data() + n);
      p.c.assign(c.data(), c.data() + n);
      if (evaluation == Evaluation::partial_fractions) {
        p.fractions = PartialFractions(t.sys.A(), t.sys.B().col(0), t.sys.C().row(0));
        p.fractions.keep_if_agrees([&p](double w, cd* out) { *out = eliminate(p, w) - p.d; });
      }
    }
    paths_.push_back(std::move(p));
  }
}

double FactoredResponse::tail_bound(double w) const {
  double bound = 0.0;
  for (const Path& p : paths_) {
    if (p.n > 0 && !(w > p.h_norm)) return std::numeric_limits<double>::infinity();
    bound += std::abs(p.d) + (p.n > 0 ? p.cb_norm / (w - p.h_norm) : 0.0);
  }
  return bound;
}

double FactoredResponse::tail_lower_bound(double w) const {
  double sum_d = 0.0, max_d = 0.0, tails = 0.0;
  for (const Path& p : paths_) {
    if (p.n > 0 && !(w > p.h_norm)) return 0.0;
    sum_d += std::abs(p.d);
    max_d = std::max(max_d, std::abs(p.d));
    if (p.n > 0) tails += p.cb_norm / (w - p.h_norm);
  }
  return std::max(0.0, max_d - (sum_d - max_d) - tails);
}

FactoredResponse FactoredResponse::with_extra_delay(double extra_delay_s) const {
  FactoredResponse out = *this;
  for (Path& p : out.paths_) p.delay_s += extra_delay_s;
  return out;
}

// c^T (jw I - H)^{-1} b + d: elimination down the subdiagonal, choosing the
// larger of each adjacent pair as pivot (partial pivoting restricted to the
// only two candidates a Hessenberg column has), then back substitution.
namespace {
// a / b without the C99 Annex G special-case handling of std::complex's
// operator/ (__divdc3): b is a finite non-zero pivot here.
inline cd divide(cd a, cd b) {
  const double d = b.real() * b.real() + b.imag() * b.imag();
  return {(a.real() * b.real() + a.imag() * b.imag()) / d, (a.imag() * b.real() - a.real() * b.imag()) / d};
}
inline double norm2(cd a) { return a.real() * a.real() + a.imag() * a.imag(); }
}  // namespace

cd FactoredResponse::rational(const Path& p, double w) {
  if (p.n == 0) return p.d;
  cd modal;
  if (p.fractions(w, &modal)) return modal + p.d;
  return eliminate(p, w);
}

cd FactoredResponse::eliminate(const Path& p, double w) {
  const int n = p.n;
  if (n == 0) return p.d;
  // Scratch reused per thread: no allocation (and no zero-filling) per point.
  thread_local std::vector<cd> scratch;
  const auto need = static_cast<std::size_t>(n * n + n);
  if (scratch.size() < need) scratch.resize(need);
  cd* m = scratch.data();
  cd* x = m + n * n;
  for (int i = 0; i < n; ++i) {
    const int j0 = i > 0 ? i - 1 : 0;
    for (int j = j0; j < n; ++j) m[i * n + j] = -p.H[static_cast<std::size_t>(i * n + j)];
    m[i * n + i] += cd(0.0, w);
    x[i] = p.b[static_cast<std::size_t>(i)];
  }
  for (int k = 0; k + 1 < n; ++k) {
    cd* r0 = m + k * n;
    cd* r1 = m + (k + 1) * n;
    if (r1[k] == 0.0) continue;
    if (norm2(r1[k]) > norm2(r0[k])) {
      for (int j = k; j < n; ++j) std::swap(r0[j], r1[j]);
      std::swap(x[k], x[k + 1]);
    }
    const cd f = divide(r1[k], r0[k]);
    for (int j = k + 1; j < n; ++j) r1[j] -= f * r0[j];
    x[k + 1] -= f * x[k];
  }
  cd y = p.d;
  for (int i = n - 1; i >= 0; --i) {
    cd s = x[i];
    for (int j = i + 1; j < n; ++j) s -= m[i * n + j] * x[j];
    x[i] = divide(s, m[i * n + i]);
    y += p.c[static_cast<std::size_t>(i)] * x[i];
  }
  return y;
}

cd FactoredResponse::operator()(double w) const {
  cd g = 0.0;
  for (const Path& p : paths_) g += rational(p, w) * std::polar(1.0, -w * p.delay_s);
  return g;
}

FactoredColumns::FactoredColumns(const lti::Matrix& A, const lti::Matrix& B, const lti::Matrix& c)
    : n_(static_cast<int>(A.rows())), k_(static_cast<int>(B.cols())) {
  RECKON_DEMAND(A.cols() == A.rows() && B.rows() == A.rows() && c.rows() == 1 && c.cols() == A.rows(),
                "FactoredColumns: A n x n, B n x k, c 1 x n");
  if (n_ == 0) return;
  const Eigen::HessenbergDecomposition<lti::Matrix> hd(A);
  const lti::Matrix Q = hd.matrixQ();
  const lti::Matrix H = hd.matrixH();
  const lti::Matrix b = Q.transpose() * B;
  const lti::Matrix cq = c * Q;
  const auto n = static_cast<Eigen::Index>(n_), k = static_cast<Eigen::Index>(k_);
  H_.resize(static_cast<std::size_t>(n * n));
  B_.resize(static_cast<std::size_t>(n * k));
  c_.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) H_[static_cast<std::size_t>(i * n + j)] = j >= i - 1 ? H(i, j) : 0.0;
    for (Eigen::Index j = 0; j < k; ++j) B_[static_cast<std::size_t>(i * k + j)] = b(i, j);
    c_[static_cast<std::size_t>(i)] = cq(0, i);
  }
  fractions_ = PartialFractions(A, B, c);
  fractions_.keep_if_agrees([this](double w, cd* out) { hessenberg(w, out); });
}

// The partial fractions where their round-off bound allows (header), else
// the elimination.
void FactoredColumns::operator()(double w, cd* out) const {
  if (fractions_.empty() || !fractions_(w, out)) hessenberg(w, out);
}

// c (jw I - H)^{-1} b_i as a row solve: the elimination E M = U (adjacent-
// row pivoting, as rational()) is recorded, z' = c' U^{-1} by forward
// substitution, y' = z' E by replaying the eliminations backwards; then each
// column costs one dot product y' b_i instead of its own back substitution.
void FactoredColumns::hessenberg(double w, cd* out) const {
  const int n = n_, k = k_;
  for (int j = 0; j < k; ++j) out[j] = 0.0;
  if (n == 0) return;
  thread_local std::vector<cd> scratch;
  thread_local std::vector<char> swapped;
  const auto need = static_cast<std::size_t>(n * n + 2 * n);
  if (scratch.size() < need) scratch.resize(need);
  if (swapped.size() < static_cast<std::size_t>(n)) swapped.resize(static_cast<std::size_t>(n));
  cd* m = scratch.data();
  cd* z = m + n * n;
  cd* f = z + n;
  for (int i = 0; i < n; ++i) {
    const int j0 = i > 0 ? i - 1 : 0;
    for (int j = j0; j < n; ++j) m[i * n + j] = -H_[static_cast<std::size_t>(i * n + j)];
    m[i * n + i] += cd(0.0, w);
  }
  for (int r = 0; r + 1 < n; ++r) {
    cd* r0 = m + r * n;
    cd* r1 = m + (r + 1) * n;
    swapped[static_cast<std::size_t>(r)] = 0;
    f[r] = 0.0;
    if (r1[r] == 0.0) continue;
    if (norm2(r1[r]) > norm2(r0[r])) {
      for (int j = r; j < n; ++j) std::swap(r0[j], r1[j]);
      swapped[static_cast<std::size_t>(r)] = 1;
    }
    f[r] = divide(r1[r], r0[r]);
    for (int j = r + 1; j < n; ++j) r1[j] -= f[r] * r0[j];
  }
  for (int j = 0; j < n; ++j) {
    cd sum = c_[static_cast<std::size_t>(j)];
    for (int i = 0; i < j; ++i) sum -= z[i] * m[i * n + j];
    z[j] = divide(sum, m[j * n + j]);
  }
  for (int r = n - 2; r >= 0; --r) {
    z[r] -= f[r] * z[r + 1];
    if (swapped[static_cast<std::size_t>(r)]) std::swap(z[r], z[r + 1]);
  }
  for (int i = 0; i < n; ++i) {
    const double* b = &B_[static_cast<std::size_t>(i * k)];
    for (int j = 0; j < k; ++j) out[j] += z[i] * b[j];
  }
}

}  // namespace reckon::hq
