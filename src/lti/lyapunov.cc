#include "lti/lyapunov.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "common/error.h"
#include "lti/slicot.h"

namespace reckon::lti {

namespace {

void check_inputs(const Matrix& A, const Matrix& Q) {
  RECKON_DEMAND(A.rows() == A.cols(), "lyapunov: A must be square");
  RECKON_DEMAND(Q.rows() == A.rows() && Q.cols() == A.rows(), "lyapunov: Q must be the size of A");
  require_finite(A, "A");
  require_finite(Q, "Q");
  RECKON_DEMAND((Q - Q.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, Q.cwiseAbs().maxCoeff()),
                "lyapunov: Q must be symmetric");
}

void throw_on_info(char dico, int info, int n) {
  RECKON_DEMAND(info >= 0, "lyapunov: SB03MD rejected argument " + std::to_string(-info));
  const std::string name = dico == 'C' ? "lyapunov_continuous" : "lyapunov_discrete";
  if (info > 0 && info <= n) throw NumericalError(name + ": SLICOT SB03MD info = " + std::to_string(info) + ": the QR algorithm failed");
  if (info == n + 1)
    throw NumericalError(name + ": SLICOT SB03MD info = " + std::to_string(info) +
                         (dico == 'C' ? ": A and -A' have (almost) common eigenvalues"
                                      : ": A has (almost) reciprocal eigenvalues") +
                         "; the solution is not unique");
}

// SB03MD with TRANA = 'T' (op(A) = A'), so that its op(A)' X + X op(A) reads
// A X + X A', and C = -Q. fact = 'N': a is A, overwritten by its Schur form
// and u by the Schur vectors; 'F': a and u hold them already.
Matrix sb03md(char dico, char fact, Matrix& a, Matrix& u, const Matrix& Q, std::vector<double>* wr_out = nullptr,
              std::vector<double>* wi_out = nullptr) {
  const int n = static_cast<int>(a.rows());
  if (n == 0) return Matrix::Zero(0, 0);
  Matrix x = -0.5 * (Q + Q.transpose());  // overwritten by X
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  const int ldwork = std::max({1, 2 * n * n, 3 * n}) + 64 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> iwork(static_cast<std::size_t>(n * n));
  double scale = 1.0, sep = 0.0, ferr = 0.0;
  int info = 0;
  sb03md_(&dico, "X", &fact, "T", &n, a.data(), &n, u.data(), &n, x.data(), &n, &scale, &sep, &ferr, wr.data(), wi.data(),
          iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  throw_on_info(dico, info, n);
  if (wr_out) *wr_out = wr;
  if (wi_out) *wi_out = wi;
  x /= scale;  // SB03MD solves for scale * C to avoid overflow
  return 0.5 * (x + x.transpose());
}

Matrix sb03md(char dico, const Matrix& A, const Matrix& Q) {
  check_inputs(A, Q);
  Matrix a = A;  // overwritten by the Schur form
  Matrix u(A.rows(), A.rows());
  return sb03md(dico, 'N', a, u, Q);
}

}  // namespace

Matrix lyapunov_continuous(const Matrix& A, const Matrix& Q) { return sb03md('C', A, Q); }

Matrix lyapunov_discrete(const Matrix& A, const Matrix& Q) { return sb03md('D', A, Q); }

}  // namespace reckon::lti

namespace reckon::lti {

ContinuousLyapunov::ContinuousLyapunov(const Matrix& A) : schur_(A), u_(A.rows(), A.rows()) {
  check_inputs(A, Matrix::Zero(A.rows(), A.rows()));
  const int n = static_cast<int>(A.rows());
  abscissa_ = -std::numeric_limits<double>::infinity();
  if (n == 0) return;
  // DGEES as SB03MD calls it with FACT = 'N' (JOBVS = 'V', no ordering).
  int sdim = 0, info = 0, bwork = 0;
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  const int ldwork = std::max({1, 2 * n * n, 3 * n}) + 64 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  dgees_("V", "N", nullptr, &n, schur_.data(), &n, &sdim, wr.data(), wi.data(), u_.data(), &n, dwork.data(), &ldwork,
         &bwork, &info, 1, 1);
  throw_on_info('C', info, n);
  for (double r : wr) abscissa_ = std::max(abscissa_, r);
}

ContinuousLyapunov ContinuousLyapunov::from_eigen_schur(const Matrix& A) {
  check_inputs(A, Matrix::Zero(A.rows(), A.rows()));
  ContinuousLyapunov out;
  const Eigen::Index n = A.rows();
  out.abscissa_ = -std::numeric_limits<double>::infinity();
  if (n == 0) return out;
  const Eigen::RealSchur<Matrix> schur(A);
  if (schur.info() != Eigen::Success) throw NumericalError("lyapunov_continuous: the real Schur form did not converge");
  out.schur_ = schur.matrixT();
  out.u_ = schur.matrixU();
  // Eigenvalues from the diagonal blocks: a 2 x 2 block [a b; c d] is a
  // complex pair with real part (a + d) / 2.
  for (Eigen::Index i = 0; i < n;) {
    if (i + 1 < n && out.schur_(i + 1, i) != 0.0) {
      out.abscissa_ = std::max(out.abscissa_, 0.5 * (out.schur_(i, i) + out.schur_(i + 1, i + 1)));
      i += 2;
    } else {
      out.abscissa_ = std::max(out.abscissa_, out.schur_(i, i));
      i += 1;
    }
  }
  return out;
}

Matrix ContinuousLyapunov::solve(const Matrix& Q) const {
  check_inputs(schur_, Q);
  Matrix a = schur_, u = u_;
  return sb03md('C', 'F', a, u, Q);
}

}  // namespace reckon::lti
