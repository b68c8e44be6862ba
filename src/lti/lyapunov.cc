#include "lti/lyapunov.h"

#include <algorithm>
#include <string>
#include <vector>

#include "common/error.h"
#include "lti/slicot.h"

namespace reckon::lti {

namespace {

// SB03MD with TRANA = 'T' (op(A) = A'), so that its op(A)' X + X op(A) reads
// A X + X A', and C = -Q.
Matrix sb03md(char dico, const Matrix& A, const Matrix& Q) {
  RECKON_DEMAND(A.rows() == A.cols(), "lyapunov: A must be square");
  RECKON_DEMAND(Q.rows() == A.rows() && Q.cols() == A.rows(), "lyapunov: Q must be the size of A");
  require_finite(A, "A");
  require_finite(Q, "Q");
  RECKON_DEMAND((Q - Q.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, Q.cwiseAbs().maxCoeff()),
                "lyapunov: Q must be symmetric");
  const int n = static_cast<int>(A.rows());
  if (n == 0) return Matrix::Zero(0, 0);
  Matrix a = A;  // overwritten by the Schur form
  Matrix u(n, n);
  Matrix x = -0.5 * (Q + Q.transpose());  // overwritten by X
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  const int ldwork = std::max({1, 2 * n * n, 3 * n}) + 64 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> iwork(static_cast<std::size_t>(n * n));
  double scale = 1.0, sep = 0.0, ferr = 0.0;
  int info = 0;
  sb03md_(&dico, "X", "N", "T", &n, a.data(), &n, u.data(), &n, x.data(), &n, &scale, &sep, &ferr, wr.data(), wi.data(),
          iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  RECKON_DEMAND(info >= 0, "lyapunov: SB03MD rejected argument " + std::to_string(-info));
  const std::string name = dico == 'C' ? "lyapunov_continuous" : "lyapunov_discrete";
  if (info > 0 && info <= n) throw NumericalError(name + ": SLICOT SB03MD info = " + std::to_string(info) + ": the QR algorithm failed");
  if (info == n + 1)
    throw NumericalError(name + ": SLICOT SB03MD info = " + std::to_string(info) +
                         (dico == 'C' ? ": A and -A' have (almost) common eigenvalues"
                                      : ": A has (almost) reciprocal eigenvalues") +
                         "; the solution is not unique");
  x /= scale;  // SB03MD solves for scale * C to avoid overflow
  return 0.5 * (x + x.transpose());
}

}  // namespace

Matrix lyapunov_continuous(const Matrix& A, const Matrix& Q) { return sb03md('C', A, Q); }

Matrix lyapunov_discrete(const Matrix& A, const Matrix& Q) { return sb03md('D', A, Q); }

}  // namespace reckon::lti
