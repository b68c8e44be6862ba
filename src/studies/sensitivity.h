#pragma once
// `reckon design sensitivity`: the state predictor's robustness (thesis
// Sections 3.3.3.1-3.3.3.2, Tables D.4 and D.5) graded by the hq module's
// Bandwidth and Neal-Smith.
//
// It sits in studies because it composes compensate and hq, which may not
// include each other (DESIGN.md). Every loop is built by make_loop()
// (studies/hq_loop.h), the path of `reckon hq ... --compensator predictor:delay=T`;
// a perturbed predictor model enters as SpecContext::predictor_model, exactly
// as `predictor:delay=T,model=FILE` would read it from a file.
#include <optional>
#include <string>
#include <vector>

#include "hq/bandwidth.h"
#include "hq/neal_smith.h"
#include "studies/model_source.h"

namespace reckon::studies {

struct SensitivityOptions {
  double delay_s = 0.0;              // additional delay in the loop, compensated by the nominal predictor; > 0
  double literal_fraction = 0.5;     // omega_sp, zeta_sp, T_theta2, K_theta (Section 3.3.3.1)
  double derivative_fraction = 0.2;  // Cm_alpha, Cm_q, Cm_delta_e (Table D.4)
  double delay_fraction = 0.33;      // compensated delay (1 -/+ f) delay_s (Table D.5); in (0, 1]
  std::string predict = "theta";     // the predictor's shown state (theta, or q integrated)
  hq::BandwidthOptions bandwidth;
  hq::NealSmithOptions neal_smith;
};

// One loop graded by both criteria.
struct CriteriaCase {
  std::string group;      // delay_free | uncompensated | nominal | literal_factors | derivatives | table_d4 | delay
  std::string parameter;  // what was perturbed ("omega_sp", "Cm_alpha,Cm_q,Cm_delta_e", "delay"); empty for the references
  std::vector<double> factors;      // one multiplier per name in `parameter`
  std::string compensator;          // canonical spec, empty when uncompensated
  double compensated_delay_s = 0.0;
  hq::BandwidthResult bandwidth;
  hq::NealSmithResult neal_smith;
};

// Min/max of one metric over a group of perturbations.
struct MetricSpread {
  std::string metric;  // "bandwidth.omega_bw_rad_s", "neal_smith.resonance_db", ...
  std::optional<double> min, max;
  std::string min_case, max_case;  // e.g. "omega_sp*0.5"
  int undefined = 0;               // cases where the criterion leaves it null
};

struct SpreadSummary {
  std::string group;  // "all" or one perturbation group
  int cases = 0;
  std::vector<MetricSpread> metrics;
  // Perturbations whose Level differs from the nominal compensated loop's.
  int bandwidth_level_changes = 0;
  int neal_smith_level_changes = 0;
};

struct SensitivityStudy {
  CriteriaCase delay_free;     // the aircraft at its own baseline delay
  CriteriaCase uncompensated;  // + delay_s, no compensation
  CriteriaCase nominal;        // + delay_s, predictor from the true model for delay_s
  std::vector<CriteriaCase> perturbations;
  std::vector<SpreadSummary> spread;  // "all" first, then per group
};

// InputError for a model without an aircraft ("sensitivity.model": the
// perturbations need its derivatives), delay_s <= 0, fractions out of range
// ("sensitivity.delay_s", "sensitivity.delay_fraction", ...).
SensitivityStudy run_sensitivity(const LoadedModel& m, const SensitivityOptions& o);

// "omega_sp*0.5", "Cm_alpha*0.8,Cm_q*1.2,Cm_delta_e*0.8", "delay*1.33".
std::string case_label(const CriteriaCase& c);

}  // namespace reckon::studies
