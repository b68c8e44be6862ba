#include "lti/connect.h"

#include "common/error.h"

namespace reckon::lti {

namespace {
Matrix blkdiag(const Matrix& a, const Matrix& b) {
  Matrix m = Matrix::Zero(a.rows() + b.rows(), a.cols() + b.cols());
  m.topLeftCorner(a.rows(), a.cols()) = a;
  m.bottomRightCorner(b.rows(), b.cols()) = b;
  return m;
}

void require_no_delay(const StateSpace& s, const char* what) {
  if (s.delay_s() != 0.0)
    throw InputError(std::string(what) + ".delay_s", format_number(s.delay_s()),
                     "a delayed block cannot be connected in parallel or feedback; replace the delay by pade() first");
}

std::vector<Signal> concat(const std::vector<Signal>& a, const std::vector<Signal>& b) {
  std::vector<Signal> out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}
}  // namespace

StateSpace series(const StateSpace& first, const StateSpace& second) {
  if (first.n_outputs() != second.n_inputs())
    throw InputError("series", std::to_string(first.n_outputs()) + " outputs into " + std::to_string(second.n_inputs()) + " inputs",
                     "the first block's outputs must match the second block's inputs");
  const auto n1 = first.n_states(), n2 = second.n_states();
  Matrix A = Matrix::Zero(n1 + n2, n1 + n2);
  A.topLeftCorner(n1, n1) = first.A();
  A.bottomLeftCorner(n2, n1) = second.B() * first.C();
  A.bottomRightCorner(n2, n2) = second.A();
  Matrix B(n1 + n2, first.n_inputs());
  B << first.B(), second.B() * first.D();
  Matrix C(second.n_outputs(), n1 + n2);
  C << second.D() * first.C(), second.C();
  StateSpace s(A, B, C, second.D() * first.D(), first.delay_s() + second.delay_s());
  s.inputs = first.inputs;
  s.outputs = second.outputs;
  s.states = concat(first.states, second.states);
  return s;
}

StateSpace parallel(const StateSpace& a, const StateSpace& b) {
  if (a.n_inputs() != b.n_inputs() || a.n_outputs() != b.n_outputs())
    throw InputError("parallel", "shapes differ", "both blocks need the same inputs and outputs");
  if (a.delay_s() != b.delay_s()) {
    require_no_delay(a, "a");
    require_no_delay(b, "b");
  }
  Matrix B(a.n_states() + b.n_states(), a.n_inputs());
  B << a.B(), b.B();
  Matrix C(a.n_outputs(), a.n_states() + b.n_states());
  C << a.C(), b.C();
  StateSpace s(blkdiag(a.A(), b.A()), B, C, a.D() + b.D(), a.delay_s());
  s.inputs = a.inputs;
  s.outputs = a.outputs;
  s.states = concat(a.states, b.states);
  return s;
}

StateSpace feedback(const StateSpace& g, const StateSpace& h, int sign) {
  if (sign != 1 && sign != -1) throw InputError("sign", std::to_string(sign), "must be +1 or -1");
  if (g.n_outputs() != h.n_inputs() || h.n_outputs() != g.n_inputs())
    throw InputError("feedback", "shapes differ", "the feedback block must map the forward outputs back to its inputs");
  require_no_delay(g, "forward");
  require_no_delay(h, "back");
  const double s = sign;
  const auto n1 = g.n_states(), n2 = h.n_states(), m = g.n_inputs();
  // u_g = r + s y_h, y_h = C2 x2 + D2 y_g, y_g = C1 x1 + D1 u_g
  // => (I - s D2 D1) u_g = r + s D2 C1 x1 + s C2 x2.
  const Matrix I_minus = Matrix::Identity(m, m) - s * h.D() * g.D();
  Eigen::FullPivLU<Matrix> lu(I_minus);
  if (!lu.isInvertible()) throw NumericalError("feedback: algebraic loop, I - sign*D_back*D_forward is singular");
  const Matrix E = lu.inverse();
  Matrix Ku(m, n1 + n2);  // u_g = Ku x + E r
  Ku << s * E * h.D() * g.C(), s * E * h.C();
  Matrix Cy(g.n_outputs(), n1 + n2);  // y_g = Cy x + Dy r
  Cy << g.C(), Matrix::Zero(g.n_outputs(), n2);
  Cy += g.D() * Ku;
  const Matrix Dy = g.D() * E;
  Matrix A = Matrix::Zero(n1 + n2, n1 + n2);
  A.topLeftCorner(n1, n1) = g.A();
  A.bottomRightCorner(n2, n2) = h.A();
  A.topRows(n1) += g.B() * Ku;
  A.bottomRows(n2) += h.B() * Cy;
  Matrix B(n1 + n2, m);
  B << g.B() * E, h.B() * Dy;
  StateSpace cl(A, B, Cy, Dy, 0.0);
  cl.inputs = g.inputs;
  cl.outputs = g.outputs;
  cl.states = concat(g.states, h.states);
  return cl;
}

StateSpace gain(const Matrix& K) {
  return StateSpace(Matrix::Zero(0, 0), Matrix::Zero(0, K.cols()), Matrix::Zero(K.rows(), 0), K, 0.0);
}

}  // namespace reckon::lti
