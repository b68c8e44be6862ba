#pragma once
// Ordinary least squares with the usual term statistics (standard error, t,
// two-sided p) from sigma^2 (X'X)^-1 with n - p residual degrees of freedom.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

namespace reckon::stats {

struct TermEstimate {
  std::string name;
  double coefficient = 0;
  std::optional<double> std_error, t, p_value;  // undefined when no residual df or zero residual
};

struct LinearFit {
  std::vector<TermEstimate> terms;
  std::size_t n = 0;
  int residual_df = 0;
  double sse = 0;                       // residual sum of squares
  std::optional<double> r_squared, adj_r_squared, sigma;
};

// X is n x p (include a column of ones for an intercept). Throws
// NumericalError when X is rank deficient (aliased terms) and InputError
// when n < p or sizes disagree.
LinearFit least_squares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const std::vector<std::string>& names);

// Numerical rank of X (column-pivoting QR), for finding aliased terms.
Eigen::Index matrix_rank(const Eigen::MatrixXd& X);

}  // namespace reckon::stats
