// The hq criteria of predictor-compensated loops (thesis Sections 3.3.2,
// Figures 3.46-3.55): with the full-state predictor compensating the added
// delay, Bandwidth and Neal-Smith return to (near) the delay-free values,
// while the uncompensated delayed loop is clearly worse.
//
// Why here: the test links hq and compensate, which may not include each
// other (DESIGN.md), so it is neither module's unit test. The loop is built
// as `reckon hq ... --compensator predictor:delay=T` builds it
// (studies/hq_loop.cc): parse_compensator_spec(...)->pilot_view(plant, T).
//
// Why "near" and not "equal": eq. 4.10 holds the stick constant over the
// horizon, so the prediction is exact only at DC. The seen pitch is
// K phi (sI - A)^-1 B e^{-s(D + T)} + K Gamma (eq. 3.9), whose error against
// the delay-free C (sI - A)^-1 B e^{-sD} grows with omega T. The tolerances
// are therefore stated as the share of the delay's damage that is left
// (|compensated - free| / |uncompensated - free|), measured on the
// catalogue and on seeded random pitch models, with margin, and tighter for
// the F-8, whose actuators make its response roll off well before 1/T.
//
// Known differences (docs/compensate.md):
//   * Neal-Smith: eq. 3.9's undelayed path K Gamma u is a direct feedthrough,
//     so a pure-lead pilot's loop gain grows without bound at high frequency
//     and no such pilot is stable. hq checks stability with the pilot rolled
//     off at 20 rad/s, the fast pole the thesis gave its Neal-Smith pilot
//     (Section 3.2.2; NealSmithOptions::stability_pole_rad_s), and then
//     grades every compensated model here but the utility UAV, whose larger
//     feedthrough (its 183 ms baseline is in the horizon) puts the
//     resonance near 15 rad/s instead of near the delay-free 4.8 rad/s.
//   * tau_p (eq. 2.14) of the VRA and UAV is not restored: the feedthrough
//     keeps the compensated phase from rolling off as the delay-free one, so
//     omega_180 and 2 omega_180 move; only omega_BW is compared for them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "airframe/catalogue.h"
#include "airframe/literal_factors.h"
#include "compensate/spec.h"
#include "hq/bandwidth.h"
#include "hq/neal_smith.h"

namespace rc = reckon::compensate;
namespace hq = reckon::hq;
namespace lti = reckon::lti;
namespace af = reckon::airframe;

namespace {

struct Loops {
  lti::DelayedSystem free, uncompensated, compensated;
};

Loops loops(const af::Aircraft& ac, double delay_s) {
  const lti::StateSpace plant = ac.pilot_model();
  const rc::SpecContext ctx{plant, ac, {}};
  const auto comp = rc::parse_compensator_spec("predictor:delay=" + std::to_string(delay_s), ctx);
  return {lti::DelayedSystem(plant, 0.0), lti::DelayedSystem(plant, delay_s), comp->pilot_view(plant, delay_s)};
}

// Share of the delay's effect on a metric that compensation leaves.
double left_over(double free, double uncompensated, double compensated) {
  return std::abs(compensated - free) / std::abs(uncompensated - free);
}

// Seeded random stable pitch models from the literal factors of eq. A.2/A.3
// (the VRA's airspeed and stick, no actuator), for held-out checks.
struct RandomModel {
  std::string name;
  af::Aircraft aircraft;
  double zeta;
};

std::vector<RandomModel> random_models(int n) {
  std::mt19937 rng(20260613);
  std::uniform_real_distribution<double> w(1.5, 6.0), z(0.3, 0.9), t(0.3, 2.0), k(2.0, 30.0), d(0.0, 0.1);
  const af::Aircraft base = af::load_catalogue_aircraft("vra-105");
  std::vector<RandomModel> out;
  for (int i = 0; i < n; ++i) {
    const af::LiteralFactors lf{w(rng), z(rng), t(rng), k(rng)};
    af::Aircraft a = base;
    a.given_literal_factors = lf;
    a.derivatives = af::equivalent_derivatives(lf, base.derivatives.u0_m_s);
    a.delay_s = d(rng);
    out.push_back({"random" + std::to_string(i) + " (omega_sp " + std::to_string(lf.omega_sp_rad_s) + ", zeta " +
                       std::to_string(lf.zeta_sp) + ", T_theta2 " + std::to_string(lf.T_theta2_s) + ")",
                   a, lf.zeta_sp});
  }
  return out;
}

struct Named {
  std::string name;
  af::Aircraft aircraft;
  double zeta;
};

// Every catalogue aircraft (its default mode) and 12 random models.
std::vector<Named> all_models() {
  std::vector<Named> out;
  for (const auto& n : af::catalogue_names()) {
    const af::Aircraft a = af::load_catalogue_aircraft(n);
    out.push_back({n, a, a.literal_factors().zeta_sp});
  }
  for (auto& r : random_models(12)) out.push_back({r.name, r.aircraft, r.zeta});
  return out;
}

}  // namespace

