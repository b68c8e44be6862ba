#include "studies/model_source.h"

#include <cctype>
#include <fstream>

#include "airframe/aircraft_toml.h"
#include "airframe/catalogue.h"
#include "common/error.h"
#include "common/json_file.h"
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
nlohmann::json read_json(const std::string& path) {
  return read_json_file("--model", path);
}

// The same system with its first input negated (exact: a sign bit).
lti::StateSpace negate_first_input(const lti::StateSpace& sys) {
  lti::Matrix B = sys.B(), D = sys.D();
  B.col(0) = -B.col(0);
  D.col(0) = -D.col(0);
  lti::StateSpace out(sys.A(), B, sys.C(), D, sys.delay_s());
  out.inputs = sys.inputs;
  out.outputs = sys.outputs;
  out.states = sys.states;
  out.name = sys.name;
  return out;
}
}  // namespace

LoadedModel model_from_json(const nlohmann::json& doc, const std::string& source) {
  LoadedModel out;
  try {
    out.sys = lti::state_space_from_json(doc, source);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--model", source, std::string("bad JSON value: ") + e.what());
  }
  out.name = out.sys.name;
  if (out.sys.n_inputs() < 1 || out.sys.n_outputs() < 1)
    throw InputError("B", source, "the model needs at least one input and one output");
  // The pilot's input is input 1 and the attitude output 1 (make_loop's channel).
  int factor = 1;
  if (doc.is_object() && doc.contains("sign")) {
    const auto& v = doc["sign"];
    if (!v.is_string()) throw InputError("sign", short_json(v), "must be the string \"pilot\" or \"body\"");
    out.input_sign.convention = airframe::parse_sign_convention(v.get<std::string>(), "sign");
    out.input_sign.stated = true;
    factor = out.input_sign.convention == airframe::SignConvention::pilot ? 1 : -1;
  } else {
    factor = airframe::low_frequency_sign(out.sys, "sign");
    out.input_sign.convention = factor > 0 ? airframe::SignConvention::pilot : airframe::SignConvention::body;
  }
  out.input_sign.factor = factor;
  if (factor < 0) out.sys = negate_first_input(out.sys);
  return out;
}

void add_sign_keys(nlohmann::json& doc, const airframe::InputSign& s) {
  doc["input_sign"] = s.factor;
  doc["sign_convention"] = airframe::to_string(s.convention);
  doc["sign_from"] = s.stated ? "file" : "detected";
}

std::string sign_note(const airframe::InputSign& s) {
  if (s.factor > 0) return "";
  const std::string convention = s.convention == airframe::SignConvention::body ? "body axes" : "the pilot's sign";
  return "note: the file's input is in " + convention + " (" +
         (s.stated ? "as it states" : "detected from the low-frequency gain") +
         "); it was negated so that the analysis reads theta per aft stick (input_sign -1)";
}

LoadedModel load_model(const ModelSource& source) {
  if (source.aircraft.empty() && source.model_file.empty())
    throw InputError("model_source", "none", "give one: an aircraft NAME (see 'reckon model list') or a model FILE");
  if (!source.aircraft.empty() && !source.model_file.empty())
    throw InputError("model_source", source.aircraft + " and " + source.model_file, "give one, not both");
  LoadedModel out;
  if (!source.aircraft.empty()) {
    out.aircraft = airframe::load_catalogue_aircraft(source.aircraft);
  } else if (looks_like_json(source.model_file)) {
    if (source.as_written) {
      out.sys = lti::load_state_space_json(source.model_file);
      out.name = out.sys.name;
      return out;
    }
    return model_from_json(read_json(source.model_file), source.model_file);
  } else {
    out.aircraft = airframe::load_aircraft_toml(source.model_file);
  }
  out.input_sign = out.aircraft->input_sign;
  out.sys = out.aircraft->pilot_model();
  out.name = out.aircraft->name;
  if (!out.aircraft->mode.empty()) out.name += ":" + out.aircraft->mode;
  out.sys.name = out.name;
  return out;
}

}  // namespace reckon::studies
