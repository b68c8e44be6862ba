#pragma once
// The stick calibration a test team runs once per device (issue 13 item 5,
// docs/station.md "Calibrate the stick"): the pilot holds the stick at
// centre, full aft and full forward; at each, the raw counts are averaged
// over a quarter second. The result is validated (aft and forward on
// opposite sides of the centre) and saved under the device's GUID.
#include <functional>
#include <string>

#include "station/stick_input.h"

namespace reckon::station {

// wait(prompt): tells the pilot what to hold and returns when he holds it
// (the console version waits for Enter). InputError without a device, or
// when the readings cannot be a calibration (naming the field).
StickCalibration calibrate_stick(StickInput& stick, const std::function<void(const std::string& prompt)>& wait,
                                 double dead_zone = 0.03, double average_s = 0.25);

}  // namespace reckon::station
