#include "common/json_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace reckon {

using nlohmann::json;

nlohmann::json parse_json_text(const std::string& field, const std::string& source, const std::string& text) {
  if (text.size() > kMaxInputFileBytes)
    throw InputError(field, source, "is larger than the " + std::to_string(kMaxInputFileBytes >> 20) + " MiB limit for input files");
  // The depth is checked while parsing (the callback sees every open
  // bracket), so a hostile file never builds a tree too deep to print.
  const json::parser_callback_t depth_guard = [&](int depth, json::parse_event_t event, json&) {
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) && depth >= kMaxJsonDepth)
      throw InputError(field, source, "is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return json::parse(text, depth_guard);
  } catch (const json::parse_error& e) {
    // e.byte is where the parser stopped; its what() repeats the text.
    throw InputError(field, source, "malformed JSON at byte " + std::to_string(e.byte));
  } catch (const json::out_of_range&) {
    throw InputError(field, source, "holds a number outside the range of a double (such as 1e999)");
  } catch (const json::exception& e) {
    throw InputError(field, source, "malformed JSON: " + json_error_reason(e));
  }
}

nlohmann::json read_json_file(const std::string& field, const std::string& path) {
  return parse_json_text(field, path, read_input_file(field, path));
}

std::string json_error_reason(const nlohmann::json::exception& e) {
  const std::string what = e.what();
  const auto tag_end = what.find("] ");
  return tag_end == std::string::npos ? what : what.substr(tag_end + 2);
}

namespace {
bool find_non_finite(const json& j, std::string& path) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      const std::size_t at = path.size();
      path += (path.empty() ? "" : ".") + k;
      if (find_non_finite(v, path)) return true;
      path.resize(at);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::size_t at = path.size();
      path += "[" + std::to_string(i) + "]";
      if (find_non_finite(j[i], path)) return true;
      path.resize(at);
    }
  }
  return false;
}

// The same scan without building the path: every printed document takes
// it (for a 40-model sweep the path-building scan was an eighth of the
// command's instructions), the path search only the document that has one.
bool has_non_finite(const json& j) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const json& v : j)
      if (has_non_finite(v)) return true;
  return false;
}
}  // namespace

std::string first_non_finite(const nlohmann::json& doc) {
  if (!has_non_finite(doc)) return "";
  std::string path;
  if (!find_non_finite(doc, path)) return "";
  return path.empty() ? "(the result)" : path;
}

std::string short_json(const nlohmann::json& j, std::size_t max_chars) {
  // Bounded by the depth limit above, so the dump cannot recurse without end.
  std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  return s.size() > max_chars ? s.substr(0, max_chars - 3) + "..." : s;
}

}  // namespace reckon
