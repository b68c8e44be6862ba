#include "compensate/horizon_gains.h"

#include <cmath>

#include "common/error.h"
#include "lti/matrix_exponential.h"

namespace reckon::compensate {

namespace {
// Van Loan anchors every kAnchorEvery grid points keep the semigroup
// recursion's rounding from accumulating over a long table.
constexpr int kAnchorEvery = 16;
}  // namespace

HorizonGains::HorizonGains(const lti::Matrix& A, const lti::Matrix& B, const lti::Matrix& K, double max_horizon_s,
                           double grid_s) {
  if (!std::isfinite(max_horizon_s) || !(max_horizon_s > 0) || max_horizon_s > 100)
    throw InputError("max_horizon_s", format_number(max_horizon_s), "must be in (0, 100] s");
  if (!std::isfinite(grid_s) || !(grid_s > 0)) throw InputError("grid_s", format_number(grid_s), "must be finite and > 0");
  const auto n = A.rows();
  if (A.cols() != n || B.rows() != n || B.cols() != 1 || K.rows() != 1 || K.cols() != n)
    throw InputError("predictor model", std::to_string(n) + " states", "A, B, K shapes do not match (n x n, n x 1, 1 x n)");
  n_ = static_cast<int>(n);
  h_ = grid_s;
  max_s_ = max_horizon_s;
  A_ = A;
  B_ = B.col(0);
  const int N = static_cast<int>(std::ceil(max_horizon_s / grid_s - 1e-9));
  rows_.assign(static_cast<std::size_t>(N + 1) * static_cast<std::size_t>(n_), 0.0);
  gammas_.assign(static_cast<std::size_t>(N + 1), 0.0);
  const lti::DelayIntegral step = lti::van_loan(A, B, grid_s);
  lti::Matrix row(1, n);
  double g = 0;
  for (int k = 0; k <= N; ++k) {
    if (k % kAnchorEvery == 0) {
      const lti::DelayIntegral a = lti::van_loan(A, B, k * grid_s);
      row = K * a.phi;
      g = (K * a.gamma)(0, 0);
    } else {
      g += (row * step.gamma)(0, 0);  // uses the previous row: K phi(tau) Gamma(h)
      row = row * step.phi;
    }
    for (int j = 0; j < n_; ++j) rows_[static_cast<std::size_t>(k) * n_ + j] = row(0, j);
    gammas_[static_cast<std::size_t>(k)] = g;
  }
  w_.assign(static_cast<std::size_t>(n_), 0.0);
  wn_.assign(static_cast<std::size_t>(n_), 0.0);
}

double HorizonGains::evaluate(double tau_s, lti::Matrix& K_phi) const {
  if (!(tau_s >= 0) || !(tau_s <= max_s_ + 1e-12))
    throw InputError("horizon_s", format_number(tau_s), "must be in [0, " + format_number(max_s_) + "] s (the horizon range prepared)");
  const int N = static_cast<int>(gammas_.size()) - 1;
  int k = static_cast<int>(std::floor(tau_s / h_));
  if (k > N) k = N;
  if (k < 0) k = 0;
  const double r = tau_s - k * h_;
  const double* row = rows_.data() + static_cast<std::size_t>(k) * n_;
  // w_j = K phi(kh) (A r)^j / j!: phi part = sum w_j, Gamma part = sum (w_j B) r / (j + 1).
  double scale = 0;
  for (int i = 0; i < n_; ++i) {
    w_[i] = row[i];
    K_phi(0, i) = row[i];
    scale = std::max(scale, std::abs(row[i]));
  }
  double g = gammas_[static_cast<std::size_t>(k)];
  if (r > 0) {
    for (int j = 0; j < 40; ++j) {
      double wb = 0;
      for (int i = 0; i < n_; ++i) wb += w_[i] * B_(i);
      g += wb * r / (j + 1);
      // w_{j+1} = w_j A r / (j + 1)
      double big = 0;
      const double f = r / (j + 1);
      for (int c = 0; c < n_; ++c) {
        double s = 0;
        for (int i = 0; i < n_; ++i) s += w_[i] * A_(i, c);
        wn_[c] = s * f;
        big = std::max(big, std::abs(wn_[c]));
      }
      for (int i = 0; i < n_; ++i) {
        w_[i] = wn_[i];
        K_phi(0, i) += wn_[i];
      }
      if (big <= 1e-17 * scale) {
        // the terms after this one are below rounding; add this one's Gamma part
        double wb2 = 0;
        for (int i = 0; i < n_; ++i) wb2 += w_[i] * B_(i);
        g += wb2 * r / (j + 2);
        break;
      }
    }
  }
  return g;
}

}  // namespace reckon::compensate
