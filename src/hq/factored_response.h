#pragma once
// A delayed system's frequency response factored once per model, so that a
// criterion's walk up the frequency axis costs arithmetic, not a dense
// complex LU with heap allocation per point. Each path's rational part is
// reduced to upper Hessenberg form A = Q H Q^T (Eigen's Householder
// reduction); then
//   G(jw) = sum_i [c_i^T (jw I - H_i)^{-1} b_i + d_i] e^{-jw tau_i},
// with b_i = Q_i^T B_i and c_i^T = C_i Q_i, and (jw I - H_i) x = b_i is
// solved by Gaussian elimination with adjacent-row pivoting in O(n^2), or,
// where its round-off bound allows, each rational part is its partial-
// fraction sum (PartialFractions, O(n)). The delays enter analytically, so
// the same factorisation serves every delay of a sweep (with_extra_delay).
#include <complex>
#include <vector>

#include "lti/delayed_system.h"

namespace reckon::hq {

// c (jw I - A)^{-1} [b_1 .. b_k] for one row c and several columns b_i as
// partial-fraction sums in balanced coordinates (lti::balance_system),
// sum_j r_ij / (jw - lambda_j) with r_ij = (c v_j)(v^j b_i): O(n k) per
// frequency instead of an O(n^2) elimination. The sum's round-off is bounded
// per frequency by
// n eps sum_j kappa_j (|c| |b_i| + |A| |r_ij| / |jw - lambda_j|) / |jw - lambda_j|
// (kappa_j the eigenvalue's condition number: the residue's and the
// eigenvalue's errors); where that exceeds kTolerance of the response
// (terms that cancel: close modes, or far above the spectrum at a relative
// degree above one) the call declines and the caller eliminates instead. A
// matrix with no well-conditioned eigenvector basis (cond(V) >
// kMaxCondition, a Jordan block) gives an empty form that always declines.
// Measured against a dense complex solve on the OCM's matrices of 40
// generated models (188 000 evaluations), the bound was at least twice the
// actual error and typically 240 times it.
class PartialFractions {
 public:
  PartialFractions() = default;
  PartialFractions(const lti::Matrix& A, const lti::Matrix& B, const lti::Matrix& c);
  bool empty() const { return lambda_.empty(); }
  void clear() { lambda_.clear(); }
  // out[i] = c (jw I - A)^{-1} b_i for every column, or false (out then
  // unspecified) where the bound is above kTolerance for any of them.
  bool operator()(double w_rad_s, std::complex<double>* out) const;
  // A last guard against a decomposition the bound does not describe: at
  // each mode's own frequency and one above them all, the form must agree
  // with eliminate(w, out) (the caller's elimination of the same columns)
  // within kTolerance, or it is cleared.
  template <class Eliminate>
  void keep_if_agrees(const Eliminate& eliminate);

  static constexpr double kTolerance = 1e-10;
  static constexpr double kMaxCondition = 1e6;

 private:
  int n_ = 0, k_ = 0;
  std::vector<std::complex<double>> lambda_;   // eigenvalues, empty when not used
  std::vector<std::complex<double>> residue_;  // n x k, row-major: r_ij at [j * k + i]
  // Round-off scales of r_ij / (jw - lambda_j): the residue's, kappa_j |c| |b_i|,
  // and the eigenvalue's, kappa_j |A| |r_ij| (per |jw - lambda_j|).
  std::vector<double> residue_abs_, residue_eig_;
  double round_off_ = 0.0;  // n eps
  std::vector<double> check_frequencies() const;
};

template <class Eliminate>
void PartialFractions::keep_if_agrees(const Eliminate& eliminate) {
  std::vector<std::complex<double>> modal(static_cast<std::size_t>(k_)), eliminated(static_cast<std::size_t>(k_));
  for (double w : check_frequencies()) {
    if (!(*this)(w, modal.data())) continue;
    eliminate(w, eliminated.data());
    for (std::size_t i = 0; i < modal.size(); ++i)
      if (std::abs(modal[i] - eliminated[i]) > kTolerance * std::abs(eliminated[i])) {
        clear();
        return;
      }
  }
}

class FactoredResponse {
 public:
  // How each path's rational part is evaluated: always by elimination
  // (about 1e-15 relative), or by partial fractions where their bound
  // allows (within PartialFractions::kTolerance, 1e-10). A criterion whose
  // results are roots of the response (Bandwidth's crossings) takes the
  // second; one that reports where a maximum lies (Neal-Smith's resonance
  // frequency, whose location moves as the square root of the values'
  // error: in reproduce hq it moved by up to 1.7e-8) keeps the first.
  enum class Evaluation { elimination, partial_fractions };
  FactoredResponse() = default;
  explicit FactoredResponse(const lti::DelayedSystem& sys, Evaluation evaluation = Evaluation::elimination);

  // G(jw) with every path's delay; w > 0.
  std::complex<double> operator()(double w_rad_s) const;
  // An upper bound on |G(jw')| for every w' >= w (infinity below the
  // bound's range): per path |d| + |c| |b| / (w - |H|_F), since
  // |(jw I - H)^{-1}| <= 1 / (w - |H|_2) and |H|_2 <= |H|_F. It decreases
  // with w, so a loop whose bound is small has no winding left above w.
  double tail_bound(double w_rad_s) const;
  // A lower bound on |G(jw')| for every w' >= w (0 when none is known):
  // the largest feedthrough less every other path's and every rational
  // part's tail.
  double tail_lower_bound(double w_rad_s) const;
  // The same factorisation with every path delayed by a further extra_delay_s.
  FactoredResponse with_extra_delay(double extra_delay_s) const;

 private:
  struct Path {
    int n = 0;
    std::vector<double> H;  // n x n upper Hessenberg, row-major
    std::vector<double> b, c;
    double d = 0.0;
    double delay_s = 0.0;
    double h_norm = 0.0, cb_norm = 0.0;  // |H|_F, |c| |b|
    PartialFractions fractions;          // used where its bound allows
  };
  // c (jw I - H)^{-1} b + d: the partial fractions where their bound
  // allows, else eliminate().
  static std::complex<double> rational(const Path& p, double w);
  // The elimination in Hessenberg form (adjacent-row pivoting).
  static std::complex<double> eliminate(const Path& p, double w);
  std::vector<Path> paths_;
};

// c (jw I - A)^{-1} [b_1 .. b_k] for one row c and several columns b_i (the
// OCM's pilot has three responses through one matrix and two through
// another): the partial fractions where their bound allows, else one
// Hessenberg factorisation and one elimination per frequency for all k.
// Values equal a dense solve's within PartialFractions::kTolerance.
class FactoredColumns {
 public:
  FactoredColumns(const lti::Matrix& A, const lti::Matrix& B, const lti::Matrix& c);
  int columns() const { return k_; }
  // out[i] = c (jw I - A)^{-1} b_i, i < columns().
  void operator()(double w_rad_s, std::complex<double>* out) const;
  // Whether the partial-fraction form is in use (cond(V) small enough).
  bool modal() const { return !fractions_.empty(); }

 private:
  // The elimination in Hessenberg form, used where the modal sum is not.
  void hessenberg(double w_rad_s, std::complex<double>* out) const;
  int n_ = 0, k_ = 0;
  std::vector<double> H_;  // n x n upper Hessenberg, row-major
  std::vector<double> B_;  // n x k, row-major (Q^T B)
  std::vector<double> c_;  // C Q
  PartialFractions fractions_;
};

}  // namespace reckon::hq
