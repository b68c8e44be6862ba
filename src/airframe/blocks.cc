#include "airframe/blocks.h"

#include <cmath>

#include "airframe/validate.h"
#include "common/error.h"
#include "lti/transfer_function.h"

namespace reckon::airframe {

namespace {
std::string poly_text(const lti::Vector& p) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < p.size(); ++i) s += (i ? ", " : "") + format_number(p(i));
  return s + "]";
}

std::string derivative_unit(const std::string& unit, int k) {
  if (k == 0) return unit;
  return unit + "/s" + (k > 1 ? "^" + std::to_string(k) : "");
}
}  // namespace

void validate(const Block& b, const std::string& prefix) {
  if (b.num.size() == 0) throw InputError(prefix + ".num", "[]", "needs at least one coefficient");
  if (b.den.size() == 0) throw InputError(prefix + ".den", "[]", "needs at least one coefficient");
  for (Eigen::Index i = 0; i < b.num.size(); ++i) require_finite(b.num(i), prefix + ".num[" + std::to_string(i) + "]");
  for (Eigen::Index i = 0; i < b.den.size(); ++i) require_finite(b.den(i), prefix + ".den[" + std::to_string(i) + "]");
  if (b.den(0) == 0.0) throw InputError(prefix + ".den", poly_text(b.den), "leading coefficient must not be zero");
  if (b.num.size() > b.den.size())
    throw InputError(prefix + ".num", poly_text(b.num), "improper block: numerator degree above the denominator's");
  if (b.den.size() > 1) {
    const Eigen::VectorXcd roots = lti::poly_roots(b.den);
    for (Eigen::Index i = 0; i < roots.size(); ++i)
      if (!(roots(i).real() < 0.0))
        throw InputError(prefix + ".den", poly_text(b.den), "has a pole that is not in the left half plane");
  }
}

Block first_order_lag(const std::string& name, double pole_rad_s) {
  require_positive(pole_rad_s, name + ".pole_rad_s");
  Block b{name, lti::Vector(1), lti::Vector(2)};
  b.num << pole_rad_s;
  b.den << 1.0, pole_rad_s;
  return b;
}

Block second_order_lag(const std::string& name, double omega_rad_s, double zeta) {
  require_positive(omega_rad_s, name + ".omega_rad_s");
  require_positive(zeta, name + ".zeta");
  Block b{name, lti::Vector(1), lti::Vector(3)};
  b.num << omega_rad_s * omega_rad_s;
  b.den << 1.0, 2.0 * zeta * omega_rad_s, omega_rad_s * omega_rad_s;
  return b;
}

lti::StateSpace realise(const Block& b, const lti::Signal& signal) {
  validate(b, b.name);
  // Strip leading zeros of the numerator so a constant numerator is seen as one.
  Eigen::Index first = 0;
  while (first + 1 < b.num.size() && b.num(first) == 0.0) ++first;
  const lti::Vector num = b.num.tail(b.num.size() - first);
  const lti::Vector den = b.den / b.den(0);
  const auto n = static_cast<int>(den.size()) - 1;

  lti::StateSpace sys;
  if (num.size() == 1 && n > 0) {
    // x_k = y^(k-1): x_k' = x_{k+1}, x_n' = -a0 x1 - ... - a_{n-1} x_n + b0 u.
    lti::Matrix A = lti::Matrix::Zero(n, n), B = lti::Matrix::Zero(n, 1), C = lti::Matrix::Zero(1, n);
    for (int k = 0; k + 1 < n; ++k) A(k, k + 1) = 1.0;
    for (int k = 0; k < n; ++k) A(n - 1, k) = -den(n - k);
    B(n - 1, 0) = num(0) / b.den(0);
    C(0, 0) = 1.0;
    sys = lti::StateSpace(A, B, C, lti::Matrix::Zero(1, 1));
    sys.states.clear();
    for (int k = 0; k < n; ++k)
      sys.states.push_back({b.name + (k == 0 ? "" : "_rate" + (k > 1 ? std::to_string(k) : "")),
                            derivative_unit(signal.unit, k)});
  } else {
    lti::TransferFunction tf;
    tf.num = num;
    tf.den = b.den;
    sys = lti::to_state_space(tf);
    for (int k = 0; k < sys.n_states(); ++k) sys.states[k] = {b.name + ".x" + std::to_string(k + 1), ""};
  }
  sys.name = b.name;
  sys.inputs = {{signal.name + "_in", signal.unit}};
  sys.outputs = {{signal.name, signal.unit}};
  return sys;
}

void validate(const PitchRateFeedback& f, const std::string& prefix) {
  require_finite(f.gain_s, prefix + ".gain");
  require_non_negative(f.washout_rad_s, prefix + ".washout_rad_s");
}

lti::StateSpace pitch_rate_feedback_block(const PitchRateFeedback& f) {
  validate(f, "pitch_rate_feedback");
  lti::StateSpace h;
  if (f.washout_rad_s > 0.0) {
    // W(s) q = q - a x, x' = -a x + q (x is q low-passed and integrated: rad).
    const double a = f.washout_rad_s;
    lti::Matrix A(1, 1), B(1, 2), C(1, 1), D(1, 2);
    A << -a;
    B << 0.0, 1.0;
    C << -a * f.gain_s;
    D << 0.0, f.gain_s;
    h = lti::StateSpace(A, B, C, D);
    h.states = {{"q_washout", "rad"}};
  } else {
    lti::Matrix D(1, 2);
    D << 0.0, f.gain_s;
    h = lti::StateSpace(lti::Matrix::Zero(0, 0), lti::Matrix::Zero(0, 2), lti::Matrix::Zero(1, 0), D);
    h.states.clear();
  }
  h.name = "pitch rate feedback";
  h.inputs = {{"theta", "rad"}, {"q", "rad/s"}};
  h.outputs = {{"delta_e_feedback", "rad"}};
  return h;
}

lti::StateSpace permute_states(const lti::StateSpace& sys, const std::vector<int>& order) {
  const int n = sys.n_states();
  RECKON_DEMAND(static_cast<int>(order.size()) == n, "permute_states: the order must list every state once");
  lti::Matrix P = lti::Matrix::Zero(n, n);  // x_new = P x_old
  std::vector<bool> seen(n, false);
  for (int i = 0; i < n; ++i) {
    const int j = order[i];
    RECKON_DEMAND(j >= 0 && j < n && !seen[j], "permute_states: " + std::to_string(j) + " breaks the permutation");
    seen[j] = true;
    P(i, j) = 1.0;
  }
  lti::StateSpace out(P * sys.A() * P.transpose(), P * sys.B(), sys.C() * P.transpose(), sys.D(), sys.delay_s());
  out.name = sys.name;
  out.inputs = sys.inputs;
  out.outputs = sys.outputs;
  out.states.clear();
  for (int i = 0; i < n; ++i) out.states.push_back(sys.states[order[i]]);
  return out;
}

}  // namespace reckon::airframe
