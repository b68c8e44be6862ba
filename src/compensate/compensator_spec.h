#pragma once
// The typed compensator spec: what a compensator is, before it is built
// (factory.h builds it; spec_grammar.h reads and writes the text form).
//
// Error fields, one scheme: every InputError a spec's validate(), the grammar
// or the factory raises names `compensator.KEY`, KEY the grammar key that
// sets the member (the member is the key with its SI unit suffix: delay_s is
// `delay`, wc_rad_s is `wc`, rate_hz is `rate`). The washout time constant is
// `compensator.washout` however it is written (`washout=S`, `+washout:tau=S`,
// `washout:tau=S`); the file of ss:FILE is `compensator.file`; the text's
// shape (unknown kind, not KEY=VALUE) is `compensator`. A design that cannot
// be built from valid values (too much lead for one lead/lag stage, a state
// the model lacks, an unobservable model) is refused by the design's own
// class with its own option name (`delay`, `measure`, ...), as
// `reckon design` reports it.
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "compensate/kalman_predictor.h"
#include "compensate/lead_lag.h"
#include "compensate/state_predictor.h"
#include "compensate/station_state.h"

namespace reckon::compensate {

// `delay` of every design: nullopt is `auto`, the loop's additional delay.
using CompensatedDelay = std::optional<double>;

struct NoneSpec {
  void validate() const {}
};

struct LeadLagSpec {  // lead_lag.h
  LeadLagMethod method = LeadLagMethod::crane;
  double wc_rad_s = 3.5;             // Crane's omega_c, Franklin-Powell's omega_max
  CompensatedDelay delay_s;
  double pole_limit_rad_s = 70.0;
  std::optional<double> kd;          // K_d override (default: unit gain at wc)
  void validate() const;
};

struct VelocitySpec {  // velocity_predictor.h, eq. 2.25
  CompensatedDelay delay_s;
  double rate_hz = 30.0;
  double tuning_hz = 2.5;
  void validate() const;
};

// The keys predictor, observer and kalman share.
struct ModelPredictorSpec {
  CompensatedDelay delay_s;
  std::string model;                      // model=FILE (empty: the aircraft's own model)
  bool deadband = false, limits = false;  // input_model.h
  std::optional<double> washout_tau_s;    // display washout (eq. 4.16-4.17) after the predictor
  void validate() const;
};

struct PredictorSpec : ModelPredictorSpec {  // state_predictor.h, eq. 4.10-4.13
  PredictedState predict = PredictedState::theta;
  void validate() const { ModelPredictorSpec::validate(); }
};

struct ObserverSpec : ModelPredictorSpec {  // observer_predictor.h, eq. 3.12-3.13
  MeasuredStates measure = {StationState::theta};  // one state: a Luenberger observer has one output
  double speed = 4.0;                              // observer poles at speed x the model's
  void validate() const;
};

struct KalmanSpec : ModelPredictorSpec {  // kalman_predictor.h, Section 5.5
  KalmanVariant measure = KalmanVariant::theta_kalman;
  double q = 0.01;                                             // both entries of eq. 5.10
  std::array<double, 3> r_deg2 = {1.0 / 30, 1.0 / 20, 1.0 / 30};  // eq. 5.11, alpha/q/theta
  void validate() const;
};

// The display washout alone: leaves the pilot's view unchanged (theta_pred = theta_D).
struct WashoutSpec {
  double tau_s = 1.0;
  void validate() const;
};

// tf:num=B0,B1,..;den=A0,A1,.. (descending powers), a delay-free block in series.
struct TransferFunctionSpec {
  std::vector<double> num, den;
  void validate() const;
};

// ss:FILE, a state-space JSON block in series (delay-free). A relative path
// is resolved against SpecContext::base_dir.
struct StateSpaceBlockSpec {
  std::string file;
  void validate() const;
};

using CompensatorSpec = std::variant<NoneSpec, LeadLagSpec, VelocitySpec, PredictorSpec, ObserverSpec, KalmanSpec, WashoutSpec,
                                     TransferFunctionSpec, StateSpaceBlockSpec>;

// Validates whichever spec it holds.
void validate(const CompensatorSpec& spec);

}  // namespace reckon::compensate
