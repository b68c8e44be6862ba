#pragma once
// The seam where a compensator plugs into the loop: at every display frame
// it receives the pilot's current stick and the delayed telemetry (trim
// removed) and returns the pitch the pilot is shown. sim/compensator.h adapts
// compensate::DiscreteCompensator (the very object the station runs) to it;
// without a compensator the display shows theta_D.
namespace reckon::sim {

struct DisplayInput {
  double stick = 0.0;  // stick units, aft +
  double alpha_delayed_rad = 0.0;
  double q_delayed_rad_s = 0.0;
  double theta_delayed_rad = 0.0;
  bool fresh = true;  // false: no new telemetry this frame (the fields are the held last good sample)
};

class DisplayStage {
 public:
  virtual ~DisplayStage() = default;
  virtual double step(const DisplayInput& in) = 0;
  virtual void reset() = 0;
  // Run-time horizon (compensate/compensator.h): the default refuses.
  virtual void allow_horizon_changes(double max_horizon_s);
  virtual void set_horizon_s(double tau_s);
};

}  // namespace reckon::sim
