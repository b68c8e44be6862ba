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
//                       buffer) goes to the compensator
//                       (compensate::DiscreteCompensator), whose output is
//                       shown until the next frame.
//
// Between events the plant is integrated exactly by zero-order hold (all
// its inputs are held), for every distinct gap of the schedule. Events at
// one tick run in the order telemetry, display, stick, plant input.
// Everything is allocated at construction; Simulation::run() does not
// allocate.
//
// With config.link active (link_conditions.h: a time-varying downlink delay,
// dropouts) the telemetry goes through an emulated downlink to a
// link::TelemetryReceiver: the display reads the newest sample that has
// arrived instead of the continuous transport delay, frames without a newer
// sample are stale (the predictor holds its last good state), a silence
// longer than link.link_timeout_s freezes the display ("link lost"), and a
// link::HorizonTracker sets the predictor's horizon (fixed / tracking /
// oracle). These are the objects a real-time station drives (docs/sim.md).
// RMSTE is then adjusted by the delay left between the aircraft and the
// display at each sample: uplink + age of the shown sample - horizon.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "airframe/aircraft.h"
#include "compensate/compensator.h"
#include "link/delay_profile.h"
#include "link/horizon_tracker.h"
#include "link/telemetry_receiver.h"
#include "lti/delayed_system.h"
#include "sim/delay_line.h"
#include "sim/forcing.h"
#include "sim/identification_input.h"
#include "sim/link_conditions.h"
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

// Makes the compensator for a frame period (compensate's discrete face, the
// object the station runs); null = no compensator.
struct CompensatorHook {
  std::string spec;  // for outputs ("none" when absent)
  std::function<std::unique_ptr<compensate::DiscreteCompensator>(double frame_s, double additional_delay_s)> make;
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
  // An identification input (experiment [input]): flown open loop as the
  // stick that commands its elevator (input_stick), in place of any stick
  // (a pilot model's, the open-loop one's, a person's); sets open_loop.
  std::optional<InputDesign> input;
  Task task;
  double duration_s = 0.0;  // 0: the task's duration
  TurbulenceSpec turbulence;
  GustSpec gust;
  MetricOptions metrics;
  CompensatorHook compensator;
  LinkConditions link;  // inactive by default: the fixed-delay loop above
  void validate() const;
};

// One run's time history at the stick rate (the first run of an experiment
// with --csv).
struct TimeHistory {
  std::vector<double> t, theta_T, theta_D, theta_shown, stick, elevator, gust, theta;
  std::vector<double> alpha, q;  // the aircraft's, as theta (for identification from --csv)
  // Normal load factor, g, positive up, change from trim (Plant::
  // normal_load_factor_g) at the sample, with the elevator and gust held
  // over the interval that starts there (the value just after an elevator step).
  std::vector<double> nz;
  // With an active link: the predictor's horizon (0 without a compensator),
  // the age of the shown sample (display time - its time stamp) and 1 while
  // the link is lost.
  std::vector<double> horizon_s, data_age_s, link_lost;
  void resize(std::size_t n);
};

// What a run's link did (active link only).
struct LinkRunStats {
  int frames = 0, stale_frames = 0;  // display frames, those without a newer sample
  int losses = 0;                    // alive -> lost transitions
  double lost_s = 0;                 // time the display showed "link lost"
  // Over the frames after the first sample arrived: the mean predictor
  // horizon, and the RMS of horizon - offset - (age of the shown sample - downlink_s)
  // (compensated runs; 0 without a compensator).
  double horizon_mean_s = 0;
  double horizon_rms_error_s = 0;
  // RMS of theta_T(t) - theta(t - uplink - downlink) over the metrics
  // window: the aircraft against the command with only the fixed 183 ms
  // baseline shifted out, the same yardstick whatever the horizon (RMSTE's
  // shift depends on it).
  double rms_baseline_error_rad = 0;
};

// One display frame as the run shows it, for a real-time driver (the
// station records and draws it). Angles in rad, trim removed.
struct FrameRecord {
  double t_s = 0;
  double theta_T_rad = 0;        // the task command at the latest stick sample
  double theta_D_rad = 0;        // the delayed pitch of the frame
  double theta_pred_rad = 0;     // the prediction before the washout (theta_D without a compensator)
  double theta_shown_rad = 0;    // what the display shows (eq. 4.14-4.15)
  double alpha_D_rad = 0, q_D_rad_s = 0;  // the delayed states the frame carried
  double stick = 0;              // the stick held (the latest stick sample)
  double elevator_rad = 0;       // the plant's elevator now (after limit and dead zone)
  double theta_rad = 0;          // the aircraft's pitch now
  double horizon_s = 0;          // the predictor's horizon (0 without one)
  double data_age_s = 0;         // display time minus the shown sample's time stamp
  double compensator_s = 0;      // wall time of the compensator's step (estimator + predictor)
  bool stale = false, link_lost = false;
};

