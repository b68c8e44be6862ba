// station/stick_calibration.h, fallback_stick.h and stick_input.h. The SDL
// path is run for real through SDL's virtual joystick (SDL >= 2.0.14): the
// test sets the device's axis, StickInput reads it through SDL's joystick
// and game-controller APIs and applies the calibration.
#include "station/stick_calibration_procedure.h"
#include "station/stick_input.h"

#include <SDL.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "station/fallback_stick.h"

namespace reckon::station {
namespace {

TEST(StickCalibration, EachSideScaledToItsStopThenTheDeadZone) {
  StickCalibration c;
  c.centre_counts = 1000;
  c.aft_counts = 30000;
  c.forward_counts = -28000;
  c.dead_zone = 0.05;
  c.validate();
  // Half of each side's travel (14500 counts either way) is 0.5 before the
  // dead zone, (0.5 - 0.05) / 0.95 = 0.473684 after it.
  EXPECT_NEAR(c.apply(15500), 0.473684, 1e-6);
  EXPECT_NEAR(c.apply(-13500), -0.473684, 1e-6);
  EXPECT_DOUBLE_EQ(c.apply(1000), 0.0);
  EXPECT_DOUBLE_EQ(c.apply(2000), 0.0);   // 0.034 of travel: inside the dead zone
  EXPECT_DOUBLE_EQ(c.apply(30000), 1.0);  // the stops
  EXPECT_DOUBLE_EQ(c.apply(-28000), -1.0);
  EXPECT_DOUBLE_EQ(c.apply(32767), 1.0);  // past them: the stick's own travel limit
  // Continuous at the dead zone's edge: 0.05 + 1e-4 of travel gives 1.05e-4.
  EXPECT_NEAR(c.apply(1000 + (0.05 + 1e-4) * 29000), 1e-4 / 0.95, 1e-12);
}

TEST(StickCalibration, AStickWhoseCountsFallWhenPulledStillReadsAftPositive) {
  StickCalibration c;
  c.centre_counts = 0;
  c.aft_counts = -32768;
  c.forward_counts = 32767;
  c.dead_zone = 0;
  EXPECT_DOUBLE_EQ(c.apply(-16384), 0.5);
  EXPECT_NEAR(c.apply(8000), -8000.0 / 32767.0, 1e-12);
}

TEST(StickCalibration, RefusesStopsOnOneSideAndWideDeadZones) {
  StickCalibration c;
  c.forward_counts = 100;  // aft 32767 and forward 100 both above centre 0
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "calibration.aft_counts");
  }
  c = StickCalibration{};
  c.dead_zone = 0.6;
  EXPECT_THROW(c.validate(), InputError);
}

std::string temp_file(const std::string& name) {
  const std::string path = ::testing::TempDir() + "/reckon_station_" + name;
  std::filesystem::remove(path);
  return path;
}

TEST(CalibrationStore, RoundTripsPerDeviceAndNamesBadFields) {
  const std::string path = temp_file("store.json");
  {
    CalibrationStore store(path);
    EXPECT_FALSE(store.find("abc").has_value());
    StickCalibration c;
    c.centre_counts = -120;
    c.dead_zone = 0.1;
    c.axis = 3;
    store.put("abc", "Test stick", c);
    store.save();
  }
  const CalibrationStore again(path);
  const auto c = again.find("abc");
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->centre_counts, -120);
  EXPECT_EQ(c->dead_zone, 0.1);
  EXPECT_EQ(c->axis, 3);
  EXPECT_EQ(c->aft_counts, 32767);

  std::ofstream(path) << R"({"version": 1, "devices": {"abc": {"dead_zone": 0.7}}})";
  try {
    CalibrationStore bad(path);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), path + ": devices.abc.dead_zone");
    EXPECT_EQ(e.value(), "0.7");
  }
  std::ofstream(path) << "{not json";
  EXPECT_THROW(CalibrationStore{path}, InputError);
}

TEST(KeyboardStick, RampsAtTheSlewRateAndSpringsBack) {
  KeyboardStick k(2.0);
  EXPECT_EQ(k.step(true, false, 10.0), 0.0);  // the first call starts the clock
  EXPECT_NEAR(k.step(true, false, 10.25), 0.5, 1e-12);
  EXPECT_NEAR(k.step(true, false, 11.0), 1.0, 1e-12);  // full aft, held there
  EXPECT_NEAR(k.step(false, false, 11.25), 0.5, 1e-12);  // released: back at 2/s
  EXPECT_NEAR(k.step(false, true, 12.0), -1.0, 1e-12);   // forward key: through centre to full forward
  EXPECT_NEAR(k.step(true, true, 12.1), -0.8, 1e-12);    // both: towards centre
  EXPECT_THROW(KeyboardStick(0.0), InputError);
}

