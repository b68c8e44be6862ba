#include "lti/riccati.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "common/error.h"
#include "lti/lyapunov.h"
#include "lti/slicot.h"

namespace reckon::lti {

namespace {

std::string shape(const Matrix& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

void check_riccati_inputs(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  const auto n = A.rows(), m = B.cols();
  if (A.cols() != n) throw InputError("A", shape(A), "must be square");
  if (B.rows() != n) throw InputError("B", shape(B), "must have as many rows as A");
  if (Q.rows() != n || Q.cols() != n) throw InputError("Q", shape(Q), "must be " + std::to_string(n) + "x" + std::to_string(n));
  if (R.rows() != m || R.cols() != m) throw InputError("R", shape(R), "must be " + std::to_string(m) + "x" + std::to_string(m));
  require_finite(A, "A");
  require_finite(B, "B");
  require_finite(Q, "Q");
  require_finite(R, "R");
  if ((Q - Q.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, Q.cwiseAbs().maxCoeff()))
    throw InputError("Q", "non-symmetric", "must be symmetric");
  if ((R - R.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, R.cwiseAbs().maxCoeff()))
    throw InputError("R", "non-symmetric", "must be symmetric");
  Eigen::LLT<Matrix> llt(R);
  if (llt.info() != Eigen::Success) throw InputError("R", "not positive definite", "must be symmetric positive definite");
}

const char* sb02od_reason(int info) {
  switch (info) {
    case 1: return "the extended matrix pencil is singular";
    case 2: return "the QZ algorithm failed";
    case 3: return "reordering of the generalised eigenvalues failed";
    case 4: return "round-off moved eigenvalues across the stability boundary";
    case 5: return "no stabilising solution: the system is not stabilisable/detectable (solution dimension != n)";
    case 6: return "singular matrix while forming the solution";
    default: return "illegal argument";
  }
}

// SB02OD with B and R given, L = 0, stable eigenvalues first.
Matrix sb02od(char dico, const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  check_riccati_inputs(A, B, Q, R);
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols()), p = 0;
  if (n == 0) return Matrix::Zero(0, 0);
  const int lda = n, ldb = n, ldq = n, ldr = std::max(1, m), ldl = 1, ldx = n;
  const int lds = 2 * n + m, ldt = 2 * n + m, ldu = 2 * n;
  Matrix X = Matrix::Zero(n, n);
  std::vector<double> alfar(2 * n), alfai(2 * n), beta(2 * n);
  std::vector<double> S(static_cast<std::size_t>(lds) * (2 * n + m)), T(static_cast<std::size_t>(ldt) * 2 * n),
      U(static_cast<std::size_t>(ldu) * 2 * n);
  const int ldwork = std::max({7 * (2 * n + 1) + 16, 16 * n, 2 * n + m, 3 * m, 64 * (2 * n + m)});
  std::vector<double> dwork(ldwork);
  std::vector<int> iwork(std::max({1, m, 2 * n})), bwork(2 * n);
  double l_dummy = 0.0, rcond = 0.0, tol = 0.0;
  int info = 0;
  // Column-major copies (Eigen's default storage is column-major already).
  const Matrix a = A, b = B, q = Q, r = R;
  sb02od_(&dico, "B", "N", "U", "Z", "S", &n, &m, &p, a.data(), &lda, b.data(), &ldb, q.data(), &ldq, r.data(), &ldr,
          &l_dummy, &ldl, &rcond, X.data(), &ldx, alfar.data(), alfai.data(), beta.data(), S.data(), &lds, T.data(),
          &ldt, U.data(), &ldu, &tol, iwork.data(), dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  if (info != 0)
    throw NumericalError(std::string(dico == 'C' ? "care" : "dare") + ": SLICOT SB02OD info = " + std::to_string(info) +
                         ": " + sb02od_reason(info));
  return 0.5 * (X + X.transpose());
}

// Kleinman's iteration for A'X + XA - XBR^{-1}B'X + Q = 0 from the gain K and
// the previous solution X_prev; {X, K} at convergence.
std::optional<std::pair<Matrix, Matrix>> newton_kleinman(const Matrix& A, const Matrix& B, const Matrix& Q,
                                                         const Matrix& R, Matrix K, Matrix X_prev, int max_steps) {
  check_riccati_inputs(A, B, Q, R);
  if (K.rows() != B.cols() || K.cols() != A.rows()) throw InputError("K", shape(K), "must be " + shape(B.transpose()));
  if (X_prev.rows() != A.rows() || X_prev.cols() != A.rows()) throw InputError("X", shape(X_prev), "must be " + shape(A));
  const Eigen::LLT<Matrix> r(R);
  const Matrix Bt = B.transpose();
  double last_moved = -1.0;
  for (int step = 0; step < max_steps; ++step) {
    const Matrix closed = A - B * K;
    Matrix rhs = Q + K.transpose() * R * K;
    rhs = 0.5 * (rhs + rhs.transpose());
    Matrix X;
    try {
      const ContinuousLyapunov lyap = ContinuousLyapunov::from_eigen_schur(closed.transpose());
      if (!(lyap.spectral_abscissa() < 0)) return std::nullopt;
      X = lyap.solve(rhs);
    } catch (const NumericalError&) {
      return std::nullopt;
    }
    if (!X.allFinite()) return std::nullopt;
    K = r.solve(Bt * X);
    const double x_norm = X.norm();
    const double moved = x_norm > 0 ? (X - X_prev).norm() / x_norm : (X - X_prev).norm();
    X_prev = std::move(X);
    // The step moved X by about the previous iterate's error e_k, and the
    // new error is e_{k+1} ~ c e_k^2, c estimated from the last two steps
    // (too large, never too small, while convergence is not yet quadratic).
    const bool settled = moved <= 1e-10 || (last_moved > 0 && moved <= 1e-6 &&
                                            (moved / (last_moved * last_moved)) * moved * moved <= 1e-16);
    if (settled) return std::pair<Matrix, Matrix>{std::move(X_prev), std::move(K)};
    last_moved = moved;
  }
  return std::nullopt;
}

}  // namespace

Matrix care(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) { return sb02od('C', A, B, Q, R); }

Matrix dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) { return sb02od('D', A, B, Q, R); }

LqrResult lqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  const Matrix S = care(A, B, Q, R);
  return {R.llt().solve(B.transpose() * S), S};
}

