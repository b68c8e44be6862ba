#pragma once
// The largest value of f over the indices first..last of a fine grid at a
// fraction of the evaluations: every `stride`-th index is evaluated, then
// every index around each coarse local maximum. For a function that varies
// little over `stride` grid steps (a closed-loop magnitude on a log grid of
// hundreds of points per decade) this is the full scan's answer: the same
// index (the first where the maximum occurs) and the same value.
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace reckon::hq {

template <class F>
std::pair<std::size_t, double> grid_maximum(std::size_t first, std::size_t last, std::size_t stride, const F& f) {
  thread_local std::vector<std::size_t> idx;
  thread_local std::vector<double> val;
  idx.clear();
  val.clear();
  for (std::size_t i = first; i <= last; i += stride) idx.push_back(i);
  if (idx.back() != last) idx.push_back(last);
  for (std::size_t i : idx) val.push_back(f(i));
  std::size_t best = first;
  double best_v = -std::numeric_limits<double>::infinity();
  const std::size_t n = idx.size();
  for (std::size_t k = 0; k < n; ++k) {
    const bool peak = (k == 0 || val[k] >= val[k - 1]) && (k + 1 == n || val[k] >= val[k + 1]);
    if (!peak) continue;
    const std::size_t lo = k == 0 ? idx[0] : idx[k - 1] + 1;
    const std::size_t hi = k + 1 == n ? idx[k] : idx[k + 1] - 1;
    for (std::size_t i = lo; i <= hi; ++i) {
      const double v = i == idx[k] ? val[k] : f(i);
      if (v > best_v || (v == best_v && i < best)) {
        best_v = v;
        best = i;
      }
    }
  }
  return {best, best_v};
}

}  // namespace reckon::hq
