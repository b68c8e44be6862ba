#include "lti/minimal_realisation.h"

#include <algorithm>
#include <string>
#include <vector>

#include "common/error.h"
#include "lti/slicot.h"

namespace reckon::lti {

StateSpace minimal_realisation(const StateSpace& sys, double tol, bool scale) {
  const int n = sys.n_states(), m = sys.n_inputs(), p = sys.n_outputs();
  if (!(tol >= 0)) throw InputError("tol", std::to_string(tol), "must be >= 0");
  if (n == 0) return sys;
  const int mp = std::max({1, m, p});
  const int lda = n, ldb = n, ldc = mp;
  // TB01PD works in place on A (n x n), B (n x max(m, p)), C (max(1, m, p) x n).
  Matrix a = sys.A();
  Matrix b = Matrix::Zero(n, mp);
  b.leftCols(m) = sys.B();
  Matrix c = Matrix::Zero(mp, n);
  c.topRows(p) = sys.C();
  const int ldwork = std::max(1, n + std::max({n, 3 * m, 3 * p}));
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> iwork(static_cast<std::size_t>(n + mp));
  int nr = 0, info = 0;
  const char job = 'M', equil = scale ? 'S' : 'N';
  tb01pd_(&job, &equil, &n, &m, &p, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, &nr, &tol, iwork.data(),
          dwork.data(), &ldwork, &info, 1, 1);
  if (info != 0) throw NumericalError("minimal_realisation: SLICOT TB01PD info = " + std::to_string(info));
  StateSpace out(a.topLeftCorner(nr, nr), b.topLeftCorner(nr, m), c.topLeftCorner(p, nr), sys.D(), sys.delay_s());
  out.inputs = sys.inputs;
  out.outputs = sys.outputs;
  out.name = sys.name;
  return out;
}

}  // namespace reckon::lti
