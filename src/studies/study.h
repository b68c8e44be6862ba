#pragma once
// `reckon study`: the question a newcomer brings ("how much delay can my
// aircraft stand, and what does compensation buy?") answered by the pieces
// the individual commands use, on the same inputs:
//   - Bandwidth, Neal-Smith and OCM of each loop against added delay
//     (hq::bandwidth / neal_smith / ocm of studies::make_loop, exactly as
//     `reckon hq ... --compensator SPEC`);
//   - the added delay at which each criterion enters Level 2 and Level 3,
//     bracketed on the grid and refined to better than 1 ms;
//   - RMSTE/RMSDE of a pilot model flying the loop in turbulence (sim's
//     Monte Carlo runner over an experiment written as a TOML file, exactly
//     as `reckon sweep FILE --delays ...`), with 90 % confidence intervals;
//   - robustness of the state predictor to model and delay errors
//     (studies::run_sensitivity, as `reckon design sensitivity`);
//   - one pass of each loop as a time history, and its frequency response.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hq/bandwidth.h"
#include "hq/category.h"
#include "hq/neal_smith.h"
#include "hq/ocm.h"
#include "lti/frequency_response.h"
#include "sim/engine.h"
#include "sim/monte_carlo.h"
#include "studies/model_source.h"
#include "studies/sensitivity.h"

namespace reckon::studies {

// The flight test's added delays: whole 30 Hz display frames, 0-200 ms
// (examples/sessions/thesis.toml; thesis Chapter 4).
std::vector<double> flight_test_delays_s();
// The compensators studied by default: lead/lag, state predictor, Kalman predictor.
std::vector<std::string> default_study_compensators();
// A name of the list (none, leadlag, velocity, predictor, observer, kalman)
// as the spec the study uses; a full spec (with ':') is returned as it is.
// InputError "--compensators" for an unknown name.
std::string study_compensator_spec(const std::string& name_or_spec);

struct StudyOptions {
  ModelSource source;
  hq::Category category = hq::Category::A;
  std::vector<double> delays_s;            // additional delays, increasing, >= 0; empty: flight_test_delays_s()
  std::vector<std::string> compensators;   // names or specs; the uncompensated loop is always studied first
  int runs = 20;                           // Monte Carlo runs per point
  std::uint64_t seed = 1;
  int threads = 0;                         // 0: every core
  int shard_index = 0, shard_count = 1;    // Monte Carlo points with index % count == index
  double crossing_tolerance_s = 2.5e-4;    // bracket width at which a Level crossing is reported (< 1 ms)
  // Progress: phase name ("criteria", "runs"), done, total. Called from worker threads (serialised).
  std::function<void(const std::string&, long long, long long)> progress;
};

// Where a criterion's Level first gets worse than `level - 1` as the added
// delay grows: the Level-`level` boundary.
struct LevelCrossing {
  std::string criterion;   // bandwidth | neal_smith | ocm
  int level = 2;           // the Level entered (2 or 3)
  // found: between two grid delays, refined; at_zero: already there with no
  // added delay; beyond_grid: not reached by the last grid delay;
  // undefined: the criterion gives no Level at a bracketing point.
  std::string status;
  std::optional<double> delay_s;        // the crossing (bracket midpoint) when found
  double bracket_lo_s = 0, bracket_hi_s = 0;  // final bracket (found) or the grid interval searched
  double grid_lo_s = 0, grid_hi_s = 0;  // the grid points it lies between
  std::string method;                   // what was root-found
  int evaluations = 0;
};

struct MonteCarloPoint {
  std::uint64_t index = 0;      // global index over loops x delays (shards)
  std::size_t delay_index = 0;  // the point id sweep gives this delay (its seed)
  sim::PointResult result;
  sim::LoopConfig config;
};

struct LoopStudy {
  std::string label;       // uncompensated | leadlag | predictor | kalman | the spec
  std::string title;       // plain words: "with the Kalman predictor"
  std::string spec;        // as given to make_loop; "" uncompensated
  std::string canonical;   // the compensator's canonical spec ("" uncompensated)
  std::vector<hq::BandwidthResult> bandwidth;  // one per grid delay
  std::vector<hq::NealSmithResult> neal_smith;
  std::vector<std::optional<hq::OcmResult>> ocm;  // empty where the OCM failed (ocm_errors says why)
  std::vector<std::string> ocm_errors;
  std::vector<LevelCrossing> crossings;
  // Simulation (absent for a model without an aircraft).
  std::string experiment_toml;          // the file sweep reads to give the same numbers
  std::vector<MonteCarloPoint> monte_carlo;  // this shard's points, by delay
  sim::TimeHistory history;             // first run at history_delay_s
  lti::Bode bode;                       // pilot view at bode_delay_s
};

struct StudyResult {
  std::string model_name;
  double model_delay_s = 0;
  airframe::InputSign input_sign;
  bool has_aircraft = false;
  std::string simulation_skipped;  // why, when the model cannot be simulated
  StudyOptions options;            // as run, delays and specs filled
  hq::BandwidthOptions bandwidth_options;
  hq::NealSmithOptions neal_smith_options;
  hq::OcmOptions ocm_options;
  double display_hz = 30;
  std::string delay_mode;          // frames | interpolated (simulation)
  double history_delay_s = 0;      // the added delay of the time histories and Bode plots
  std::vector<LoopStudy> loops;    // uncompensated first
  std::optional<SensitivityStudy> robustness;
  SensitivityOptions robustness_options;
  std::string robustness_skipped;
};

// InputError naming the option ("--delays", "--runs", "--shard",
// "--compensators", "--model") for bad values; the loaders' errors.
StudyResult run_study(StudyOptions options);

// The Level boundaries the OCM's HQR (eq. 2.20) is graded on: Cooper-Harper
// 3.5 (Level 1/2) and 6.5 (Level 2/3).
int hqr_level(double hqr);

// Finds where level(d) first exceeds `level - 1` on the grid, then bisects
// the bracket (or runs Brent on `quantity` when given: continuous, positive
// beyond the boundary) to `tolerance_s`. Exposed for the tests.
LevelCrossing find_level_crossing(const std::string& criterion, int level, const std::vector<double>& grid_s,
                                  const std::vector<std::optional<int>>& grid_levels,
                                  const std::function<std::optional<int>(double)>& level_at,
                                  const std::function<double(double)>& quantity, double tolerance_s);

}  // namespace reckon::studies
