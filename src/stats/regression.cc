#include "stats/regression.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "stats/student_t.h"

namespace reckon::stats {

Eigen::Index matrix_rank(const Eigen::MatrixXd& X) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  qr.setThreshold(1e-10);
  return qr.rank();
}

LinearFit least_squares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const std::vector<std::string>& names) {
  const Eigen::Index n = X.rows(), p = X.cols();
  if (y.size() != n || static_cast<Eigen::Index>(names.size()) != p)
    throw InputError("regression", std::to_string(n) + " rows", "X, y and term names disagree in size");
  if (n < p) throw InputError("observations", std::to_string(n), "fewer than the " + std::to_string(p) + " model terms");
  if (matrix_rank(X) < p) throw NumericalError("regression: the model terms are aliased (design matrix rank deficient)");

  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  const Eigen::VectorXd b = qr.solve(y);
  const Eigen::VectorXd resid = y - X * b;
  LinearFit fit;
  fit.n = static_cast<std::size_t>(n);
  fit.residual_df = static_cast<int>(n - p);
  fit.sse = resid.squaredNorm();
  const double mean = y.mean();
  const double sst = (y.array() - mean).square().sum();
  if (sst > 0) fit.r_squared = 1 - fit.sse / sst;
  // The covariance needs (X'X)^-1; X has full column rank here.
  const Eigen::MatrixXd xtx_inv = (X.transpose() * X).ldlt().solve(Eigen::MatrixXd::Identity(p, p));
  std::optional<double> s2;
  if (fit.residual_df > 0) {
    s2 = fit.sse / fit.residual_df;
    fit.sigma = std::sqrt(*s2);
    if (sst > 0) fit.adj_r_squared = 1 - (*s2) / (sst / static_cast<double>(n - 1));
  }
  for (Eigen::Index j = 0; j < p; ++j) {
    TermEstimate t;
    t.name = names[static_cast<std::size_t>(j)];
    t.coefficient = b(j);
    // A residual at rounding level is an exact fit: no meaningful p.
    if (s2 && fit.sse > 1e-24 * std::max(sst, 1.0)) {
      t.std_error = std::sqrt(*s2 * xtx_inv(j, j));
      t.t = b(j) / *t.std_error;
      t.p_value = t_two_sided_p(*t.t, fit.residual_df);
    }
    fit.terms.push_back(t);
  }
  return fit;
}

}  // namespace reckon::stats