TEST(CompensatedHq, PhaseBandwidthReturnsToDelayFree) {
  // omega_BW_phase (the -135 deg frequency, what the delay's phase lag
  // lowers): at most 30% of the loss is left at 0.1 and 0.2 s (measured
  // worst 14% and 27%), within 6% / 15% of the delay-free value (measured
  // 5% / 13%), while the uncompensated loop loses more than 8% (measured
  // at least 12%).
  for (const Named& m : all_models()) {
    for (double d : {0.1, 0.2}) {
      const Loops l = loops(m.aircraft, d);
      const auto f = hq::bandwidth(l.free), u = hq::bandwidth(l.uncompensated), c = hq::bandwidth(l.compensated);
      ASSERT_TRUE(f.omega_bw_phase_rad_s && u.omega_bw_phase_rad_s && c.omega_bw_phase_rad_s) << m.name << " " << d;
      const double free = *f.omega_bw_phase_rad_s, unc = *u.omega_bw_phase_rad_s, comp = *c.omega_bw_phase_rad_s;
      EXPECT_LT(unc, 0.92 * free) << m.name << " " << d;
      EXPECT_LT(left_over(free, unc, comp), 0.3) << m.name << " " << d << ": free " << free << " unc " << unc << " comp " << comp;
      EXPECT_NEAR(comp / free, 1.0, d < 0.15 ? 0.06 : 0.15) << m.name << " " << d;
    }
  }
}

TEST(CompensatedHq, BandwidthReturnsToDelayFreeForWellDampedShortPeriods) {
  // omega_BW = min(phase, gain bandwidth) of the criterion. For zeta_sp >=
  // 0.5 at most 30% of the loss is left (measured worst 24%, UAV at 0.2 s). A
  // lightly damped short period is excluded: its omega_180 sits near the
  // resonance where the held-input prediction's gain error is largest, and
  // the gain bandwidth (6 dB above the gain at omega_180) reads exactly
  // there (measured: zeta 0.37 leaves 59% at 0.1 s) -- yet compensated
  // remains above uncompensated, which is checked for every model.
  for (const Named& m : all_models()) {
    for (double d : {0.1, 0.2}) {
      const Loops l = loops(m.aircraft, d);
      const auto f = hq::bandwidth(l.free), u = hq::bandwidth(l.uncompensated), c = hq::bandwidth(l.compensated);
      ASSERT_TRUE(f.omega_bw_rad_s && u.omega_bw_rad_s && c.omega_bw_rad_s) << m.name << " " << d;
      EXPECT_GT(*c.omega_bw_rad_s, *u.omega_bw_rad_s) << m.name << " " << d;
      if (m.zeta >= 0.5) {
        EXPECT_LT(left_over(*f.omega_bw_rad_s, *u.omega_bw_rad_s, *c.omega_bw_rad_s), 0.3)
            << m.name << " " << d << ": free " << *f.omega_bw_rad_s << " unc " << *u.omega_bw_rad_s << " comp " << *c.omega_bw_rad_s;
      }
    }
  }
}

