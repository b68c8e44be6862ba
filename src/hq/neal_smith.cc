#include "hq/neal_smith.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <tuple>
#include <vector>

#include "common/error.h"
#include "hq/factored_response.h"
#include "hq/grid_maximum.h"
#include "hq/neal_smith_levels.h"
#include "hq/response_walk.h"
#include "hq/root_finding.h"
#include "lti/pade.h"
#include "lti/transfer_function.h"

namespace reckon::hq {

namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

double db(double x) { return 20.0 * std::log10(x); }

// The pilot-vehicle loop without K_p: L0(jw) = lead/lag * e^{-jw tau} * [(5jw+1)/jw] * P(jw).
struct Loop {
  const lti::DelayedSystem& plant;
  double pilot_delay_s;
  bool integrator;
  double tau1 = 0, tau2 = 0, gain = 1;
  FactoredResponse response;  // the plant's, factored once (factored_response.h)

  cd fixed(double w, cd plant_response) const {
    cd g = plant_response * std::exp(cd(0, -w * pilot_delay_s));
    if (integrator) g *= cd(1, 5 * w) / cd(0, w);
    return g;
  }
  // gain (1 + j w tau1)/(1 + j w tau2), divided out by hand (no __divdc3).
  cd pilot(double w) const {
    const double a = w * tau1, b = w * tau2, d = gain / (1.0 + b * b);
    return {(1.0 + a * b) * d, (a - b) * d};
  }
  cd open(double w, cd plant_response) const { return pilot(w) * fixed(w, plant_response); }
  cd open(double w) const { return open(w, response(w)); }
  // The loop the stability check sees: the pilot with his high-frequency
  // roll-off p/(s + p) (NealSmithOptions::stability_pole_rad_s; 0 = none).
  double stability_pole = 0;
  // An upper bound on |L_rolled_off(jw')| for every w' >= w: the plant's
  // (FactoredResponse::tail_bound) times the sup over [w, inf) of each
  // pilot factor's magnitude (each monotone in w).
  double tail_bound(double w) const {
    double b = response.tail_bound(w) * std::abs(gain);
    const double lead_lag_w = std::sqrt((1.0 + w * w * tau1 * tau1) / (1.0 + w * w * tau2 * tau2));
    if (stability_pole > 0) {
      const double roll_w = stability_pole / std::hypot(stability_pole, w);
      // Lead/lag and roll-off together when tau2 = 0 (their product is then monotone).
      if (tau2 == 0) b *= std::max(lead_lag_w * roll_w, stability_pole * tau1);
      else b *= std::max(lead_lag_w, tau1 / tau2) * roll_w;
    } else {
      b *= tau2 == 0 ? (tau1 == 0 ? 1.0 : std::numeric_limits<double>::infinity()) : std::max(lead_lag_w, tau1 / tau2);
    }
    if (integrator) b *= std::sqrt(1.0 / (w * w) + 25.0);
    return b;
  }
  // A lower bound on the same for every w' >= w (0 when none is known).
  double tail_lower_bound(double w) const {
    double b = response.tail_lower_bound(w) * std::abs(gain);
    if (b == 0) return 0;
    const double lead_lag_w = std::sqrt((1.0 + w * w * tau1 * tau1) / (1.0 + w * w * tau2 * tau2));
    if (stability_pole > 0) {
      if (tau2 != 0) return 0;  // the roll-off takes the loop to zero
      b *= std::min(lead_lag_w * stability_pole / std::hypot(stability_pole, w), stability_pole * tau1);
    } else {
      b *= tau2 == 0 ? lead_lag_w : std::min(lead_lag_w, tau1 / tau2);
    }
    if (integrator) b *= 5.0;  // |(5jw + 1)/jw| > 5
    return b;
  }
  cd open_rolled_off(double w) const {
    const cd l = open(w);
    return stability_pole > 0 ? l * stability_pole / cd(stability_pole, w) : l;
  }
  double closed_db(double w, cd plant_response) const {
    const cd l = open(w, plant_response);
    return db(std::abs(l / (1.0 + l)));
  }
  double closed_db(double w) const { return closed_db(w, response(w)); }
  // |theta/theta_c|^2 from the loop without the pilot, fixed(w, P(jw)): db()
  // is monotone, so grid extrema are found on this and converted once.
  double closed_norm_fixed(double w, cd fixed_response) const {
    const cd l = pilot(w) * fixed_response;
    return std::norm(l) / std::norm(1.0 + l);
  }
};

// Closed-loop stability of 1 + L on the exact-delay loop (Nyquist, no open-loop
// right-half-plane poles; k free integrators in L): the unwrapped change of
// arg(1 + L(jw)) over 0+ < w < inf must be k pi/2.
bool closed_loop_stable(const Loop& loop, int k, double w_lo, double w_bw) {
  auto f = [&loop](double w) { return 1.0 + loop.open_rolled_off(w); };
  const double max_delay = max_path_delay_s(loop.plant) + loop.pilot_delay_s;
  ResponseWalk walk(f, w_lo, std::arg(f(w_lo)) * kDeg, max_delay);
  walk.set_max_steps(4000000);  // memory bounded by forget_between below
  double w_end = std::max(1e3, 100 * w_bw);
  auto stable_for = [k](double change) { return std::abs(k * kPi - 2 * change) < kPi; };
  while (walk.last().w_rad_s < w_end || std::abs(walk.last().g - 1.0) > 0.5) {
    // Where |L(w')| <= B < 1 for every higher w' (loop.tail_bound), 1 + L
    // stays in the right half plane: the rest of the walk can only move
    // its argument to some t in [-asin B, asin B]. When the verdict is the
    // same at both ends of that range it is the full walk's: stop.
    const double bound = loop.tail_bound(walk.last().w_rad_s);
    if (bound < 1) {
      const double t = std::asin(bound);
      const double base = (walk.last().phase_deg - walk.samples().front().phase_deg) / kDeg - std::arg(walk.last().g);
      if (stable_for(base - t) == stable_for(base + t)) return stable_for(base + t);
    }
    // Where |L(w')| > 1 for every higher w' and the delay turns L without
    // end, 1 + L encircles the origin again each 2 pi / tau: the count the
    // walk would reach grows without bound, so the loop is unstable (a
    // neutral delay loop whose high-frequency gain exceeds one).
    if (max_delay > 0 && loop.tail_lower_bound(walk.last().w_rad_s) > 1) return false;
    walk.step();
    if (walk.steps() % 4096 == 0) walk.forget_between();
    if (walk.last().w_rad_s > 1e5) break;
  }
  // 2 pi of the argument per pair of unstable roots.
  return stable_for((walk.last().phase_deg - walk.samples().front().phase_deg) / kDeg);
}

}  // namespace

