#pragma once
// The pilot-in-the-loop engine (issue 5 items 1-5): a multi-rate discrete
// schedule on one integer tick clock (the least common multiple of the
// rates, 1560 Hz for 120/130/30 Hz):
//
//   stick (120 Hz)      pilot steps on theta_T - theta_shown; the stick enters
//                       the uplink delay line;
//   plant input (plant_hz, default 120 Hz)
//                       elevator = -K_G x_s(t - uplink) -> limit -> dead zone;
//                       turbulence + discrete gust updated (held between);
//   telemetry (130 Hz)  alpha, q, theta sampled (+ sensor noise) into the
//                       downlink delay lines;
//   display (30 Hz)     the delayed telemetry (downlink + additional delay,
//                       either interpolated or as N whole frames of a video
//                       buffer) goes to the compensator (DisplayStage), whose
//                       output is shown until the next frame.
//
// Between events the plant is integrated exactly by zero-order hold (all
// its inputs are held), for every distinct gap of the schedule. Events at
// one tick run in the order telemetry, display, stick, plant input.
// Everything is allocated at construction; Simulation::run() does not
// allocate.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "airframe/aircraft.h"
#include "lti/delayed_system.h"
#include "sim/delay_line.h"
#include "sim/display_stage.h"
#include "sim/forcing.h"
#include "sim/metrics.h"
#include "sim/pilot.h"
#include "sim/plant.h"
#include "sim/random.h"
#include "sim/task.h"
#include "sim/turbulence.h"

namespace reckon::sim {

struct Rates {
  int stick_hz = 120, telemetry_hz = 130, display_hz = 30, plant_hz = 120;
  void validate() const;
};

enum class AdditionalDelayMode { frames, interpolated };

struct Delays {
  double uplink_s = 0.150;    // stick -> elevator (ground-measured part of the baseline)
  double downlink_s = 0.033;  // telemetry -> display (integration/display part)
  double additional_s = 0.0;  // the experiment's added delay
  AdditionalDelayMode mode = AdditionalDelayMode::frames;
  DelayInterpolation interpolation = DelayInterpolation::linear;
  // The additional delay actually applied (frames: N whole frames).
  double additional_effective_s(int display_hz) const;
  double total_s(int display_hz) const { return uplink_s + downlink_s + additional_effective_s(display_hz); }
  void validate() const;
};

// Makes the display stage for a frame period; null = no compensator.
struct CompensatorHook {
  std::string spec;  // for outputs ("none" when absent)
  std::function<std::unique_ptr<DisplayStage>(double frame_s, double additional_delay_s)> make;
  // The delay the stage compensates (the RMSTE shift, Appendix F.3.1).
  std::function<double(double additional_delay_s)> compensated_delay_s;
  bool active() const { return static_cast<bool>(make); }
  // Its linear face (what the pilot sees per unit stick), for the analyses
  // that choose a pilot; null when unknown.
  std::function<lti::DelayedSystem(const lti::StateSpace& plant, double additional_delay_s)> pilot_view;
};

struct LoopConfig {
  airframe::Aircraft aircraft;
  PlantOptions plant;
  Rates rates;
  Delays delays;
  PilotSpec pilot;          // resolved (crossover gain set)
  bool open_loop = false;   // stick = pilot.gain * theta_T(t) instead of a pilot
  Task task;
  double duration_s = 0.0;  // 0: the task's duration
  TurbulenceSpec turbulence;
  GustSpec gust;
  MetricOptions metrics;
  CompensatorHook compensator;
  void validate() const;
};

// One run's time history at the stick rate (the first run of an experiment
// with --csv).
struct TimeHistory {
  std::vector<double> t, theta_T, theta_D, theta_shown, stick, elevator, gust, theta;
  void resize(std::size_t n);
};

struct RunResult {
  RunMetrics metrics;
  bool pilot_saturated = false;
};

class Simulation {
 public:
  explicit Simulation(const LoopConfig& config);
  // One run; random streams from `seed` (use derive_seed). When `history` is
  // given it is filled (it is resized first: that allocates).
  RunResult run(std::uint64_t seed, TimeHistory* history = nullptr);
  const LoopConfig& config() const { return config_; }
  int tick_hz() const { return tick_hz_; }
  double rmste_shift_s() const { return shift_s_; }
  int samples() const { return n_samples_; }

 private:
  LoopConfig config_;
  int tick_hz_ = 0, n_samples_ = 0;
  long long end_tick_ = 0;
  int div_stick_ = 0, div_tel_ = 0, div_disp_ = 0, div_plant_ = 0;
  std::vector<int> gaps_;  // gap after each event tick of one second's pattern
  std::vector<int> event_ticks_;
  std::vector<unsigned char> event_flags_;  // bit 0 telemetry, 1 display, 2 stick, 3 plant input
  double shift_s_ = 0.0, total_delay_s_ = 0.0, additional_eff_s_ = 0.0;
  int frames_ = 0;
  Plant plant_;
  Pilot pilot_;
  DiscreteTurbulence turbulence_;
  DiscreteForcing forcing_;  // the task's random command, if any
  std::unique_ptr<DisplayStage> stage_;
  DelayLine uplink_, down_alpha_, down_q_, down_theta_, theta_hist_;
  FrameDelay frame_alpha_, frame_q_, frame_theta_;
  std::vector<StepInfo> steps_;
  // Per-run buffers (stick grid).
  std::vector<double> t_, thT_, eT_, eD_, th_;
};

}  // namespace reckon::sim
