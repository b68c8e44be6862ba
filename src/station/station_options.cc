#include "station/station_options.h"

#include <cmath>

#include "common/error.h"

namespace reckon::station {

void StationOptions::validate() const {
  if (!uav.empty() && (!model_file.empty() || !experiment_file.empty()))
    throw InputError("--uav", uav, "flies a remote vehicle: --model and --experiment are for the in-process aircraft");
  if (!model_file.empty() && !experiment_file.empty())
    throw InputError("--experiment", experiment_file, "names its own aircraft: give --model or --experiment, not both");
  if (port < 1 || port > 65535) throw InputError("--port", std::to_string(port), "must be a UDP port in 1..65535");
  if (!(telemetry_hz >= 1 && telemetry_hz <= 1000)) throw InputError("--telemetry-hz", format_number(telemetry_hz), "must be in [1, 1000] Hz");
  if (!pilot.empty() && pilot != "neal-smith" && pilot != "crossover" && pilot != "ocm")
    throw InputError("--pilot", pilot, "must be neal-smith, crossover or ocm");
  if (task != "1A" && task != "1B" && task != "2A" && task != "2B") throw InputError("--task", task, "must be 1A, 1B, 2A or 2B");
  if (!(delay_s >= 0 && delay_s <= 2.0)) throw InputError("--delay", format_number(delay_s), "must be in [0, 2] s");
  if (!(sigma_w_ft_s >= 0 && sigma_w_ft_s <= 100)) throw InputError("--sigma-w", format_number(sigma_w_ft_s), "must be in [0, 100] ft/s");
  if (!(duration_s >= 0 && duration_s <= 24 * 3600.0)) throw InputError("--duration", format_number(duration_s), "must be in [0, 86400] s");
  if (passes < 1 || passes > 1000) throw InputError("--passes", std::to_string(passes), "must be in 1..1000");
  if (display_hz < 10 || display_hz > 240) throw InputError("--rate", std::to_string(display_hz), "must be in 10..240 Hz");
  if (stick_hz < 10 || stick_hz > 1000) throw InputError("--stick-hz", std::to_string(stick_hz), "must be in 10..1000 Hz");
  if (session_pilot < 0 || session_pilot > 9) throw InputError("--rp", std::to_string(session_pilot), "must be a pilot number 1..9");
  if (session_pilot != 0 && session.empty()) throw InputError("--rp", std::to_string(session_pilot), "picks a pilot of a --session");
  if (!input.empty()) {
    if (!pilot.empty()) throw InputError("--input", input, "flies the input with no pilot in the loop: drop --pilot");
    if (!uav.empty()) throw InputError("--input", input, "is flown by the vehicle itself with --uav: give reckon-uav --input");
    if (!experiment_file.empty()) throw InputError("--input", input, "an --experiment gives its own [input]");
  }
  if (headless && pilot.empty() && session.empty() && input.empty()) throw InputError("--pilot", "(none)", "--headless needs a pilot model: neal-smith, crossover or ocm");
  if (pilot_number < 1 || pilot_number > 9) throw InputError("--pilot-number", std::to_string(pilot_number), "must be 1..9");
  if (!(pilot_experience_hours >= 0 && pilot_experience_hours < 1e5))
    throw InputError("--pilot-hours", format_number(pilot_experience_hours), "must be >= 0");
  if (test_point != 0 && (test_point < 1000 || test_point > 9999)) throw InputError("--test-point", std::to_string(test_point), "must be WXYZ, 1000-9999");
  if (conductor_display < 0 || conductor_display > 64)
    throw InputError("--conductor-display", std::to_string(conductor_display), "must be a monitor index 0..64");
  if (!panel_screenshot.empty() && (headless || !conductor_panel))
    throw InputError("--panel-screenshot", panel_screenshot, "needs the conductor's panel (not --headless, not --no-conductor)");
  if (width_px < 64 || width_px > 8192) throw InputError("--width", std::to_string(width_px), "must be 64..8192 px");
  if (height_px < 64 || height_px > 8192) throw InputError("--height", std::to_string(height_px), "must be 64..8192 px");
}

}  // namespace reckon::station
