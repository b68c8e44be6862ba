#include "link/typed_messages.h"

#include "common/error.h"

namespace reckon::link {
namespace {

void require(const Message& m, std::string_view name) {
  if (m.def->name != name)
    throw InputError("message", std::string(m.def->name), "expected " + std::string(name));
}

template <class T>
T as(const Message& m, std::string_view field) {
  return static_cast<T>(m.get(field));
}

// Integers exactly (int64 does not survive a double).
std::int64_t integer(const Message& m, std::string_view field) { return m.read_integer(*m.def->field(field)); }
void set_integer(Message& m, std::string_view field, std::int64_t v) { m.write_integer(*m.def->field(field), v); }

}  // namespace

Message to_message(const Heartbeat& h) {
  Message m("HEARTBEAT");
  m.set("custom_mode", h.custom_mode);
  m.set("type", h.type);
  m.set("autopilot", h.autopilot);
  m.set("base_mode", h.base_mode);
  m.set("system_status", h.system_status);
  m.set("mavlink_version", h.mavlink_version);
  return m;
}

Message to_message(const Attitude& a) {
  Message m("ATTITUDE");
  m.set("time_boot_ms", a.time_boot_ms);
  m.set("roll", a.roll);
  m.set("pitch", a.pitch);
  m.set("yaw", a.yaw);
  m.set("rollspeed", a.rollspeed);
  m.set("pitchspeed", a.pitchspeed);
  m.set("yawspeed", a.yawspeed);
  return m;
}

Message to_message(const ManualControl& c) {
  Message m("MANUAL_CONTROL");
  m.set("x", c.x);
  m.set("y", c.y);
  m.set("z", c.z);
  m.set("r", c.r);
  m.set("buttons", c.buttons);
  m.set("target", c.target);
  return m;
}

Message to_message(const NamedValueFloat& v) {
  Message m("NAMED_VALUE_FLOAT");
  m.set("time_boot_ms", v.time_boot_ms);
  m.set_text("name", v.name);
  m.set("value", v.value);
  return m;
}

Message to_message(const TimeSync& t) {
  Message m("TIMESYNC");
  set_integer(m, "tc1", t.tc1);
  set_integer(m, "ts1", t.ts1);
  set_integer(m, "target_system", t.target_system);
  set_integer(m, "target_component", t.target_component);
  return m;
}

Heartbeat to_heartbeat(const Message& m) {
  require(m, "HEARTBEAT");
  return {as<std::uint32_t>(m, "custom_mode"), as<std::uint8_t>(m, "type"), as<std::uint8_t>(m, "autopilot"),
          as<std::uint8_t>(m, "base_mode"), as<std::uint8_t>(m, "system_status"),
          as<std::uint8_t>(m, "mavlink_version")};
}

Attitude to_attitude(const Message& m) {
  require(m, "ATTITUDE");
  return {as<std::uint32_t>(m, "time_boot_ms"), as<float>(m, "roll"),      as<float>(m, "pitch"),
          as<float>(m, "yaw"),                  as<float>(m, "rollspeed"), as<float>(m, "pitchspeed"),
          as<float>(m, "yawspeed")};
}

ManualControl to_manual_control(const Message& m) {
  require(m, "MANUAL_CONTROL");
  return {as<std::int16_t>(m, "x"),        as<std::int16_t>(m, "y"),      as<std::int16_t>(m, "z"),
          as<std::int16_t>(m, "r"),        as<std::uint16_t>(m, "buttons"), as<std::uint8_t>(m, "target")};
}

NamedValueFloat to_named_value_float(const Message& m) {
  require(m, "NAMED_VALUE_FLOAT");
  return {as<std::uint32_t>(m, "time_boot_ms"), m.get_text("name"), as<float>(m, "value")};
}

TimeSync to_timesync(const Message& m) {
  require(m, "TIMESYNC");
  return {integer(m, "tc1"), integer(m, "ts1"), static_cast<std::uint8_t>(integer(m, "target_system")),
          static_cast<std::uint8_t>(integer(m, "target_component"))};
}

}  // namespace reckon::link
