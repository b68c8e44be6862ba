#include "conduct/model_rating.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "compensate/sensitivity.h"
#include "conduct/schedule.h"
#include "hq/bandwidth.h"
#include "hq/neal_smith.h"
#include "hq/ocm.h"
#include "studies/hq_loop.h"

namespace reckon::conduct {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr double kAdequateShare = 50.0;   // % of the time adequate (Section 5.1.2)
constexpr double kLevel1ResonanceDb = 3.0;  // Neal-Smith's Level 1 bound on the peak (criteria.md 2.4)

int round_to_scale(double r) { return std::clamp(static_cast<int>(std::lround(r)), 1, 9); }

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

PredictedPio predict_pio(const FlownPass& pass, const std::optional<double>& resonance_db,
                         const std::optional<int>& neal_smith_level) {
  PredictedPio p;
  p.resonance_db = resonance_db;
  p.neal_smith_level = neal_smith_level;
  const sim::OscillationSummary& o = pass.oscillation;
  const sim::MetricOptions opt;  // the thresholds the PIO flag used
  if (pass.diverged) {
    p.rating = 6;
    p.reason = "divergent: the aircraft passed 90 deg of pitch";
  } else if (o.pio(opt) && o.longest_growing >= 4) {
    p.rating = 5;
    p.reason = "divergent oscillation: " + std::to_string(o.longest_growing) + " growing half-cycles";
  } else if (o.pio(opt)) {
    p.rating = 4;
    p.reason = "sustained oscillation: " + std::to_string(o.longest_run) + " half-cycles of " +
               fixed(o.largest_peak_rad * kDeg, 1) + " deg at most";
  } else if (o.qualifying_half_cycles >= 2) {
    const bool compromised = pass.percent_adequate < kAdequateShare;
    p.rating = compromised ? 3 : 2;
    p.reason = std::to_string(o.qualifying_half_cycles) + " undesirable half-cycles (" +
               fixed(o.oscillating_s, 1) + " s), performance " + (compromised ? "compromised" : "kept") + " (" +
               fixed(pass.percent_adequate, 0) + " % adequate)";
  } else {
    p.rating = 1;
    p.reason = "no undesirable motion";
  }
  if (p.rating == 1 && resonance_db && *resonance_db > kLevel1ResonanceDb) {
    p.rating = 2;
    p.reason += "; raised to 2 by the Neal-Smith resonance " + fixed(*resonance_db, 1) + " dB (> 3 dB: motions in tight control)";
  }
  return p;
}

ModelRater::Criteria& ModelRater::criteria(const std::string& compensation, double added_delay_s) {
  const auto key = std::make_tuple(compensation, perturbation_json(perturbation_), added_delay_s);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  std::optional<compensate::LoadedPredictorModel> predictor;
  if (!perturbation_.empty()) {
    if (!model_.aircraft)
      throw InputError("perturbation", perturbation_json(perturbation_), "needs an aircraft given by stability derivatives");
    const auto pm = compensate::moment_derivative_perturbation(
        *model_.aircraft, std::vector<std::pair<std::string, double>>(perturbation_.begin(), perturbation_.end()));
    predictor = compensate::LoadedPredictorModel{pm.model, pm.aircraft};
  }
  const std::string spec = compensation == "none" ? "" : compensation;
  const studies::HqLoop loop = studies::make_loop(model_, spec, predictor, "perturbed");
  const lti::DelayedSystem sys = loop.at(added_delay_s);
  Criteria c;
  const hq::BandwidthResult bw = hq::bandwidth(sys);
  if (bw.chr_inflight) {
    c.ch.regression = *bw.chr_inflight;
    c.ch.source = "bandwidth eq. 2.16";
    c.ch.omega_bw_rad_s = bw.omega_bw_rad_s;
    c.ch.tau_p_s = bw.tau_p_s;
  } else {
    c.ch.regression = hq::ocm(sys).hqr;
    c.ch.source = "ocm eq. 2.20";
  }
  c.ch.rating = round_to_scale(c.ch.regression);
  c.sys = sys;
  return cache_.emplace(key, std::move(c)).first->second;
}

// Only asked for when it can change a rating (a pass with no undesirable
// motion): the analysis takes seconds on loops where it finds no pilot.
void ModelRater::neal_smith(Criteria& c) {
  if (c.neal_smith_done) return;
  c.neal_smith_done = true;
  try {
    const hq::NealSmithResult ns = hq::neal_smith(c.sys);
    c.resonance_db = ns.resonance_db;
    c.neal_smith_level = ns.level;
    if (!ns.resonance_db) c.neal_smith_note = "Neal-Smith found no pilot";
  } catch (const InputError& e) {
    c.neal_smith_note = std::string("Neal-Smith not applied: ") + e.what();
  } catch (const NumericalError& e) {
    c.neal_smith_note = std::string("Neal-Smith not applied: ") + e.what();
  }
}

PredictedCooperHarper ModelRater::cooper_harper(const std::string& compensation, double added_delay_s) {
  return criteria(compensation, added_delay_s).ch;
}

PassVerdict ModelRater::rate(const FlownPass& pass) {
  Criteria& c = criteria(pass.compensation, pass.achieved_delay_s);
  PassVerdict v;
  v.kind = PassVerdict::Kind::rated;
  v.cooper_harper = pass.diverged ? 10 : c.ch.rating;
  PredictedPio pio = predict_pio(pass, std::nullopt, std::nullopt);
  const bool asked_neal_smith = pio.rating == 1;
  if (asked_neal_smith) {
    neal_smith(c);
    pio = predict_pio(pass, c.resonance_db, c.neal_smith_level);
  }
  v.pio = pio.rating;
  std::ostringstream s;
  s << "model: CHR " << v.cooper_harper << " from ";
  if (pass.diverged) s << "the pass (not controllable)";
  else {
    s << c.ch.source << " = " << fixed(c.ch.regression, 2);
    if (c.ch.omega_bw_rad_s && c.ch.tau_p_s)
      s << " (omega_BW " << fixed(*c.ch.omega_bw_rad_s, 2) << " rad/s, tau_p " << fixed(*c.ch.tau_p_s, 3) << " s)";
  }
  s << "; PIOR " << v.pio << ": " << pio.reason;
  if (asked_neal_smith && !c.neal_smith_note.empty()) s << "; " << c.neal_smith_note;
  v.comment = s.str();
  return v;
}

}  // namespace reckon::conduct