NealSmithVariant parse_neal_smith_variant(const std::string& text, const std::string& field) {
  if (text == "original") return NealSmithVariant::original;
  if (text == "milstd" || text == "mil-std" || text == "1797a") return NealSmithVariant::milstd;
  throw InputError(field, "'" + text + "'", "unknown Neal-Smith variant; expected original or milstd");
}

double neal_smith_bandwidth_rad_s(Category c) {
  switch (c) {
    case Category::A: return 3.5;
    case Category::B: return 1.5;
    case Category::C: return 2.5;
  }
  return 3.5;
}

std::pair<double, double> neal_smith_lead_lag(double phi_deg, double w) {
  const double t = std::tan(phi_deg / kDeg);
  if (phi_deg >= 0) return {t / w, 0.0};
  const double x = t + std::sqrt(t * t + 1.0);  // larger root of x^2 - 2 tan(phi) x - 1 = 0
  const double tau1 = x / w;
  return {tau1, 1.0 / (tau1 * w * w)};
}

namespace {

// The plant response cached on a log grid 1e-3 wbw .. 30 wbw, wbw itself on it.
struct Grid {
  std::vector<double> w;
  std::vector<cd> p;
  std::vector<cd> fixed;  // Loop::fixed(w, p): the loop without the pilot, which phi does not change
  int i_bw = 0;  // index of wbw
};

Grid response_grid(const Loop& loop, double wbw) {
  Grid grid;
  const double w_lo = 1e-3 * wbw, w_hi = 30 * wbw;
  const int per_decade = 800;
  const int n_below = 3 * per_decade;
  for (int i = 0; i <= n_below; ++i) grid.w.push_back(w_lo * std::pow(10.0, static_cast<double>(i) / per_decade));
  grid.w.back() = wbw;
  grid.i_bw = n_below;
  for (int i = 1; wbw * std::pow(10.0, static_cast<double>(i) / per_decade) <= w_hi; ++i)
    grid.w.push_back(wbw * std::pow(10.0, static_cast<double>(i) / per_decade));
  for (double w : grid.w) grid.p.push_back(loop.response(w));
  for (std::size_t i = 0; i < grid.w.size(); ++i) grid.fixed.push_back(loop.fixed(grid.w[i], grid.p[i]));
  return grid;
}

// The pilot as a function of his compensation phi at wbw: the lead/lag of
// criteria.md 2.3 and the gain K_p that puts the loop on the closed-loop
// -90 deg contour at wbw, |L| = -cos(arg L), on the principal branch
// arg L in (-180, -90). set_pilot() leaves `loop` holding that pilot.
struct PilotSearch {
  Loop& loop;
  const Grid& grid;
  double wbw;
  double w_res_max;  // the resonance is searched up to here