KalmanResult kalman_continuous(const Matrix& A, const Matrix& G, const Matrix& C, const Matrix& Qn, const Matrix& Rn) {
  if (G.rows() != A.rows()) throw InputError("G", shape(G), "must have as many rows as A");
  if (Qn.rows() != G.cols() || Qn.cols() != G.cols())
    throw InputError("q", shape(Qn), "process noise covariance must be " + std::to_string(G.cols()) + "x" + std::to_string(G.cols()));
  if (C.cols() != A.rows()) throw InputError("C", shape(C), "must have as many columns as A");
  require_finite(G, "G");
  require_finite(Qn, "q");
  require_finite(C, "C");
  // Dual of the regulator: A P + P A' - P C' R^{-1} C P + G Q G' = 0.
  const Matrix P = care(A.transpose(), C.transpose(), G * Qn * G.transpose(), Rn);
  const Matrix L = Rn.llt().solve(C * P).transpose();
  return {L, P};
}

}  // namespace reckon::lti

namespace reckon::lti {

std::optional<LqrResult> lqr_newton(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                                    const LqrResult& start, int max_steps) {
  auto x = newton_kleinman(A, B, Q, R, start.K, start.S, max_steps);
  if (!x) return std::nullopt;
  // The gain as lqr() forms it from its solution.
  return LqrResult{R.llt().solve(B.transpose() * x->first), x->first};
}

std::optional<KalmanResult> kalman_continuous_newton(const Matrix& A, const Matrix& G, const Matrix& C, const Matrix& Qn,
                                                     const Matrix& Rn, const KalmanResult& start, int max_steps) {
  if (G.rows() != A.rows()) throw InputError("G", shape(G), "must have as many rows as A");
  if (C.cols() != A.rows()) throw InputError("C", shape(C), "must have as many columns as A");
  const Matrix GQG = G * Qn * G.transpose();
  auto x = newton_kleinman(A.transpose(), C.transpose(), 0.5 * (GQG + GQG.transpose()), Rn, start.L.transpose(), start.P,
                           max_steps);
  if (!x) return std::nullopt;
  return KalmanResult{Rn.llt().solve(C * x->first).transpose(), x->first};
}

}  // namespace reckon::lti