TEST(CompensatedHq, F8BandwidthAndPhaseDelayReturnToDelayFree) {
  // Figures 3.46-3.47 ("excellent success at restoring delay free handling
  // qualities"): F-8 DFBW landing and formation, Pitch SAS (and ISAS,
  // Direct). Measured: omega_BW within 0.03% at 0.1 s and 1.5% at 0.2 s;
  // tau_p within 0.0042 s at 0.1 s; at 0.2 s at most 38% of the tau_p rise
  // is left (ISAS; SAS landing 17%), the uncompensated rise being +0.08 /
  // +0.16 s.
  for (const char* name : {"f8-dfbw-landing", "f8-dfbw-formation", "f8-dfbw-landing:isas", "f8-dfbw-landing:direct"}) {
    const af::Aircraft ac = af::load_catalogue_aircraft(name);
    for (double d : {0.1, 0.2}) {
      const Loops l = loops(ac, d);
      const auto f = hq::bandwidth(l.free), u = hq::bandwidth(l.uncompensated), c = hq::bandwidth(l.compensated);
      ASSERT_TRUE(f.tau_p_s && u.tau_p_s && c.tau_p_s && f.omega_bw_rad_s && c.omega_bw_rad_s) << name;
      EXPECT_NEAR(*c.omega_bw_rad_s / *f.omega_bw_rad_s, 1.0, d < 0.15 ? 0.002 : 0.03) << name << " " << d;
      if (d < 0.15) {
        EXPECT_NEAR(*c.tau_p_s, *f.tau_p_s, 0.005) << name;
      } else {
        EXPECT_LT(left_over(*f.tau_p_s, *u.tau_p_s, *c.tau_p_s), 0.45) << name;
      }
      // A delay d adds d to tau_p at a fixed omega_180; it also lowers
      // omega_180, so the rise is somewhat less (measured 0.8 d to 0.9 d).
      EXPECT_GT(*u.tau_p_s - *f.tau_p_s, 0.7 * d) << name << " " << d;
      if (d < 0.15) {
        EXPECT_EQ(c.level, f.level) << name;
      }
    }
  }
}

TEST(CompensatedHq, F8NealSmithReturnsToDelayFree) {
  // Figures 3.48-3.49, F-8 SAS landing (Category C, 2.5 rad/s) at 0.1 s:
  // measured resonance 2.810 dB vs 2.805 delay-free vs 7.29 uncompensated,
  // pilot compensation 51.39 vs 51.38 vs 57.40 deg.
  const Loops l = loops(af::load_catalogue_aircraft("f8-dfbw-landing"), 0.1);
  hq::NealSmithOptions o;
  o.category = hq::Category::C;
  const auto f = hq::neal_smith(l.free, o), u = hq::neal_smith(l.uncompensated, o), c = hq::neal_smith(l.compensated, o);
  ASSERT_TRUE(f.resonance_db && u.resonance_db && c.resonance_db);
  EXPECT_NEAR(*c.resonance_db, *f.resonance_db, 0.1);
  EXPECT_NEAR(*c.compensation_deg, *f.compensation_deg, 0.5);
  EXPECT_GT(*u.resonance_db - *f.resonance_db, 3.0);
  EXPECT_GT(*u.compensation_deg - *f.compensation_deg, 4.0);
  EXPECT_EQ(c.level, f.level);
}

TEST(CompensatedHq, NealSmithReturnsToDelayFree) {
  // Held-out models at 0.1 s, Category A: where the criterion grades the
  // uncompensated loop it must grade the compensated one, with at most 25%
  // of the delay's rise in pilot compensation left (measured worst 16%) and
  // at most 60% of its change in resonance (measured worst 57%: random4
  // over-restores, 2.1 dB below delay-free; all others within 26%). The
  // utility UAV is the known difference (header): its compensated resonance
  // must be the feedthrough one, far above the delay-free frequency.
  int graded = 0;
  for (const Named& m : all_models()) {
    const Loops l = loops(m.aircraft, 0.1);
    const auto f = hq::neal_smith(l.free), u = hq::neal_smith(l.uncompensated), c = hq::neal_smith(l.compensated);
    if (!f.resonance_db || !u.resonance_db) continue;  // the criterion itself fails without compensation
    ASSERT_TRUE(c.resonance_db) << m.name << ": " << (c.reasons.empty() ? "" : c.reasons.front().second);
    if (m.name == "utility-uav") {
      EXPECT_GT(*c.resonance_rad_s, 3.0 * *f.resonance_rad_s) << m.name;
      EXPECT_GT(*c.resonance_db, *u.resonance_db) << m.name;
      continue;
    }
    ++graded;
    EXPECT_LT(left_over(*f.resonance_db, *u.resonance_db, *c.resonance_db), 0.6) << m.name;
    EXPECT_LT(left_over(*f.compensation_deg, *u.compensation_deg, *c.compensation_deg), 0.25) << m.name;
    EXPECT_NEAR(*c.resonance_rad_s, *f.resonance_rad_s, 0.05 * *f.resonance_rad_s) << m.name;
    EXPECT_GT(*u.resonance_db - *f.resonance_db, 3.0) << m.name;
  }
  EXPECT_GE(graded, 14);
}

