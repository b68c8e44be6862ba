#include "hq/neal_smith.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "common/error.h"
#include "hq/factored_response.h"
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
  double w_end = std::max(1e3, 100 * w_bw);
  while (walk.last().w_rad_s < w_end || std::abs(walk.last().g - 1.0) > 0.5) {
    walk.step();
    if (walk.last().w_rad_s > 1e5) break;
  }
  const double change = (walk.last().phase_deg - walk.samples().front().phase_deg) / kDeg;
  const double extra = k * kPi - 2 * change;  // 2 pi per pair of unstable roots
  return std::abs(extra) < kPi;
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
  double droop(double phi, double* w_at = nullptr) const {
    set_pilot(phi);
    double m_abs = std::numeric_limits<double>::infinity();
    int im = 0;
    for (int i = 0; i <= grid.i_bw; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double c = loop.closed_norm_fixed(grid.w[k], grid.fixed[k]);
      if (c < m_abs) {
        m_abs = c;
        im = i;
      }
    }
    double m = 10.0 * std::log10(m_abs);
    const auto km = static_cast<std::size_t>(im);
    if (im > 0 && im < grid.i_bw) {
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
    double m_abs = -std::numeric_limits<double>::infinity();
    std::size_t im = 0;
    for (std::size_t i = 0; i < grid.w.size() && grid.w[i] <= w_res_max; ++i) {
      if (grid.w[i] < w_droop) continue;
      const double c = loop.closed_norm_fixed(grid.w[i], grid.fixed[i]);
      if (c > m_abs) {
        m_abs = c;
        im = i;
      }
    }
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
template <class F, class Visit>
void for_each_root(const std::vector<std::pair<double, double>>& ranges, const F& f, const Visit& visit) {
  for (const auto& [lo, hi] : ranges) {
    const int n = 120;
    double prev_phi = lo, prev = f(lo);
    for (int i = 1; i <= n; ++i) {
      const double phi = lo + (hi - lo) * i / n;
      const double g = f(phi);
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
  for_each_root(ranges, excess, [&](double root) {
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
  for_each_root(ranges, excess, [&](double root) {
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

// Closed-loop damping from a Pade model: 1 + L = 0 with every delay replaced
// by an order-6 approximant; the oscillatory pole nearest j w_res.
std::optional<double> closed_loop_damping(const lti::DelayedSystem& sys, const Loop& loop, double w_res) {
  const lti::TransferFunction p = lti::to_transfer_function(sys.pade_state_space(6));
  const lti::TransferFunction d = lti::pade(loop.pilot_delay_s, 6);
  Eigen::VectorXd num = loop.gain * lti::poly_multiply(lti::poly_multiply(p.num, d.num), Eigen::Vector2d(loop.tau1, 1.0));
  Eigen::VectorXd den = lti::poly_multiply(lti::poly_multiply(p.den, d.den), Eigen::Vector2d(loop.tau2, 1.0));
  if (loop.integrator) {
    num = lti::poly_multiply(num, Eigen::Vector2d(5.0, 1.0));
    den = lti::poly_multiply(den, Eigen::Vector2d(1.0, 0.0));
  }
  const Eigen::VectorXcd roots = lti::poly_roots(lti::poly_add(den, num));
  const cd target(0, w_res);
  double best_dist = std::numeric_limits<double>::infinity();
  std::optional<double> zeta;
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    if (roots(i).imag() <= 1e-9) continue;
    const double dist = std::abs(roots(i) - target);
    if (dist < best_dist) {
      best_dist = dist;
      zeta = -roots(i).real() / std::abs(roots(i));
    }
  }
  return zeta;
}

}  // namespace

NealSmithResult neal_smith(const lti::DelayedSystem& sys, const NealSmithOptions& opts) {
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
    r.closed_loop_damping = closed_loop_damping(sys, loop, best.w_res);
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
