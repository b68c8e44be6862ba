#pragma once
// Small closed-form plants for the hq tests.
#include <vector>

#include "lti/delayed_system.h"
#include "lti/transfer_function.h"

namespace reckon::hq::test {

inline lti::StateSpace tf(std::vector<double> num, std::vector<double> den, double delay_s = 0.0) {
  lti::TransferFunction t;
  t.num = Eigen::Map<Eigen::VectorXd>(num.data(), static_cast<Eigen::Index>(num.size()));
  t.den = Eigen::Map<Eigen::VectorXd>(den.data(), static_cast<Eigen::Index>(den.size()));
  t.delay_s = delay_s;
  lti::StateSpace s = lti::to_state_space(t);
  s.set_delay_s(delay_s);
  return s;
}

inline lti::DelayedSystem delayed(std::vector<double> num, std::vector<double> den, double delay_s = 0.0) {
  return lti::DelayedSystem(tf(std::move(num), std::move(den)), delay_s);
}

}  // namespace reckon::hq::test