TEST(CompensatedHq, NealSmithNeedsThePilotRollOff) {
  // The VRA 105 (Category C) compensated loop: checked with the pure
  // eq. 2.17 pilot no pilot is stable (the undelayed K Gamma path keeps the
  // loop from rolling off); checked with the thesis's 20 rad/s pilot pole it
  // is graded near delay-free (measured -2.66 dB vs -2.63 delay-free and
  // -1.17 uncompensated).
  const Loops l = loops(af::load_catalogue_aircraft("vra-105"), 0.1);
  hq::NealSmithOptions o;
  o.category = hq::Category::C;
  hq::NealSmithOptions pure = o;
  pure.stability_pole_rad_s = 0.0;
  const auto strict = hq::neal_smith(l.compensated, pure);
  EXPECT_FALSE(strict.resonance_db);
  ASSERT_FALSE(strict.reasons.empty());
  EXPECT_EQ(strict.reasons.front().second, "every pilot meeting the bandwidth and droop rules destabilises the loop");
  EXPECT_GT(std::abs(l.compensated.response(1e6)), 1e-3);  // |K Gamma|: the view does not roll off
  const auto f = hq::neal_smith(l.free, o), u = hq::neal_smith(l.uncompensated, o), c = hq::neal_smith(l.compensated, o);
  ASSERT_TRUE(f.resonance_db && u.resonance_db && c.resonance_db);
  EXPECT_NEAR(*c.resonance_db, *f.resonance_db, 0.3);
  EXPECT_GT(std::abs(*u.resonance_db - *f.resonance_db), 1.0);
}

TEST(CompensatedHq, KalmanViewsGradeAsTheStatePredictorWithNealSmith) {
  // The Section 5.5 Kalman predictor's view is the state predictor's
  // transfer function (the filter is transparent without noise,
  // docs/hq.md) assembled from three paths, the plant's integrator not in
  // the first. Neal-Smith counts the free integrators of the whole view for
  // its Nyquist check; counted on the first path (0) every pilot looked
  // unstable and the Kalman loop had no Neal-Smith result at any delay.
  int graded = 0;
  for (const Named& m : all_models()) {
    const lti::StateSpace plant = m.aircraft.pilot_model();
    const rc::SpecContext ctx{plant, m.aircraft, {}};
    const lti::DelayedSystem p = rc::parse_compensator_spec("predictor:delay=0.1", ctx)->pilot_view(plant, 0.1);
    const lti::DelayedSystem k = rc::parse_compensator_spec("kalman:delay=0.1", ctx)->pilot_view(plant, 0.1);
    EXPECT_EQ(k.integrators(), p.integrators()) << m.name;
    EXPECT_EQ(k.integrators(), 1) << m.name;
    const auto np = hq::neal_smith(p), nk = hq::neal_smith(k);
    ASSERT_EQ(np.resonance_db.has_value(), nk.resonance_db.has_value()) << m.name;
    if (!np.resonance_db) continue;
    ++graded;
    EXPECT_NEAR(*nk.resonance_db, *np.resonance_db, 1e-6) << m.name;
    EXPECT_NEAR(*nk.compensation_deg, *np.compensation_deg, 1e-6) << m.name;
    EXPECT_EQ(nk.level, np.level) << m.name;
    // The closed-loop damping of the same transfer function, from either view.
    ASSERT_EQ(nk.closed_loop_damping.has_value(), np.closed_loop_damping.has_value()) << m.name;
    if (np.closed_loop_damping) {
      EXPECT_NEAR(*nk.closed_loop_damping, *np.closed_loop_damping, 1e-9) << m.name;
    }
  }
  EXPECT_GE(graded, 15);
}
