#pragma once
// Plain structs for the messages the station and the simulated UAV exchange,
// converted to and from the table-driven Message.
#include <cstdint>
#include <string>

#include "link/messages.h"

namespace reckon::link {

struct Heartbeat {
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 6;        // MAV_TYPE_GCS
  std::uint8_t autopilot = 8;   // MAV_AUTOPILOT_INVALID
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 4;  // MAV_STATE_ACTIVE
  std::uint8_t mavlink_version = 3;
};

struct Attitude {
  std::uint32_t time_boot_ms = 0;
  float roll = 0, pitch = 0, yaw = 0;                // rad
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;  // rad/s
};

// Axes normalised to [-1000, 1000]; x is the pitch stick (forward positive).
struct ManualControl {
  std::int16_t x = 0, y = 0, z = 0, r = 0;
  std::uint16_t buttons = 0;
  std::uint8_t target = 0;
};

struct NamedValueFloat {
  std::uint32_t time_boot_ms = 0;
  std::string name;  // at most 10 characters; "AOA" carries angle of attack (rad)
  float value = 0;
};

inline constexpr const char* kAngleOfAttackName = "AOA";

// TIMESYNC (111), both directions of one exchange. A request has tc1 = 0 and
// ts1 = the requester's time; the answer carries tc1 = the responder's time
// and ts1 echoed unchanged, targeted at the requester's sysid/compid. Times
// in ns on each side's own clock (reckon: the monotonic clock, link/clock.h).
struct TimeSync {
  std::int64_t tc1 = 0;  // ns; 0 marks a request
  std::int64_t ts1 = 0;  // ns
  std::uint8_t target_system = 0;     // 0: broadcast
  std::uint8_t target_component = 0;  // 0: broadcast
};

Message to_message(const Heartbeat& h);
Message to_message(const Attitude& a);
Message to_message(const ManualControl& c);
Message to_message(const NamedValueFloat& v);  // throws InputError if name is too long
Message to_message(const TimeSync& t);

// Throw InputError if m is a different message.
Heartbeat to_heartbeat(const Message& m);
Attitude to_attitude(const Message& m);
ManualControl to_manual_control(const Message& m);
NamedValueFloat to_named_value_float(const Message& m);
TimeSync to_timesync(const Message& m);

}  // namespace reckon::link
