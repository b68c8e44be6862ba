#include "lti/transfer_function.h"

#include <cmath>

#include "common/error.h"

namespace reckon::lti {

namespace {
Vector strip_leading_zeros(const Vector& p) {
  Eigen::Index k = 0;
  while (k < p.size() - 1 && p(k) == 0.0) ++k;
  return p.tail(p.size() - k);
}

std::complex<double> polyval(const Vector& p, std::complex<double> s) {
  std::complex<double> acc = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) acc = acc * s + p(i);
  return acc;
}
}  // namespace

std::complex<double> TransferFunction::eval(std::complex<double> s) const { return polyval(num, s) / polyval(den, s); }

TransferFunction TransferFunction::normalised() const {
  if (den.size() == 0) throw InputError("den", "[]", "denominator is empty");
  require_finite(num, "num");
  require_finite(den, "den");
  Vector d = strip_leading_zeros(den);
  if (d(0) == 0.0) throw InputError("den", "0", "denominator is zero");
  Vector n = num.size() ? strip_leading_zeros(num) : Vector::Zero(1);
  return {n / d(0), d / d(0), delay_s};
}

Vector poly_multiply(const Vector& a, const Vector& b) {
  Vector c = Vector::Zero(a.size() + b.size() - 1);
  for (Eigen::Index i = 0; i < a.size(); ++i)
    for (Eigen::Index j = 0; j < b.size(); ++j) c(i + j) += a(i) * b(j);
  return c;
}

Vector poly_add(const Vector& a, const Vector& b) {
  const auto n = std::max(a.size(), b.size());
  Vector c = Vector::Zero(n);
  c.tail(a.size()) += a;
  c.tail(b.size()) += b;
  return c;
}

Vector poly_from_roots(const Eigen::VectorXcd& roots) {
  Eigen::VectorXcd p = Eigen::VectorXcd::Ones(1);
  for (Eigen::Index k = 0; k < roots.size(); ++k) {
    Eigen::VectorXcd q = Eigen::VectorXcd::Zero(p.size() + 1);
    q.head(p.size()) += p;
    q.tail(p.size()) -= roots(k) * p;
    p = q;
  }
  return p.real();  // complex roots come in conjugate pairs for real systems
}

Eigen::VectorXcd poly_roots(const Vector& p_in) {
  const Vector p = strip_leading_zeros(p_in);
  const auto n = p.size() - 1;
  if (n <= 0) return {};
  // Companion matrix eigenvalues (what Octave's roots() does).
  Matrix Cm = Matrix::Zero(n, n);
  Cm.row(0) = -p.tail(n).transpose() / p(0);
  if (n > 1) Cm.bottomLeftCorner(n - 1, n - 1) = Matrix::Identity(n - 1, n - 1);
  return Eigen::EigenSolver<Matrix>(Cm, false).eigenvalues();
}

StateSpace to_state_space(const TransferFunction& tf_in) {
  const TransferFunction tf = tf_in.normalised();
  const auto n = tf.den.size() - 1;
  if (tf.num.size() - 1 > n)
    throw InputError("num", "degree " + std::to_string(tf.num.size() - 1), "improper transfer function (degree above the denominator's " + std::to_string(n) + ")");
  Vector num = Vector::Zero(n + 1);
  num.tail(tf.num.size()) = tf.num;
  const double d = num(0);  // direct feedthrough
  // Controllable canonical form: x1' = -a1 x1 - ... - an xn + u, x_{k+1}' = x_k.
  Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 1), C = Matrix::Zero(1, n);
  if (n > 0) {
    A.row(0) = -tf.den.tail(n).transpose();
    if (n > 1) A.bottomLeftCorner(n - 1, n - 1) = Matrix::Identity(n - 1, n - 1);
    B(0, 0) = 1.0;
    C.row(0) = (num.tail(n) - d * tf.den.tail(n)).transpose();
  }
  Matrix D(1, 1);
  D(0, 0) = d;
  return StateSpace(A, B, C, D, tf.delay_s);
}

TransferFunction to_transfer_function(const StateSpace& sys_in, int output, int input) {
  const StateSpace sys = sys_in.siso(output, input);
  const auto n = sys.n_states();
  // den = det(sI - A); num = det(sI - A + B C) + (D - 1) det(sI - A), the
  // determinant identity det(sI - A + BC) = det(sI - A)(1 + C (sI - A)^{-1} B).
  const Vector den = poly_from_roots(Eigen::EigenSolver<Matrix>(sys.A(), false).eigenvalues());
  if (n == 0) return {Vector::Constant(1, sys.D()(0, 0)), Vector::Ones(1), sys.delay_s()};
  const Matrix Abc = sys.A() - sys.B() * sys.C();
  const Vector det_bc = poly_from_roots(Eigen::EigenSolver<Matrix>(Abc, false).eigenvalues());
  Vector num = det_bc - den + sys.D()(0, 0) * den;
  // Clean round-off in the leading coefficients so the degree comes out right.
  const double scale = num.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < num.size(); ++i)
    if (std::abs(num(i)) <= 1e-12 * scale) num(i) = 0.0;
  if (scale == 0.0) num = Vector::Zero(1);
  return TransferFunction{num, den, sys.delay_s()}.normalised();
}

}  // namespace reckon::lti
