#include "airframe/fmins.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace reckon::airframe {

namespace {
using Point = std::vector<double>;

Point combine(double a, const Point& p, double b, const Point& q) {
  Point r(p.size());
  for (size_t k = 0; k < p.size(); ++k) r[k] = a * p[k] + b * q[k];
  return r;
}
}  // namespace

FminsResult fmins(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& x0,
                  double tol_x, double tol_f, int max_evaluations) {
  const size_t n = x0.size();
  const int max_eval = max_evaluations > 0 ? max_evaluations : static_cast<int>(200 * n);
  std::vector<Point> v{x0};
  std::vector<double> fv{f(x0)};
  for (size_t j = 0; j < n; ++j) {
    Point y = x0;
    y[j] = y[j] != 0.0 ? 1.05 * y[j] : 0.00025;  // usual_delta, zero_term_delta
    fv.push_back(f(y));
    v.push_back(std::move(y));
  }
  int count = static_cast<int>(n + 1);
  auto sort_simplex = [&] {
    std::vector<size_t> idx(n + 1);
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return fv[a] < fv[b]; });
    std::vector<Point> v2;
    std::vector<double> f2;
    for (size_t i : idx) {
      v2.push_back(v[i]);
      f2.push_back(fv[i]);
    }
    v = std::move(v2);
    fv = std::move(f2);
  };
  sort_simplex();

  while (count < max_eval) {
    double dx = 0.0, df = 0.0;
    for (size_t i = 1; i <= n; ++i) {
      for (size_t k = 0; k < n; ++k) dx = std::max(dx, std::abs(v[i][k] - v[0][k]));
      df = std::max(df, std::abs(fv[0] - fv[i]));
    }
    if (dx <= tol_x && df <= tol_f) break;

    Point centroid(n, 0.0);  // of the n best vertices
    for (size_t i = 0; i < n; ++i)
      for (size_t k = 0; k < n; ++k) centroid[k] += v[i][k] / static_cast<double>(n);

    Point vr = combine(2.0, centroid, -1.0, v[n]);  // reflect, alpha = 1
    const double fr = f(vr);
    ++count;
    Point vk = vr;
    double fk = fr;
    if (fr < fv[n - 1]) {
      if (fr < fv[0]) {
        Point ve = combine(2.0, vr, -1.0, centroid);  // expand, gamma = 2
        const double fe = f(ve);
        ++count;
        if (fe < fv[0]) {
          vk = ve;
          fk = fe;
        }
      }
    } else {
      Point vt = v[n];
      double ft = fv[n];
      if (fr < ft) {
        vt = vr;
        ft = fr;
      }
      Point vc = combine(0.5, vt, 0.5, centroid);  // contract, beta = 1/2
      const double fc = f(vc);
      ++count;
      if (fc < fv[n - 1]) {
        vk = vc;
        fk = fc;
      } else {  // shrink towards the best vertex
        for (size_t j = 1; j < n; ++j) {
          v[j] = combine(0.5, v[0], 0.5, v[j]);
          fv[j] = f(v[j]);
        }
        count += static_cast<int>(n) - 1;
        vk = combine(0.5, v[0], 0.5, v[n]);
        fk = f(vk);
        ++count;
      }
    }
    v[n] = vk;
    fv[n] = fk;
    sort_simplex();
  }
  return {v[0], fv[0], count};
}

}  // namespace reckon::airframe
