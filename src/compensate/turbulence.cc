#include "compensate/turbulence.h"


namespace reckon::compensate {

AugmentedModel augment_with_turbulence(const lti::StateSpace& m, const lti::Matrix& Bg, const lti::StateSpace& f) {
  const auto n = m.n_states(), nz = f.n_states();
  lti::Matrix A = lti::Matrix::Zero(n + nz, n + nz);
  A.topLeftCorner(n, n) = m.A();
  A.topRightCorner(n, nz) = Bg * f.C();
  A.bottomRightCorner(nz, nz) = f.A();
  lti::Matrix B = lti::Matrix::Zero(n + nz, 1);
  B.topRows(n) = m.B();
  lti::Matrix C = lti::Matrix::Zero(m.n_outputs(), n + nz);
  C.leftCols(n) = m.C();
  AugmentedModel out{lti::StateSpace(A, B, C, m.D(), m.delay_s()), lti::Matrix::Zero(n + nz, 2)};
  out.G.block(n, 0, nz, 1) = f.B();
  out.G.block(0, 1, n, 1) = m.B();
  out.sys.states = m.states;
  for (const auto& s : f.states) out.sys.states.push_back(s);
  out.sys.inputs = m.inputs;
  out.sys.outputs = m.outputs;
  out.sys.name = m.name + " + turbulence";
  return out;
}

}  // namespace reckon::compensate
