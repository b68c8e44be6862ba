#pragma once
// Continuous-time state space x' = Ax + Bu, y = Cx + Du, with an optional
// pure output delay (thesis eq. 4.1-4.2). Inputs, outputs and states carry a
// name and a unit so that files and the command line can say what they are.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace reckon::lti {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

struct Signal {
  std::string name;  // e.g. "theta"
  std::string unit;  // e.g. "rad", "deg", "rad/s"
};

class StateSpace {
 public:
  StateSpace() = default;
  // Throws InputError if the shapes disagree, an entry is NaN/Inf or the
  // delay is negative or not finite.
  StateSpace(Matrix A, Matrix B, Matrix C, Matrix D, double delay_s = 0.0);

  const Matrix& A() const { return A_; }
  const Matrix& B() const { return B_; }
  const Matrix& C() const { return C_; }
  const Matrix& D() const { return D_; }
  // Pure transport delay between input and output, seconds.
  double delay_s() const { return delay_s_; }
  void set_delay_s(double delay_s);

  int n_states() const { return static_cast<int>(A_.rows()); }
  int n_inputs() const { return static_cast<int>(B_.cols()); }
  int n_outputs() const { return static_cast<int>(C_.rows()); }

  // Names default to u1.., y1.., x1.. with no unit.
  std::vector<Signal> inputs;
  std::vector<Signal> outputs;
  std::vector<Signal> states;
  std::string name;

  // The same system restricted to one input and one output.
  StateSpace siso(int output, int input) const;

 private:
  Matrix A_, B_, C_, D_;
  double delay_s_ = 0.0;
};

// Throws InputError naming `field` if m has a NaN or Inf.
void require_finite(const Matrix& m, const std::string& field);

}  // namespace reckon::lti