TEST(MouseStick, BelowTheCentreIsAft) {
  EXPECT_NEAR(mouse_stick(384.0 + 0.8 * 384.0, 768.0), 1.0, 1e-12);
  EXPECT_NEAR(mouse_stick(384.0 - 0.4 * 384.0, 768.0), -0.5, 1e-12);
  EXPECT_EQ(mouse_stick(384.0, 768.0), 0.0);
  EXPECT_EQ(mouse_stick(0.0, 768.0), -1.0);
}

// A virtual gamepad attached to SDL for one test.
class VirtualStick : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER), 0) << SDL_GetError();
    attach();
  }
  void TearDown() override {
    detach();
    SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
  }
  void attach() {
    index_ = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, SDL_CONTROLLER_AXIS_MAX,
                                       SDL_CONTROLLER_BUTTON_MAX, 0);
    ASSERT_GE(index_, 0) << SDL_GetError();
    handle_ = SDL_JoystickOpen(index_);
    ASSERT_NE(handle_, nullptr) << SDL_GetError();
  }
  void detach() {
    if (!handle_) return;
    SDL_JoystickClose(handle_);
    handle_ = nullptr;
    SDL_JoystickDetachVirtual(index_);
  }
  void set_pitch_axis(Sint16 counts) { ASSERT_EQ(SDL_JoystickSetVirtualAxis(handle_, 1, counts), 0) << SDL_GetError(); }

  int index_ = -1;
  SDL_Joystick* handle_ = nullptr;
};

TEST_F(VirtualStick, ReadsTheAxisThroughSdlCalibratesSavesAndTrims) {
  StickOptions o;
  o.calibration_path = temp_file("virtual.json");
  o.device_index = index_;
  StickInput stick(o);
  ASSERT_TRUE(stick.device_connected()) << stick.status();
  EXPECT_EQ(stick.source(), StickSource::game_controller) << stick.status();
  EXPECT_EQ(stick.device_guid().size(), 32u);
  EXPECT_NE(stick.status().find("not calibrated"), std::string::npos) << stick.status();

  // Defaults: +/-32767/32768 counts full travel, 3 % dead zone.
  set_pitch_axis(16384);
  StickSample s = stick.sample(1.0);
  EXPECT_EQ(s.raw_counts, 16384);
  EXPECT_NEAR(s.stick, (16384.0 / 32767.0 - 0.03) / 0.97, 1e-9);
  EXPECT_EQ(s.t_s, 1.0);
  set_pitch_axis(-16384);
  EXPECT_NEAR(stick.sample(1.1).stick, -(16384.0 / 32768.0 - 0.03) / 0.97, 1e-9);

  // Calibrate from three shots of the real axis: centre, full aft, full forward.
  StickCalibration c;
  set_pitch_axis(1000);
  c.centre_counts = stick.raw_counts();
  set_pitch_axis(30000);
  c.aft_counts = stick.raw_counts();
  set_pitch_axis(-28000);
  c.forward_counts = stick.raw_counts();
  c.dead_zone = 0.05;
  EXPECT_EQ(c.centre_counts, 1000);
  EXPECT_EQ(c.aft_counts, 30000);
  EXPECT_EQ(c.forward_counts, -28000);
  stick.set_calibration(c);
  set_pitch_axis(15500);
  EXPECT_NEAR(stick.sample(1.2).stick, 0.473684, 1e-6);
  stick.save_calibration();

  // Saved under the device's GUID.
  const auto doc = nlohmann::json::parse(std::ifstream(o.calibration_path));
  ASSERT_TRUE(doc["devices"].contains(stick.device_guid())) << doc.dump();
  EXPECT_EQ(doc["devices"][stick.device_guid()]["aft_counts"], 30000);

  // The trim shot of Appendix C.4.2 records x_s held in trim: 7250 of
  // 29000 counts aft is 0.25, (0.25 - 0.05) / 0.95 = 0.210526.
  set_pitch_axis(8250);
  EXPECT_NEAR(stick.trim_shot(2.0), 0.210526, 1e-6);
  EXPECT_NEAR(stick.trim(), 0.210526, 1e-6);
}

