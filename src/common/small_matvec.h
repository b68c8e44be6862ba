#pragma once
// Small dense kernels for the step loops (sim's plant, pilot and turbulence,
// compensate's observer): y = A x for column-major n x n A with n up to 8
// written out at compile time, and the dispatch from a run-time n to those
// sizes. By hand because Eigen's dynamic-size GEMV costs more than the
// arithmetic at n = 3..8, and its fixed-size products sum in a tree order,
// not the column order these keep (docs/performance.md).
#include <cstddef>
#include <type_traits>
#include <utility>

namespace reckon {

// y = A x for a small column-major N x N A with N known at compile time.
// Each y[i] is a sum over j in ascending order, as in the run-time-n loop of
// small_matvec_any below, so both give identical results. The pack expansion
// writes every term out with a scalar accumulator: GCC 12 at -O2 does not
// unroll an indexed accumulator array and keeps it in memory, one store-to-
// load round trip per multiply-add (measured, docs/performance.md).
namespace detail {
template <int N, int I, std::size_t... J>
[[gnu::always_inline]] inline double row_times(const double* A, const double* x, std::index_sequence<J...>) {
  double s = 0.0;
  ((s += A[static_cast<int>(J) * N + I] * x[J]), ...);
  return s;
}
template <int N, std::size_t... I>
[[gnu::always_inline]] inline void matvec_rows(const double* A, const double* x, double* y, std::index_sequence<I...>) {
  const double r[N] = {row_times<N, static_cast<int>(I)>(A, x, std::make_index_sequence<N>{})...};
  ((y[I] = r[I]), ...);  // after all rows are formed: y may alias x
}
}  // namespace detail

template <int N>
[[gnu::always_inline]] inline void small_matvec_fixed(const double* A, const double* x, double* y) {
  detail::matvec_rows<N>(A, x, y, std::make_index_sequence<N>{});
}

// Calls f(std::integral_constant<int, N>{}) with N = n for n = 1..8 and
// N = 0 (meaning: use the run-time n) otherwise, so a step kernel written
// once is compiled with fixed-size local arrays for the common sizes.
template <class F>
[[gnu::always_inline]] inline void with_state_count(int n, F&& f) {
  switch (n) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    case 6: return f(std::integral_constant<int, 6>{});
    case 7: return f(std::integral_constant<int, 7>{});
    case 8: return f(std::integral_constant<int, 8>{});
    default: return f(std::integral_constant<int, 0>{});
  }
}

// f(i) for i = 0..n-1: written out for N > 0 (n == N), a loop for N = 0.
// GCC 12 at -O2 leaves even a 3-iteration constant loop rolled.
template <int N, class F>
[[gnu::always_inline]] inline void for_each_state(int n, F&& f) {
  if constexpr (N > 0) {
    [&]<std::size_t... I>(std::index_sequence<I...>) { (f(static_cast<int>(I)), ...); }(std::make_index_sequence<N>{});
  } else {
    for (int i = 0; i < n; ++i) f(i);
  }
}

// y = A x for a column-major n x n A of any size (y must not alias x).
inline void small_matvec_any(const double* A, int n, const double* x, double* y) {
  for (int i = 0; i < n; ++i) y[i] = 0.0;
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    const double* col = A + j * n;
    for (int i = 0; i < n; ++i) y[i] += col[i] * xj;
  }
}

// y = A x inside a with_state_count() kernel: the written-out product for
// N > 0 (n == N), the loop for N = 0. y must not alias x.
template <int N>
[[gnu::always_inline]] inline void small_matvec_sized(const double* A, int n, const double* x, double* y) {
  if constexpr (N > 0)
    small_matvec_fixed<N>(A, x, y);
  else
    small_matvec_any(A, n, x, y);
}

// y = A x for a small column-major n x n A (explicit loops: Eigen's dynamic
// GEMV path costs more than the arithmetic at n = 3). The common sizes go
// to the unrolled kernels (plant, pilot, turbulence filter are 2..8 states).
[[gnu::always_inline]] inline void small_matvec(const double* A, int n, const double* x, double* y) {
  with_state_count(n, [&](auto size) { small_matvec_sized<decltype(size)::value>(A, n, x, y); });
}

}  // namespace reckon
