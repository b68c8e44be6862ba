#include "lti/state_space.h"

#include <cmath>

#include "common/error.h"

namespace reckon::lti {

void require_finite(const Matrix& m, const std::string& field) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j)))
        throw InputError(field + "[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                         format_number(m(i, j)), "must be a finite number");
}

namespace {
std::string shape(const Matrix& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

std::vector<Signal> default_names(const char* prefix, int n) {
  std::vector<Signal> out;
  for (int i = 0; i < n; ++i) out.push_back({prefix + std::to_string(i + 1), ""});
  return out;
}
}  // namespace

StateSpace::StateSpace(Matrix A, Matrix B, Matrix C, Matrix D, double delay_s)
    : A_(std::move(A)), B_(std::move(B)), C_(std::move(C)), D_(std::move(D)) {
  const auto n = A_.rows();
  if (A_.cols() != n) throw InputError("A", shape(A_), "must be square");
  // An empty B or C with the right other dimension is allowed (no inputs/outputs).
  if (B_.rows() != n) throw InputError("B", shape(B_), "must have as many rows as A (" + std::to_string(n) + ")");
  if (C_.cols() != n) throw InputError("C", shape(C_), "must have as many columns as A (" + std::to_string(n) + ")");
  if (D_.size() == 0 && (C_.rows() > 0 && B_.cols() > 0)) D_ = Matrix::Zero(C_.rows(), B_.cols());
  if (D_.rows() != C_.rows() || D_.cols() != B_.cols())
    throw InputError("D", shape(D_),
                     "must be " + std::to_string(C_.rows()) + "x" + std::to_string(B_.cols()) + " (rows of C x columns of B)");
  require_finite(A_, "A");
  require_finite(B_, "B");
  require_finite(C_, "C");
  require_finite(D_, "D");
  set_delay_s(delay_s);
  inputs = default_names("u", n_inputs());
  outputs = default_names("y", n_outputs());
  states = default_names("x", n_states());
}

void StateSpace::set_delay_s(double delay_s) {
  if (!std::isfinite(delay_s) || delay_s < 0) throw InputError("delay_s", format_number(delay_s), "must be finite and >= 0");
  delay_s_ = delay_s;
}

StateSpace StateSpace::siso(int output, int input) const {
  if (output < 0 || output >= n_outputs()) throw InputError("output", std::to_string(output), "no such output");
  if (input < 0 || input >= n_inputs()) throw InputError("input", std::to_string(input), "no such input");
  StateSpace s(A_, B_.col(input), C_.row(output), D_.block(output, input, 1, 1), delay_s_);
  s.states = states;
  s.inputs = {inputs[input]};
  s.outputs = {outputs[output]};
  s.name = name;
  return s;
}

}  // namespace reckon::lti
