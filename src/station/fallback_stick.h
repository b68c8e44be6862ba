#pragma once
// Stick stand-ins for a station without a joystick (issue 13 item 5), pure
// so their laws are tested without a keyboard:
//
//  Keyboard: holding the aft key (Down arrow, as in flight simulators: pull
//  back) moves the stick aft at slew_per_s, the forward key (Up arrow)
//  forward; released, it returns to centre at the same rate, as a sprung
//  stick does. A ramp rather than a jump, so a pitch capture can be flown.
//
//  Mouse: the pointer's height in the window. Below the centre is aft (the
//  mouse drawn towards the pilot); full_travel_fraction of the half-height
//  is full travel.
namespace reckon::station {

class KeyboardStick {
 public:
  explicit KeyboardStick(double slew_per_s = 2.0);  // InputError unless > 0 and finite
  // Advances to time now_s with the keys as they are; returns x_s in [-1, 1].
  double step(bool aft_held, bool forward_held, double now_s);
  double value() const { return value_; }
  void reset() { value_ = 0.0; started_ = false; }

 private:
  double slew_per_s_;
  double value_ = 0.0;
  double last_s_ = 0.0;
  bool started_ = false;
};

// x_s for a pointer at row y_px of a window height_px high.
double mouse_stick(double y_px, double height_px, double full_travel_fraction = 0.8);

}  // namespace reckon::station
