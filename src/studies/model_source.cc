#include "model_input.h"

#include <fstream>

#include "airframe/aircraft_toml.h"
#include "airframe/catalogue.h"
#include "common/error.h"
#include "lti/model_json.h"

namespace reckon::cli {

void ModelOptions::add_to(CLI::App* cmd, bool required) {
  auto* a = cmd->add_option("--aircraft", aircraft, "built-in aircraft (reckon model list), optionally NAME:MODE");
  auto* m = cmd->add_option("--model", model_file, "aircraft TOML or state-space JSON file");
  a->excludes(m);
  m->excludes(a);
  if (required) {
    // CLI11 has no "one of" for options; load_model() reports the error.
  }
}

namespace {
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

LoadedModel load_model(const ModelOptions& opts) {
  if (opts.aircraft.empty() && opts.model_file.empty())
    throw InputError("--aircraft/--model", "none", "give one: --aircraft NAME (see 'reckon model list') or --model FILE");
  LoadedModel out;
  if (!opts.aircraft.empty()) {
    out.aircraft = airframe::load_catalogue_aircraft(opts.aircraft);
  } else if (looks_like_json(opts.model_file)) {
    out.sys = lti::load_state_space_json(opts.model_file);
    out.name = out.sys.name;
    return out;
  } else {
    out.aircraft = airframe::load_aircraft_toml(opts.model_file);
  }
  out.sys = out.aircraft->pilot_model();
  out.name = out.aircraft->name;
  if (!out.aircraft->mode.empty()) out.name += ":" + out.aircraft->mode;
  out.sys.name = out.name;
  return out;
}

}  // namespace reckon::cli
