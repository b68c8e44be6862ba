#include "station/stick_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/json_file.h"

namespace reckon::station {

void StickCalibration::validate() const {
  const auto finite = [](const char* field, double v) {
    if (!std::isfinite(v)) throw InputError(field, format_number(v), "must be finite");
  };
  finite("calibration.centre_counts", centre_counts);
  finite("calibration.aft_counts", aft_counts);
  finite("calibration.forward_counts", forward_counts);
  if (!((aft_counts - centre_counts) * (forward_counts - centre_counts) < 0.0))
    throw InputError("calibration.aft_counts", format_number(aft_counts),
                     "full aft and full forward (" + format_number(forward_counts) +
                         ") must lie on opposite sides of the centre (" + format_number(centre_counts) + ")");
  if (!(dead_zone >= 0.0 && dead_zone <= 0.5))
    throw InputError("calibration.dead_zone", format_number(dead_zone), "must be a fraction of travel in [0, 0.5]");
  if (axis < 0) throw InputError("calibration.axis", std::to_string(axis), "must be a joystick axis index >= 0");
}

double StickCalibration::apply(double raw) const {
  const double aft_side = (raw - centre_counts) / (aft_counts - centre_counts);
  const double v = aft_side >= 0.0 ? std::min(aft_side, 1.0)
                                   : -std::min((raw - centre_counts) / (forward_counts - centre_counts), 1.0);
  const double outside = std::max(0.0, std::fabs(v) - dead_zone) / (1.0 - dead_zone);
  return std::copysign(outside, v);
}

namespace {

using nlohmann::json;

StickCalibration read_entry(const json& j, const std::string& where) {
  StickCalibration c;
  const auto number = [&](const char* key, double& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_number()) throw InputError(where + "." + key, j[key].dump(-1, ' ', false, json::error_handler_t::replace), "must be a number");
    out = j[key].get<double>();
  };
  number("centre_counts", c.centre_counts);
  number("aft_counts", c.aft_counts);
  number("forward_counts", c.forward_counts);
  number("dead_zone", c.dead_zone);
  if (j.contains("axis")) {
    if (!j["axis"].is_number_integer()) throw InputError(where + ".axis", j["axis"].dump(-1, ' ', false, json::error_handler_t::replace), "must be an integer");
    c.axis = j["axis"].get<int>();
  }
  try {
    c.validate();
  } catch (const InputError& e) {
    // Renamed to the file's key: "calibration.dead_zone" -> "<path>: devices.<guid>.dead_zone".
    throw InputError(where + "." + e.field().substr(std::string("calibration.").size()), e.value(), e.why());
  }
  return c;
}

}  // namespace

CalibrationStore::CalibrationStore(std::string path) : path_(std::move(path)) {
  if (!std::filesystem::exists(path_)) return;
  const json doc = read_json_file("--stick-calibration", path_);
  if (!doc.is_object() || !doc.contains("devices") || !doc["devices"].is_object())
    throw InputError(path_ + ": devices", doc.is_object() && doc.contains("devices") ? short_json(doc["devices"]) : "missing",
                     "must be an object of device GUID -> calibration");
  for (const auto& [guid, entry] : doc["devices"].items()) {
    if (!entry.is_object()) throw InputError(path_ + ": devices." + guid, entry.dump(-1, ' ', false, json::error_handler_t::replace), "must be an object");
    const std::string name = entry.contains("name") && entry["name"].is_string() ? entry["name"].get<std::string>() : "";
    devices_[guid] = {name, read_entry(entry, path_ + ": devices." + guid)};
  }
}

std::optional<StickCalibration> CalibrationStore::find(const std::string& guid) const {
  const auto it = devices_.find(guid);
  if (it == devices_.end()) return std::nullopt;
  return it->second.calibration;
}

void CalibrationStore::put(const std::string& guid, const std::string& name, const StickCalibration& calibration) {
  calibration.validate();
  devices_[guid] = {name, calibration};
}

void CalibrationStore::save() const {
  json devices = json::object();
  for (const auto& [guid, e] : devices_) {
    const StickCalibration& c = e.calibration;
    devices[guid] = {{"name", e.name},
                     {"axis", c.axis},
                     {"centre_counts", c.centre_counts},
                     {"aft_counts", c.aft_counts},
                     {"forward_counts", c.forward_counts},
                     {"dead_zone", c.dead_zone}};
  }
  const json doc = {{"version", 1}, {"devices", devices}};
  std::error_code ec;
  const auto folder = std::filesystem::path(path_).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder, ec);
  // Written beside and renamed over, so a crash never leaves half a file.
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << doc.dump(2) << '\n';
    if (!out) throw InputError("calibration file", path_, "cannot be written");
  }
  std::filesystem::rename(tmp, path_, ec);
  if (ec) throw InputError("calibration file", path_, "cannot be written: " + ec.message());
}

std::string CalibrationStore::default_path() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::string(xdg) + "/reckon/sticks.json";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.config/reckon/sticks.json";
  return "sticks.json";
}

}  // namespace reckon::station
