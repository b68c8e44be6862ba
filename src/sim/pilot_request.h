#pragma once
// Pilots that an analysis chooses (issue 5 item 3): "the pilot the
// Neal-Smith analysis finds" and the OCM pilot. Their numbers come from hq,
// which sim does not include (DESIGN.md), so an experiment file only asks
// (PilotRequest) and the application injects a PilotResolver that runs the
// analysis for the loop the pilot flies (studies/sim_pilots.h): the
// aircraft with the run's total delay or, with a compensator, its
// pilot_view. A sweep asks again at every delay (the pilot adapts to the
// loop, as the analysis does).
#include <functional>
#include <string>

#include "airframe/flying_qualities.h"
#include "sim/pilot.h"

namespace reckon::sim {

struct LoopConfig;

enum class PilotRequestKind { none, neal_smith_analysis, ocm };

struct PilotRequest {
  PilotRequestKind kind = PilotRequestKind::none;
  // Neal-Smith (hq::NealSmithOptions): variant, category or an explicit
  // bandwidth, droop.
  airframe::NealSmithVariant variant = airframe::NealSmithVariant::original;
  airframe::Category category = airframe::Category::A;
  double bandwidth_rad_s = 0.0;  // 0: the category's (Table 2.1)
  double droop_db = -3.0;
  // OCM (hq::OcmOptions).
  double observation_delay_s = 0.2;
  double observation_noise_ratio = 0.01;
  double motor_noise_ratio = 0.003;
  double neuromuscular_lag_s = 0.1;
  double forcing_bandwidth_rad_s = 0.0;  // 0: the task's forcing bandwidth, else 1 rad/s
  int pade_order = 2;
};

// Returns the resolved pilot: `partial` (stick limit, fast pole, remnant
// options already set) with the analysis' numbers filled in, plus `source`
// and `report` (margins). InputError naming the pilot field when the
// analysis finds no pilot.
using PilotResolver = std::function<PilotSpec(const PilotRequest& request, const LoopConfig& loop)>;

}  // namespace reckon::sim
