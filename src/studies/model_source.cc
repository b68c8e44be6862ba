#include "studies/model_source.h"

#include <cctype>
#include <fstream>

#include "airframe/aircraft_toml.h"
#include "airframe/catalogue.h"
#include "common/error.h"
#include "lti/model_json.h"

namespace reckon::studies {

namespace {
// A file is JSON by its extension, else by its first character.
bool looks_like_json(const std::string& path) {
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0) return true;
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".toml") == 0) return false;
  std::ifstream in(path);
  char c = 0;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
  }
  return c == '{';
}
}  // namespace

LoadedModel load_model(const ModelSource& source) {
  if (source.aircraft.empty() && source.model_file.empty())
    throw InputError("model_source", "none", "give one: an aircraft NAME (see 'reckon model list') or a model FILE");
  if (!source.aircraft.empty() && !source.model_file.empty())
    throw InputError("model_source", source.aircraft + " and " + source.model_file, "give one, not both");
  LoadedModel out;
  if (!source.aircraft.empty()) {
    out.aircraft = airframe::load_catalogue_aircraft(source.aircraft);
  } else if (looks_like_json(source.model_file)) {
    out.sys = lti::load_state_space_json(source.model_file);
    out.name = out.sys.name;
    return out;
  } else {
    out.aircraft = airframe::load_aircraft_toml(source.model_file);
  }
  out.sys = out.aircraft->pilot_model();
  out.name = out.aircraft->name;
  if (!out.aircraft->mode.empty()) out.name += ":" + out.aircraft->mode;
  out.sys.name = out.name;
  return out;
}

}  // namespace reckon::studies