// A real-time driver of Simulation::run (the station, issue 13): called at
// the run's events. The default methods leave the run exactly as it is
// without an observer, so a pilot model flying through an observer gives
// the batch run's numbers to the last bit.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Before the events at run time t_s (a real-time driver waits here for
  // the wall clock). false ends the run after the samples so far.
  virtual bool before_events(double /*t_s*/) { return true; }
  // The stick flown at sample time t_s; model_stick is the pilot model's
  // (or the open-loop stick's) output on the error shown.
  virtual double stick(double /*t_s*/, double model_stick) { return model_stick; }
  virtual void on_frame(const FrameRecord& /*frame*/) {}
  // Each telemetry sample as the aircraft sends it (sensor noise included).
  virtual void on_telemetry(double /*t_s*/, double /*alpha_rad*/, double /*q_rad_s*/, double /*theta_rad*/) {}
};

struct RunResult {
  RunMetrics metrics;
  bool pilot_saturated = false;
  LinkRunStats link;
};

class Simulation {
 public:
  explicit Simulation(const LoopConfig& config);
  // One run; random streams from `seed` (use derive_seed). When `history` is
  // given it is filled (it is resized first: that allocates).
  // With an observer (a real-time driver) the run calls it at its events;
  // the observer may end the run early (the metrics then cover the samples
  // flown).
  RunResult run(std::uint64_t seed, TimeHistory* history = nullptr, RunObserver* observer = nullptr);
  // The added delay the run applies (N whole frames in frames mode).
  double additional_effective_s() const { return additional_eff_s_; }
  const LoopConfig& config() const { return config_; }
  int tick_hz() const { return tick_hz_; }
  double rmste_shift_s() const { return shift_s_; }
  int samples() const { return n_samples_; }

 private:
  // One telemetry sample: what the aircraft sends (sensor noise included).
  struct Telemetry {
    double alpha_rad = 0, q_rad_s = 0, theta_rad = 0;
  };
  struct InFlight {  // a sample on the emulated downlink
    double sent_s, arrives_s;
    Telemetry sample;
  };
  struct RunState;  // one run's random streams, held values and sums (engine.cc)

  // Construction, in steps.
  void build_schedule();
  void build_link(double duration_s);
  void build_compensator();
  void build_delay_lines();
  void tabulate_task(double duration_s);
  // run(), one step per event of the schedule.
  void begin_run(RunState& s, TimeHistory* h);
  void on_telemetry(RunState& s, double t);
  void on_display(RunState& s, double t);
  void show_delayed_telemetry(RunState& s, double t);  // fixed delay
  void show_received_telemetry(RunState& s, double t);  // active link
  void deliver_arrivals(double t);
  void follow_link_latency(RunState& s, double t);
  void score_horizon(RunState& s, double t);
  bool on_stick(RunState& s, double t, int k);  // false after the last sample
  void on_plant_input(RunState& s, double t);
  struct PlantInput {
    double elevator_cmd_rad, gust_m_s;
  };
  PlantInput plant_input_at(const RunState& s, double t) const;  // what on_plant_input sets at t
  RunResult finish_run(RunState& s);
  // The one call of the compensator's step (its output struct is read here).
  double compensate_frame(const compensate::StationFrame& frame);
  void report_frame(RunState& s, double t, double alpha, double q, bool stale);
  double horizon_now() const { return compensator_ ? horizon_.horizon_s() : 0.0; }

  LoopConfig config_;
  int tick_hz_ = 0, n_samples_ = 0;
  int div_stick_ = 0, div_tel_ = 0, div_disp_ = 0, div_plant_ = 0;
  std::vector<int> gaps_;  // gap after each event tick of one second's pattern
  std::vector<int> gap_steps_;  // the plant's prepared step for each gap
  std::vector<int> event_ticks_;
  std::vector<unsigned char> event_flags_;  // bit 0 telemetry, 1 display, 2 stick, 3 plant input
  double shift_s_ = 0.0, total_delay_s_ = 0.0, additional_eff_s_ = 0.0, down_cont_s_ = 0.0;
  int frames_ = 0;
  Plant plant_;
  Pilot pilot_;
  DiscreteTurbulence turbulence_;
  DiscreteForcing forcing_;  // the task's random command, if any
  std::unique_ptr<compensate::DiscreteCompensator> compensator_;
  compensate::DisplayOutput last_output_;  // the compensator's last frame
  RunObserver* observer_ = nullptr;        // the current run's (null: batch)
  double compensator_s_ = 0;               // its last step's wall time (observed runs)
  DelayLine uplink_, down_alpha_, down_q_, down_theta_, theta_hist_;
  FrameDelay frame_alpha_, frame_q_, frame_theta_;
  std::vector<StepInfo> steps_;
  // Active link (link_conditions.h): the emulated downlink (a ring of
  // samples not yet arrived), the station's receiver and horizon tracker.
  bool link_ = false;
  double fixed_horizon_s_ = 0.0, hist_max_s_ = 0.0;
  link::DelayProfile::Cursor added_;
  std::vector<InFlight> in_flight_;
  std::size_t flight_mask_ = 0, flight_head_ = 0, flight_n_ = 0;
  link::TelemetryReceiver<Telemetry> receiver_;
  link::HorizonTracker horizon_;
  std::vector<double> command_;  // task command at each stick sample (the same every run)
  std::vector<double> gust_;     // discrete gust at each plant-input event (likewise)
  // Per-run buffers (stick grid).
  std::vector<double> t_, thT_, eT_, eD_, th_;
};

}  // namespace reckon::sim
