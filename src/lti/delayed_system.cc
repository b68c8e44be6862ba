#include "lti/delayed_system.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "lti/analysis.h"
#include "lti/connect.h"
#include "lti/minimal_realisation.h"
#include "lti/pade.h"
#include "lti/transfer_function.h"

namespace reckon::lti {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kMaxStepRad = 20.0 * kPi / 180.0;

void require_siso(const StateSpace& s) {
  if (s.n_inputs() != 1 || s.n_outputs() != 1)
    throw InputError("DelayedSystem", std::to_string(s.n_outputs()) + "x" + std::to_string(s.n_inputs()), "every path must be SISO");
}

void require_delay(double d) {
  if (!std::isfinite(d) || d < 0) throw InputError("delay_s", format_number(d), "must be finite and >= 0");
}
}  // namespace

DelayedSystem::DelayedSystem(const StateSpace& sys, double extra_delay_s) : DelayedSystem(std::vector<DelayedTerm>{{sys, extra_delay_s}}) {}

DelayedSystem::DelayedSystem(std::vector<DelayedTerm> terms) : terms_(std::move(terms)) {
  if (terms_.empty()) throw InputError("DelayedSystem", "no terms", "needs at least one path");
  for (const auto& t : terms_) {
    require_siso(t.sys);
    require_delay(t.delay_s);
  }
}

DelayedSystem DelayedSystem::with_extra_delay(double extra_delay_s) const {
  require_delay(extra_delay_s);
  DelayedSystem out = *this;
  for (auto& t : out.terms_) t.delay_s += extra_delay_s;
  return out;
}

DelayedSystem DelayedSystem::after(const StateSpace& first) const {
  require_siso(first);
  if (first.delay_s() != 0.0) throw InputError("first.delay_s", format_number(first.delay_s()), "the block in front must be delay-free");
  DelayedSystem out = *this;
  for (auto& t : out.terms_) t.sys = series(first, t.sys);
  return out;
}

std::complex<double> DelayedSystem::response(double w) const {
  std::complex<double> g = 0.0;
  for (const auto& t : terms_) g += freq_response(t.sys, w, t.delay_s);
  return g;
}

Bode DelayedSystem::bode(const std::vector<double>& w) const {
  if (terms_.size() == 1) return lti::bode(terms_[0].sys, w, terms_[0].delay_s);
  if (w.empty()) throw InputError("w_rad_s", "[]", "need at least one frequency");
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (!std::isfinite(w[k]) || w[k] <= 0) throw InputError("w_rad_s[" + std::to_string(k) + "]", format_number(w[k]), "must be finite and > 0");
    if (k > 0 && w[k] <= w[k - 1]) throw InputError("w_rad_s[" + std::to_string(k) + "]", format_number(w[k]), "frequencies must be increasing");
  }
  // Start well below every pole and zero, where the principal value is the
  // low-frequency asymptote's phase, and track the argument upwards,
  // halving any step that turns the phase by more than 20 degrees.
  double smallest = w.front();
  for (const auto& t : terms_) {
    const Eigen::VectorXcd p = poles(t.sys), z = zeros(t.sys);
    for (Eigen::Index i = 0; i < p.size(); ++i)
      if (std::abs(p(i)) > 1e-9) smallest = std::min(smallest, std::abs(p(i)));
    for (Eigen::Index i = 0; i < z.size(); ++i)
      if (std::abs(z(i)) > 1e-9) smallest = std::min(smallest, std::abs(z(i)));
    if (t.sys.delay_s() + t.delay_s > 0) smallest = std::min(smallest, 1.0 / (t.sys.delay_s() + t.delay_s));
  }
  double w_prev = std::min(w.front(), 1e-3 * smallest);
  std::complex<double> g_prev = response(w_prev);
  double phase = std::arg(g_prev);

  // Phase turned between (wa, ga) and wb, refined recursively; at most
  // kMaxEvaluations responses in all (a depth-60 recursion alone could ask
  // for 2^60), and a response that is not finite ends the tracking.
  constexpr long kMaxEvaluations = 1000000;
  long evaluations = 0;
  auto turn = [&](auto&& self, double wa, std::complex<double> ga, double wb, std::complex<double> gb, int depth) -> double {
    const double d = std::arg(gb / ga);
    if (!std::isfinite(d))
      throw NumericalError("DelayedSystem::bode: the response near " + format_number(wb) + " rad/s is not finite or zero");
    if (std::abs(d) <= kMaxStepRad || depth > 60) return d;
    if (++evaluations > kMaxEvaluations)
      throw NumericalError("DelayedSystem::bode: phase tracking did not converge below " + format_number(wb) + " rad/s in " +
                           std::to_string(kMaxEvaluations) + " evaluations");
    const double wm = std::sqrt(wa * wb);
    const std::complex<double> gm = response(wm);
    return self(self, wa, ga, wm, gm, depth + 1) + self(self, wm, gm, wb, gb, depth + 1);
  };

  Bode out;
  out.w_rad_s = w;
  for (double wk : w) {
    // Coarse log steps (at most a factor 1.25) before refinement.
    while (w_prev < wk) {
      const double w_next = std::min(wk, w_prev * 1.25);
      const std::complex<double> g_next = response(w_next);
      phase += turn(turn, w_prev, g_prev, w_next, g_next, 0);
      w_prev = w_next;
      g_prev = g_next;
    }
    out.mag_db.push_back(20.0 * std::log10(std::abs(g_prev)));
    out.phase_deg.push_back(phase * 180.0 / kPi);
  }
  return out;
}

bool DelayedSystem::is_stable(bool allow_integrator) const {
  for (const auto& t : terms_) {
    const Eigen::VectorXcd p = poles(t.sys);
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      if (allow_integrator && std::abs(p(i)) < 1e-9) continue;
      if (p(i).real() >= 0) return false;
    }
  }
  return true;
}

int DelayedSystem::integrators() const {
  // Of the whole sum, not of one path: paths that share poles (a Kalman
  // predictor's filter modes beside the plant) may each hold integrators
  // the sum does not have, or the first path none of the sum's. A delay
  // does not change the order of the pole at the origin (e^{-tau s} -> 1),
  // and an order-2 Pade approximant matches e^{-tau s} to s^4, so the
  // minimal realisation of the Pade sum (the OCM's tolerance, hq/ocm.cc)
  // holds the sum's free integrators and no hidden ones.
  const StateSpace sys = terms_.size() == 1 ? terms_.front().sys : minimal_realisation(pade_state_space(2), 1e-8);
  const Eigen::VectorXcd p = poles(sys);
  const double scale = std::max(1.0, sys.A().cwiseAbs().maxCoeff());
  int n = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (std::abs(p(i)) < 1e-9 * scale) ++n;
  return n;
}

StateSpace DelayedSystem::pade_state_space(int pade_order) const {
  std::optional<StateSpace> sum;
  for (const auto& t : terms_) {
    StateSpace rational = t.sys;
    const double tau = rational.delay_s() + t.delay_s;
    rational.set_delay_s(0.0);
    const StateSpace path = tau > 0 ? series(to_state_space(pade(tau, pade_order)), rational) : rational;
    sum = sum ? parallel(*sum, path) : path;
  }
  return *sum;
}

}  // namespace reckon::lti
