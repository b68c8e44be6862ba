#include "airframe/catalogue.h"

#include <algorithm>

#include "airframe/aircraft_toml.h"
#include "common/data_dir.h"
#include "common/error.h"

namespace reckon::airframe {

std::filesystem::path catalogue_dir() { return reckon::data_dir() / "aircraft"; }

std::vector<std::string> catalogue_names() {
  std::vector<std::string> names;
  const auto dir = catalogue_dir();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError("RECKON_DATA_DIR", dir.parent_path().string(), "has no aircraft/ catalogue folder");
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

Aircraft load_catalogue_aircraft(const std::string& name) {
  const auto colon = name.find(':');
  const std::string base = name.substr(0, colon);
  const auto names = catalogue_names();
  if (std::find(names.begin(), names.end(), base) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("aircraft", name, "unknown aircraft; known: " + known);
  }
  Aircraft a = load_aircraft_toml(catalogue_dir() / (base + ".toml"));
  if (colon != std::string::npos) a = a.with_mode(name.substr(colon + 1));
  return a;
}

}  // namespace reckon::airframe
