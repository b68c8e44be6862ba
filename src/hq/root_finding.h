#pragma once
// Brent's root finding and golden-section extremum search on a bracket.
#include <functional>

namespace reckon::hq {

// Root of f in [a, b] with f(a), f(b) of opposite signs (NumericalError
// otherwise); absolute tolerance x_tol.
double brent_root(const std::function<double(double)>& f, double a, double b, double x_tol);

// Maximum of a unimodal f on [a, b] (golden section), to x_tol; returns x.
double golden_maximum(const std::function<double(double)>& f, double a, double b, double x_tol);

}  // namespace reckon::hq