  // The grid's least (sign -1) or largest (sign +1) |theta/theta_c|^2 over
  // indices first..last and the first index where it occurs (grid_maximum.h:
  // every 8th of the 800 points per decade, then the points around each
  // coarse extremum).
  std::pair<std::size_t, double> grid_extremum(std::size_t first, std::size_t last, double sign) const {
    const auto [i, v] = grid_maximum(first, last, 8, [&](std::size_t k) { return sign * closed_norm(k); });
    return {i, sign * v};
  }

  void set_pilot(double phi) const {
    const auto [t1, t2] = neal_smith_lead_lag(phi, wbw);
    loop.tau1 = t1;
    loop.tau2 = t2;
    loop.gain = 1.0;
    const cd l0 = loop.open(wbw, grid.p[static_cast<std::size_t>(grid.i_bw)]);
    loop.gain = -std::cos(std::arg(l0)) / std::abs(l0);
  }

  // The least |theta/theta_c| for w <= wbw, refined by golden section at an
  // interior minimum; its frequency in *w_at when asked.
  double closed_norm(std::size_t i) const { return loop.closed_norm_fixed(grid.w[i], grid.fixed[i]); }

  // With `band` set, the golden-section refinement runs only when the grid's
  // minimum is within *band dB above `against`: refining lowers the minimum
  // by far less than that (the curvature over one 1/800-decade cell), so
  // the sign of droop - against is the refined one's either way. The
  // root scan needs only that sign; Brent then uses the refined droop.
  double droop(double phi, double* w_at = nullptr, const double* band = nullptr, double against = 0.0) const {
    set_pilot(phi);
    const auto [im_, m_abs] = grid_extremum(0, static_cast<std::size_t>(grid.i_bw), -1.0);
    const int im = static_cast<int>(im_);
    double m = 10.0 * std::log10(m_abs);
    const auto km = static_cast<std::size_t>(im);
    const bool refine = !band || (m - against >= 0 && m - against <= *band);
    if (refine && im > 0 && im < grid.i_bw) {
      const double x = golden_maximum([this](double lw) { return -loop.closed_db(std::exp(lw)); }, std::log(grid.w[km - 1]),
                                      std::log(grid.w[km + 1]), 1e-12);
      m = std::min(m, loop.closed_db(std::exp(x)));
      if (w_at) *w_at = std::exp(x);
    } else if (w_at) {
      *w_at = grid.w[km];
    }
    return m;
  }

