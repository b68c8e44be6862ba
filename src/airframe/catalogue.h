#pragma once
// The built-in aircraft catalogue: one TOML file per aircraft in
// reckon::data_dir()/"aircraft" (data/aircraft in the repository).
#include <filesystem>
#include <string>
#include <vector>

#include "airframe/aircraft.h"

namespace reckon::airframe {

std::filesystem::path catalogue_dir();
// Sorted names (file stems), e.g. "f8-dfbw-landing", "utility-uav".
std::vector<std::string> catalogue_names();
// `name` or `name:mode` (e.g. "f8-dfbw-landing:isas"). Unknown name ->
// InputError listing the known names; unknown mode -> InputError listing the
// aircraft's modes.
Aircraft load_catalogue_aircraft(const std::string& name);

}  // namespace reckon::airframe
