#pragma once
// The hq -> sim bridge (issue 5 item 3): pilots an experiment asks an
// analysis for (sim/pilot_request.h). sim does not include hq (DESIGN.md),
// so the conversion lives in studies, where both are visible, and is
// injected into experiment loading as a sim::PilotResolver.
//
//  - Neal-Smith "from analysis": hq::neal_smith() on the loop the pilot
//    sees gives K_p, lead, lag, delay (and the MIL-STD-1797A integrator);
//    the sim pilot adds the fast pole p/(s + p) of thesis Section 3.2.2.
//  - OCM: hq::ocm_pilot() (the converged filter, predictor, gains, noise) as
//    the lti::KalmanPredictorRegulator sim steps, passed through.
// Both report the pilot-vehicle loop's margins with the exact delays
// (lti::margins of the DelayedSystem, 0.01-100 rad/s).
#include "lti/delayed_system.h"
#include "sim/engine.h"
#include "sim/pilot_request.h"

namespace reckon::studies {

// What the pilot sees per unit stick in the simulated loop: the aircraft's
// theta per stick with the total delay (uplink + downlink + the effective
// additional delay), or the compensator's pilot_view of it.
lti::DelayedSystem analysed_loop(const sim::LoopConfig& loop);

// The rational part of a (non-OCM) sim pilot times the analysed loop, with
// the pilot's delay on every path.
lti::DelayedSystem pilot_vehicle_loop(const sim::PilotSpec& pilot, const lti::DelayedSystem& seen);

sim::PilotSpec resolve_sim_pilot(const sim::PilotRequest& request, const sim::LoopConfig& loop);
sim::PilotResolver sim_pilot_resolver();

}  // namespace reckon::studies
