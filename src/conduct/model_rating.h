#pragma once
// The ratings a pilot model can give (issue 14 item 6), for headless
// conduct. docs/conduct.md states the mapping and its limits.
//
// Cooper-Harper: predicted by hq's criteria for the loop the model pilot
// flies (the aircraft with the point's compensator at the pass's achieved
// added delay): the in-flight Bandwidth regression of Mitchell, Aponso and
// Hoh, eq. 2.16, CHR = 3.8 - 0.27 omega_BW + 5.7 tau_p, rounded to the
// nearest whole rating within 1-9; where the Bandwidth criterion defines no
// omega_BW or tau_p, the OCM's eq. 2.20 (hq/ocm.h) instead. A pass whose
// aircraft diverged was not controllable: 10.
//
// PIO: predicted from the pass itself, answering Figure 4.17's tree
// (criteria.md 6.2) from the tracking error's oscillation (sim/metrics.h):
//   divergent oscillation on entering the loop (|theta| > 90 deg)   -> 6
//   sustained oscillation (the PIO flag) with growing peaks          -> 5
//   sustained oscillation, not growing                               -> 4
//   undesirable motions (>= 2 qualifying half-cycles), and task
//     performance compromised (< 50 % of the time adequate, the
//     thesis's adequate criterion, Section 5.1.2)                    -> 3
//   undesirable motions, performance not compromised                 -> 2
//   none                                                             -> 1
// and a pass with no undesirable motion is rated 2 when the loop's
// Neal-Smith closed-loop resonance passes the 3 dB of the Level 1 boundary:
// the tight control the PIO scale asks about would show motions the model
// pilot's own, looser control did not (an assumption of reckon's, not the
// thesis's). Where Neal-Smith finds no pilot (it refuses most compensated
// loops, docs/hq.md) the comment says so and the pass decides alone.
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "conduct/pass_rating.h"
#include "lti/delayed_system.h"
#include "studies/model_source.h"

namespace reckon::conduct {

struct PredictedCooperHarper {
  int rating = 0;
  double regression = 0;  // the regression's value before rounding
  std::string source;     // "bandwidth eq. 2.16" | "ocm eq. 2.20"
  std::optional<double> omega_bw_rad_s, tau_p_s;
};

struct PredictedPio {
  int rating = 0;
  std::string reason;                 // the answer that decided it
  std::optional<double> resonance_db;  // Neal-Smith's, when its analysis found a pilot
  std::optional<int> neal_smith_level;
};

// The pass's PIO rating from its oscillation (and the resonance floor).
PredictedPio predict_pio(const FlownPass& pass, const std::optional<double>& resonance_db,
                         const std::optional<int>& neal_smith_level);

class ModelRater : public PassRater {
 public:
  explicit ModelRater(studies::LoadedModel model) : model_(std::move(model)) {}
  // The point's perturbation (derivative -> fraction) is that of the pass's
  // point, passed with set_perturbation before rate().
  void set_perturbation(std::map<std::string, double> p) { perturbation_ = std::move(p); }
  PassVerdict rate(const FlownPass& pass) override;
  // The criterion parts alone (cached per compensator, perturbation and delay).
  PredictedCooperHarper cooper_harper(const std::string& compensation, double added_delay_s);

 private:
  struct Criteria {
    PredictedCooperHarper ch;
    lti::DelayedSystem sys;  // the loop, for Neal-Smith on demand
    bool neal_smith_done = false;
    std::optional<double> resonance_db;
    std::optional<int> neal_smith_level;
    std::string neal_smith_note;
  };
  Criteria& criteria(const std::string& compensation, double added_delay_s);
  void neal_smith(Criteria& c);
  studies::LoadedModel model_;
  std::map<std::string, double> perturbation_;
  std::map<std::tuple<std::string, std::string, double>, Criteria> cache_;
};

}  // namespace reckon::conduct
