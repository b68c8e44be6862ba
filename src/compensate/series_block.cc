#include "compensate/series_block.h"

#include "common/error.h"
#include "common/small_matvec.h"
#include "lti/discretise.h"

namespace reckon::compensate {

SeriesBlock::SeriesBlock(const lti::StateSpace& block, const std::string& field) : block_(block) {
  if (block.n_inputs() != 1 || block.n_outputs() != 1)
    throw InputError(field, std::to_string(block.n_outputs()) + "x" + std::to_string(block.n_inputs()),
                     "the block must be single-input single-output (pilot's output in, stick out)");
  if (block.delay_s() != 0) throw InputError(field, format_number(block.delay_s()) + " s delay", "the block must be delay-free");
  lti::require_finite(block.A(), field);
  lti::require_finite(block.B(), field);
  lti::require_finite(block.C(), field);
  lti::require_finite(block.D(), field);
}

lti::DelayedSystem SeriesBlock::pilot_view(const lti::StateSpace& plant, double additional_delay_s) const {
  return lti::DelayedSystem(plant, additional_delay_s).after(block_);
}

DiscreteSeriesBlock::DiscreteSeriesBlock(const SeriesBlock& block, double dt_s) {
  const lti::DiscreteStateSpace d = lti::c2d_zoh(block.state_space(), dt_s);
  Ad_ = d.Ad;
  Bd_ = d.Bd;
  Cd_ = d.Cd;
  Dd_ = d.Dd(0, 0);
  const auto n = Ad_.rows();
  x_ = lti::Vector::Zero(n);
  next_ = lti::Vector::Zero(n);
  const Eigen::FullPivLU<lti::Matrix> lu(lti::Matrix::Identity(n, n) - Ad_);
  if (n > 0 && lu.isInvertible()) rest_ = lu.solve(Bd_.col(0));
}

double DiscreteSeriesBlock::step(double u) {
  const int n = static_cast<int>(x_.size());
  double y = Dd_ * u;
  const double* c = Cd_.data();
  const double* x = x_.data();
  for (int i = 0; i < n; ++i) y += c[i] * x[i];
  double* next = next_.data();
  small_matvec(Ad_.data(), n, x, next);
  const double* b = Bd_.data();
  for (int i = 0; i < n; ++i) next[i] += b[i] * u;
  x_.swap(next_);
  return y;
}

void DiscreteSeriesBlock::reset(double u) {
  if (rest_.size() == x_.size() && x_.size() > 0)
    x_ = rest_ * u;
  else
    x_.setZero();
}

}  // namespace reckon::compensate
