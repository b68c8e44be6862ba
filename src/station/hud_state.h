#pragma once
// What the pilot's display shows in one frame (thesis Sections 4.2-4.3,
// Figures 4.3-4.9 and 4.16, Appendix C.4.2). The station loop fills it from
// the delayed telemetry, the task and the display law; the renderer only
// draws it. All pitch angles are in radians, nose up positive, measured from
// the horizon (the frame of theta_T and of the telemetered theta).
#include <string>

namespace reckon::station {

// Desired and adequate bands of the MIL-STD-1797A discrete tracking task as
// flown in the thesis (Section 5.1.2): +/- 5 mil and +/- 10 mil about theta_T.
struct TaskBands {
  double desired_rad = 0.005;
  double adequate_rad = 0.010;
  // InputError naming the field unless 0 < desired <= adequate, both finite.
  void validate() const;
};

enum class TrackingScore { desired, adequate, outside };

// The band a tracking error falls in (|error| <= desired, <= adequate, else
// outside). The station scores theta_T - theta_D live, as eq. F.1 does after
// the pass. InputError if the error is not finite.
TrackingScore score_tracking_error(double error_rad, const TaskBands& bands);

struct HudState {
  double theta_D_rad = 0.0;             // delayed aircraft pitch: the boresight's pitch
  double theta_T_rad = 0.0;             // commanded task pitch: the task bars
  double theta_pred_display_rad = 0.0;  // eq. 4.14-4.15: the predicted-pitch steering bar
  bool show_predicted_bar = true;       // off in an uncompensated configuration
  TaskBands bands;
  bool inside_desired = false;   // scored live by the loop (score_tracking_error)
  bool inside_adequate = false;  // true whenever inside_desired is
  bool link_lost = false;        // draws LINK LOST over the frozen picture
  std::string message;           // one line for the pilot ("trim shot", "pass 3"), may be empty

  // InputError naming the field for a non-finite angle, bad bands, or
  // inside_desired without inside_adequate.
  void validate() const;
};

}  // namespace reckon::station