  // The largest |theta/theta_c| above the droop frequency (so it may be
  // negative, criteria.md 2.3), up to w_res_max: above the pilot's roll-off
  // the pure lead of eq. 2.17 is not a pilot (with a feedthrough loop its
  // gain, and so a spurious peak, grows without bound there).
  double resonance(double phi, double* w_at) const {
    double w_droop = 0;
    droop(phi, &w_droop);
    std::size_t first = 0, last = 0;
    while (first < grid.w.size() && grid.w[first] < w_droop) ++first;
    while (last + 1 < grid.w.size() && grid.w[last + 1] <= w_res_max) ++last;
    std::size_t im = 0;
    double m_abs = -std::numeric_limits<double>::infinity();
    if (first <= last && first < grid.w.size()) std::tie(im, m_abs) = grid_extremum(first, last, 1.0);
    double m = 10.0 * std::log10(m_abs);
    *w_at = grid.w[im];
    if (im > 0 && im + 1 < grid.w.size() && grid.w[im - 1] >= w_droop && grid.w[im + 1] <= w_res_max) {
      const double x = golden_maximum([this](double lw) { return loop.closed_db(std::exp(lw)); }, std::log(grid.w[im - 1]),
                                      std::log(grid.w[im + 1]), 1e-12);
      const double c = loop.closed_db(std::exp(x));
      if (c > m) {
        m = c;
        *w_at = std::exp(x);
      }
    }
    return m;
  }
};

// Admissible phi: |phi| < 90 and arg(L0(wbw)) + phi in (-180, -90) + 360 n,
// theta = arg(L0(wbw)) in degrees (principal).
std::vector<std::pair<double, double>> admissible_compensation(double theta) {
  std::vector<std::pair<double, double>> ranges;
  for (int n = -2; n <= 2; ++n) {
    const double lo = std::max(-89.5, -180.0 - theta + 360.0 * n + 0.05);
    const double hi = std::min(89.5, -90.0 - theta + 360.0 * n - 0.05);
    if (hi > lo) ranges.emplace_back(lo, hi);
  }
  return ranges;
}

struct Candidate {
  double phi, resonance, w_res;
};
struct Candidates {
  std::vector<Candidate> stable;
  int unstable = 0;
};

// Every root of f over the ranges: sign changes on 120 steps per range,
// refined by Brent; visit(root) for each.
// scan(phi) has f(phi)'s sign (and is finite where f is), at less cost.
template <class F, class S, class Visit>
void for_each_root(const std::vector<std::pair<double, double>>& ranges, const F& f, const S& scan, const Visit& visit) {
  for (const auto& [lo, hi] : ranges) {
    const int n = 120;
    double prev_phi = lo, prev = scan(lo);
    for (int i = 1; i <= n; ++i) {
      const double phi = lo + (hi - lo) * i / n;
      const double g = scan(phi);
      if ((prev > 0) != (g > 0) && std::isfinite(prev) && std::isfinite(g)) visit(brent_root(f, prev_phi, phi, 1e-9));
      prev_phi = phi;
      prev = g;
    }
  }
}

// Every phi where the droop meets the rule, split into closed-loop stable
// pilots (with their resonance) and unstable ones.
Candidates droop_solutions(const PilotSearch& search, const std::vector<std::pair<double, double>>& ranges,
                           double droop_db, int integrators, double w_lo) {
  Candidates out;
  auto excess = [&search, droop_db](double phi) { return search.droop(phi) - droop_db; };
  auto excess_sign = [&search, droop_db](double phi) {
    constexpr double kBandDb = 0.01;
    return search.droop(phi, nullptr, &kBandDb, droop_db) - droop_db;
  };
  for_each_root(ranges, excess, excess_sign, [&](double root) {
    search.set_pilot(root);
    if (closed_loop_stable(search.loop, integrators, w_lo, search.wbw)) {
      double w_res = 0;
      const double res = search.resonance(root, &w_res);
      out.stable.push_back({root, res, w_res});
    } else {
      ++out.unstable;
    }
  });
  return out;
}

// The 2 dB relaxation: stable pilots whose resonance equals `target_db`
// (roots found as droop_solutions finds its own) with a droop no worse than
// `droop_db`; the one with the least droop, if any.
std::optional<Candidate> relaxed_solution(const PilotSearch& search, const std::vector<std::pair<double, double>>& ranges,
                                          double droop_db, double target_db, int integrators, double w_lo) {
  std::optional<Candidate> best;
  double best_droop = -std::numeric_limits<double>::infinity();
  auto excess = [&search, target_db](double phi) {
    double w = 0;
    return search.resonance(phi, &w) - target_db;
  };
  for_each_root(ranges, excess, excess, [&](double root) {
    const double d = search.droop(root);
    search.set_pilot(root);
    if (d >= droop_db && d > best_droop && closed_loop_stable(search.loop, integrators, w_lo, search.wbw)) {
      double w_res = 0;
      const double res = search.resonance(root, &w_res);
      best = Candidate{root, res, w_res};
      best_droop = d;
    }
  });
  return best;
}

// Phase margin at the lowest gain crossover |L| = 1 of the loop's current
// pilot, walking the unwrapped phase of L (plant continued from 0+, pilot
// terms analytic at w_lo).
std::optional<double> phase_margin(const lti::DelayedSystem& sys, const Loop& loop, double w_lo, double wbw) {
  const double anchor = sys.bode({w_lo}).phase_deg.at(0) + std::arg(loop.pilot(w_lo)) * kDeg -
                        w_lo * loop.pilot_delay_s * kDeg + (loop.integrator ? (std::atan(5 * w_lo) * kDeg - 90.0) : 0.0);
  ResponseWalk walk([&loop](double w) { return loop.open(w); }, w_lo, anchor, max_path_delay_s(sys) + loop.pilot_delay_s);
  while (walk.last().w_rad_s < std::max(1e3, 100 * wbw)) {
    const ResponseSample a = walk.last();
    walk.step();
    const ResponseSample& b = walk.last();
    if (a.mag_db >= 0 && b.mag_db < 0) {
      const double wc = refine_crossing(walk, a, b, [](const ResponseSample& x) { return x.mag_db; });
      return 180.0 + walk.at(a, wc).phase_deg;
    }
  }
  return std::nullopt;
}

// Closed-loop damping of the pilot's resonant mode: the root of the exact
// characteristic function 1 + L(s) (every delay exact) nearest j w_res.
// Seeds: the oscillatory roots of the loop with every delay replaced by an
// order-6 Pade approximant, and the mode the resonance implies (zeta about
// 1 / (2 M) at the peak |T| = M); each is refined by Newton's method on the
// exact function. The Pade roots alone depended on how a view was assembled:
// a Kalman predictor's three paths get a Pade block each, the state
// predictor's two paths of the same transfer function fewer, and near the
// resonance (w tau up to ~10) the approximants differ, so one transfer
// function had one damping as one compensator's view and another (or none)
// as the other's.
std::optional<double> closed_loop_damping(const lti::DelayedSystem& sys, const Loop& loop, double w_res,
                                          double resonance_db) {
  const cd target(0, w_res);
  std::vector<cd> seeds;
  {
    const lti::TransferFunction p = lti::to_transfer_function(sys.pade_state_space(6));
    const lti::TransferFunction d = lti::pade(loop.pilot_delay_s, 6);
    Eigen::VectorXd num = loop.gain * lti::poly_multiply(lti::poly_multiply(p.num, d.num), Eigen::Vector2d(loop.tau1, 1.0));
    Eigen::VectorXd den = lti::poly_multiply(lti::poly_multiply(p.den, d.den), Eigen::Vector2d(loop.tau2, 1.0));
    if (loop.integrator) {
      num = lti::poly_multiply(num, Eigen::Vector2d(5.0, 1.0));
      den = lti::poly_multiply(den, Eigen::Vector2d(1.0, 0.0));
    }
    const Eigen::VectorXcd roots = lti::poly_roots(lti::poly_add(den, num));
    for (Eigen::Index i = 0; i < roots.size(); ++i)
      if (roots(i).imag() > 1e-9 && std::isfinite(roots(i).real())) seeds.push_back(roots(i));
  }
  const double m = std::pow(10.0, resonance_db / 20.0);
  const double zeta0 = m > 1 ? std::min(0.7, 0.5 / m) : 0.7;
  seeds.push_back(w_res * cd(-zeta0, std::sqrt(1 - zeta0 * zeta0)));

  // 1 + L(s) at any complex s: the paths' C (sI - A)^-1 B + D with their
  // delays, times the pilot without its stability roll-off (as the Pade
  // model above).
  auto f = [&](cd s) {
    cd plant = 0;
    for (const auto& t : sys.terms()) {
      const auto& a = t.sys.A();
      const Eigen::MatrixXcd ms = s * Eigen::MatrixXcd::Identity(a.rows(), a.cols()) - a.cast<cd>();
      const Eigen::VectorXcd x = ms.partialPivLu().solve(t.sys.B().col(0).cast<cd>());
      plant += ((t.sys.C().row(0).cast<cd>() * x)(0) + t.sys.D()(0, 0)) * std::exp(-s * (t.delay_s + t.sys.delay_s()));
    }
    cd pilot = loop.gain * (loop.tau1 * s + 1.0) / (loop.tau2 * s + 1.0) * std::exp(-s * loop.pilot_delay_s);
    if (loop.integrator) pilot *= (5.0 * s + 1.0) / s;
    return 1.0 + pilot * plant;
  };
  std::optional<cd> best;
  for (cd s : seeds) {
    bool converged = false;
    for (int it = 0; it < 60 && std::isfinite(s.real()) && std::isfinite(s.imag()); ++it) {
      const double h = 1e-7 * std::max(1.0, std::abs(s));
      const cd fs = f(s), df = (f(s + h) - f(s - h)) / (2.0 * h);
      if (df == 0.0) break;
      const cd step = fs / df;
      s -= step;
      if (std::abs(step) <= 1e-12 * std::abs(s)) {
        converged = true;
        break;
      }
    }
    if (!converged || !(s.imag() > 1e-9)) continue;
    if (!best || std::abs(s - target) < std::abs(*best - target)) best = s;
  }
  if (!best) return std::nullopt;
  return -best->real() / std::abs(*best);
}

}  // namespace

