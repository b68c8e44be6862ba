#include "lti/system_balancing.h"

#include <algorithm>
#include <string>

#include "common/error.h"
#include "lti/slicot.h"

namespace reckon::lti {

Vector balance_system(Matrix& A, Matrix& B, Matrix& C) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols()), p = static_cast<int>(C.rows());
  RECKON_DEMAND(A.cols() == A.rows() && B.rows() == A.rows() && C.cols() == A.rows(),
                "balance_system: A n x n, B n x m, C p x n");
  Vector scale = Vector::Ones(n);
  if (n == 0) return scale;
  require_finite(A, "A");
  require_finite(B, "B");
  require_finite(C, "C");
  const int lda = n, ldb = std::max(1, n), ldc = std::max(1, p);
  double maxred = 0.0;  // SLICOT's default bound on the norm reduction (10)
  int info = 0;
  const char job = 'A';
  tb01id_(&job, &n, &m, &p, &maxred, A.data(), &lda, B.data(), &ldb, C.data(), &ldc, scale.data(), &info, 1);
  if (info != 0) throw NumericalError("balance_system: SLICOT TB01ID info = " + std::to_string(info));
  return scale;
}

}  // namespace reckon::lti