TEST_F(VirtualStick, ASecondStationFindsTheCalibrationOfTheSameDevice) {
  StickOptions o;
  o.calibration_path = temp_file("again.json");
  o.device_index = index_;
  {
    StickInput first(o);
    StickCalibration c;
    c.centre_counts = -2000;
    c.aft_counts = 20000;
    c.forward_counts = -24000;
    c.dead_zone = 0.0;
    first.set_calibration(c);
    first.save_calibration();
  }
  StickInput second(o);
  EXPECT_NE(second.status().find("calibrated"), std::string::npos);
  EXPECT_EQ(second.status().find("not calibrated"), std::string::npos) << second.status();
  set_pitch_axis(9000);  // half of the 22000 aft counts
  EXPECT_NEAR(second.sample(0.0).stick, 0.5, 1e-12);
}

TEST_F(VirtualStick, UnpluggedFallsBackToTheKeyboardAndComesBack) {
  StickOptions o;
  o.calibration_path = temp_file("plug.json");
  o.device_index = index_;
  StickInput stick(o);
  ASSERT_TRUE(stick.device_connected());
  detach();
  StickSample s = stick.sample(5.0);
  EXPECT_FALSE(stick.device_connected());
  EXPECT_EQ(s.source, StickSource::keyboard);
  EXPECT_EQ(s.stick, 0.0);  // no key held
  EXPECT_NE(stick.status().find("unplugged"), std::string::npos) << stick.status();
  EXPECT_THROW(stick.raw_counts(), InputError);

  attach();
  set_pitch_axis(-32768);
  s = stick.sample(5.1);
  EXPECT_TRUE(stick.device_connected()) << stick.status();
  EXPECT_EQ(s.source, StickSource::game_controller);
  EXPECT_DOUBLE_EQ(s.stick, -1.0);
}

TEST(StickInput, WithoutAnyDeviceTheKeyboardStandsIn) {
  StickOptions o;
  o.calibration_path = temp_file("none.json");
  o.device_index = 7;  // no such device on any test machine
  StickInput stick(o);
  EXPECT_FALSE(stick.device_connected());
  EXPECT_EQ(stick.source(), StickSource::keyboard);
  EXPECT_NE(stick.status().find("keyboard"), std::string::npos) << stick.status();
  EXPECT_EQ(stick.sample(0.0).stick, 0.0);
  EXPECT_THROW(stick.save_calibration(), InputError);
  o.device_index = -1;
  EXPECT_THROW(StickInput{o}, InputError);
}

TEST_F(VirtualStick, TheCalibrationProcedureReadsTheThreeStopsAndSavesThem) {
  StickOptions o;
  o.calibration_path = temp_file("procedure.json");
  o.device_index = index_;
  StickInput stick(o);
  ASSERT_TRUE(stick.device_connected()) << stick.status();
  std::vector<std::string> prompts;
  // The pilot moves the stick to what each prompt asks for.
  const StickCalibration c = calibrate_stick(stick, [&](const std::string& prompt) {
    prompts.push_back(prompt);
    set_pitch_axis(prompt.find("centre") != std::string::npos ? -500 : prompt.find("aft") != std::string::npos ? 26000 : -31000);
  }, 0.04, 0.02);
  ASSERT_EQ(prompts.size(), 3u);
  EXPECT_EQ(c.centre_counts, -500);
  EXPECT_EQ(c.aft_counts, 26000);
  EXPECT_EQ(c.forward_counts, -31000);
  EXPECT_EQ(c.dead_zone, 0.04);
  // Halfway aft: (13250 - (-500)) / 26500 = 0.5189; (0.5189 - 0.04) / 0.96.
  set_pitch_axis(12750);
  EXPECT_NEAR(stick.sample(0.0).stick, ((12750.0 + 500.0) / 26500.0 - 0.04) / 0.96, 1e-9);
  const auto doc = nlohmann::json::parse(std::ifstream(o.calibration_path));
  EXPECT_EQ(doc["devices"][stick.device_guid()]["forward_counts"], -31000);
  // A stick that did not move between the stops is refused, naming the field.
  try {
    calibrate_stick(stick, [&](const std::string&) { set_pitch_axis(100); }, 0.03, 0.02);
    ADD_FAILURE() << "a calibration without travel was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("counts"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace reckon::station