NealSmithResult neal_smith(const lti::DelayedSystem& sys, const NealSmithOptions& opts) {
  require_nonzero_response(sys);
  if (!sys.is_stable(true))
    throw InputError("model", "unstable", "the Neal-Smith criterion is undefined for a plant with right-half-plane poles");
  NealSmithResult r;
  r.variant = opts.variant;
  r.bandwidth_rad_s = opts.bandwidth_rad_s ? *opts.bandwidth_rad_s : neal_smith_bandwidth_rad_s(opts.category);
  if (!(r.bandwidth_rad_s > 0) || !std::isfinite(r.bandwidth_rad_s))
    throw InputError("--bandwidth", format_number(r.bandwidth_rad_s), "must be a positive frequency in rad/s");
  if (!(opts.droop_db < 0)) throw InputError("droop_db", format_number(opts.droop_db), "must be negative");
  if (!(opts.stability_pole_rad_s >= 0) || !std::isfinite(opts.stability_pole_rad_s))
    throw InputError("--stability-pole", format_number(opts.stability_pole_rad_s),
                     "must be a finite frequency >= 0 rad/s (0: check the pure lead/lag pilot)");
  const int plant_integrators = sys.integrators();
  r.pilot_delay_s = opts.variant == NealSmithVariant::original ? 0.3 : 0.25;
  r.integrator_added = opts.variant == NealSmithVariant::milstd && plant_integrators == 0;
  const int k = plant_integrators + (r.integrator_added ? 1 : 0);
  const double wbw = r.bandwidth_rad_s;
  auto why = [&r](const std::string& key, const std::string& text) { r.reasons.emplace_back(key, text); };

  Loop loop{sys, r.pilot_delay_s, r.integrator_added, 0.0, 0.0, 1.0, FactoredResponse(sys)};
  loop.stability_pole = opts.stability_pole_rad_s;
  r.stability_pole_rad_s = opts.stability_pole_rad_s;

  const Grid grid = response_grid(loop, wbw);
  const double w_lo = 1e-3 * wbw, w_hi = 30 * wbw;  // the grid's ends
  const double w_res_max = opts.stability_pole_rad_s > 0 ? std::min(w_hi, opts.stability_pole_rad_s) : w_hi;
  const PilotSearch search{loop, grid, wbw, w_res_max};

  const cd fixed_bw = loop.fixed(wbw, grid.p[static_cast<std::size_t>(grid.i_bw)]);
  const Candidates found = droop_solutions(search, admissible_compensation(std::arg(fixed_bw) * kDeg), opts.droop_db, k, w_lo);
  if (found.stable.empty()) {
    const std::string text = found.unstable > 0
                                 ? "every pilot meeting the bandwidth and droop rules destabilises the loop"
                                 : "no pilot compensation in (-90, 90) deg meets the bandwidth and droop rules";
    for (const char* key : {"pilot_gain", "lead_s", "lag_s", "compensation_deg", "resonance_db", "droop_db",
                            "phase_margin_deg", "closed_loop_damping", "level"})
      why(key, text);
    return r;
  }
  // The pilot takes the least resonant of the stable solutions.
  Candidate best = *std::min_element(found.stable.begin(), found.stable.end(),
                                     [](const Candidate& a, const Candidate& b) { return a.resonance < b.resonance; });
  if (opts.relax_2db && best.resonance < opts.relaxed_resonance_db) {
    const auto relaxed = relaxed_solution(search, admissible_compensation(std::arg(fixed_bw) * kDeg), opts.droop_db,
                                          opts.relaxed_resonance_db, k, w_lo);
    if (relaxed) {
      best = *relaxed;
      r.relaxed_2db = true;
    }
  }
  search.set_pilot(best.phi);
  r.pilot_gain = loop.gain;
  r.lead_s = loop.tau1;
  r.lag_s = loop.tau2;
  r.compensation_deg = std::arg(cd(1, wbw * loop.tau1) / cd(1, wbw * loop.tau2)) * kDeg;
  r.resonance_db = best.resonance;
  r.resonance_rad_s = best.w_res;
  r.droop_db = search.droop(best.phi);
  search.set_pilot(best.phi);

  r.phase_margin_deg = phase_margin(sys, loop, w_lo, wbw);
  if (!r.phase_margin_deg) why("phase_margin_deg", "the pilot-vehicle loop gain never crosses 0 dB");
  // A Pade loop that cannot be formed (a singular realisation) is a reason,
  // not a failure of the criterion; anything else is a bug and propagates.
  try {
    r.closed_loop_damping = closed_loop_damping(sys, loop, best.w_res, best.resonance);
    if (!r.closed_loop_damping) why("closed_loop_damping", "no oscillatory closed-loop pole");
  } catch (const NumericalError& e) {
    why("closed_loop_damping", std::string("Pade closed loop failed: ") + e.what());
  }

  const NealSmithBoundaries& b =
      opts.variant == NealSmithVariant::original ? neal_smith_boundaries_old() : neal_smith_boundaries_new();
  r.level = neal_smith_level(b, *r.compensation_deg, *r.resonance_db);
  return r;
}

}  // namespace reckon::hq
