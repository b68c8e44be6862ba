#pragma once
// Aircraft TOML files (data/aircraft/*.toml; format in docs/airframe.md).
// Every numeric field carries its unit in its name (airspeed_ft_s,
// Cm_alpha_per_deg, delay_s); each quantity may be given in any of the units
// listed in docs/airframe.md and is converted to SI/radians on reading.
// Keys the reader does not know are ignored.
#include <filesystem>
#include <string>
#include <string_view>

#include "airframe/aircraft.h"

namespace reckon::airframe {

// Throws InputError(field, value, why) for malformed TOML (field = the file,
// value = line:column), a missing or doubly given field, a wrong type, NaN or
// Inf, non-positive mass/inertia/area/chord/airspeed/dynamic pressure, a
// negative delay or deadband, or an unknown default_mode.
Aircraft parse_aircraft_toml(std::string_view text, const std::string& source_name);
Aircraft load_aircraft_toml(const std::filesystem::path& path);

}  // namespace reckon::airframe
