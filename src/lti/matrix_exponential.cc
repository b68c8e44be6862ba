#include "lti/matrix_exponential.h"

#include <unsupported/Eigen/MatrixFunctions>

#include "common/error.h"

namespace reckon::lti {

Matrix expm(const Matrix& M) {
  RECKON_DEMAND(M.rows() == M.cols(), "expm needs a square matrix, got " + std::to_string(M.rows()) + "x" + std::to_string(M.cols()));
  require_finite(M, "matrix");
  if (M.size() == 0) return M;
  return M.exp();
}

DelayIntegral van_loan(const Matrix& A, const Matrix& B, double tau_s) {
  if (!std::isfinite(tau_s) || tau_s < 0) throw InputError("delay_s", format_number(tau_s), "must be finite and >= 0");
  const auto n = A.rows(), m = B.cols();
  RECKON_DEMAND(A.cols() == n, "van_loan: A must be square");
  RECKON_DEMAND(B.rows() == n, "van_loan: B must have as many rows as A");
  // Block exponential (Van Loan 1978): the upper-right block is the integral
  // of e^{As} B over [0, tau], with no inverse of A anywhere.
  Matrix M = Matrix::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * tau_s;
  M.topRightCorner(n, m) = B * tau_s;
  const Matrix E = expm(M);
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

}  // namespace reckon::lti
