#include "station/stick_calibration_procedure.h"

#include "common/error.h"
#include "link/clock.h"

namespace reckon::station {

namespace {
double average_counts(StickInput& stick, double average_s) {
  const double end = link::monotonic_s() + average_s;
  double sum = 0;
  int n = 0;
  do {
    sum += stick.raw_counts();
    ++n;
    link::sleep_until_s(link::monotonic_s() + 0.005);
  } while (link::monotonic_s() < end);
  return sum / n;
}
}  // namespace

StickCalibration calibrate_stick(StickInput& stick, const std::function<void(const std::string& prompt)>& wait,
                                 double dead_zone, double average_s) {
  if (!stick.device_connected()) throw InputError("stick", "(none)", "no joystick or gamepad is connected: " + stick.status());
  StickCalibration c = stick.calibration();
  wait("hold the stick at centre");
  c.centre_counts = average_counts(stick, average_s);
  wait("hold the stick at full aft (pulled back)");
  c.aft_counts = average_counts(stick, average_s);
  wait("hold the stick at full forward (pushed)");
  c.forward_counts = average_counts(stick, average_s);
  c.dead_zone = dead_zone;
  c.validate();  // aft and forward must lie on opposite sides of the centre
  stick.set_calibration(c);
  stick.save_calibration();
  return c;
}

}  // namespace reckon::station
