#include "lti/model_json.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/json_file.h"

namespace reckon::lti {

namespace {
using nlohmann::json;

std::string short_dump(const json& j) { return short_json(j); }

// A JSON matrix: a list of rows of numbers. A bare number is a 1x1 matrix
// and a flat list of numbers a single row (what people type for SISO C).
Matrix matrix_from_json(const json& j, const std::string& field) {
  if (j.is_number()) return Matrix::Constant(1, 1, j.get<double>());
  if (!j.is_array()) throw InputError(field, short_dump(j), "must be a list of rows of numbers");
  if (j.empty()) return Matrix::Zero(0, 0);
  const bool flat = std::all_of(j.begin(), j.end(), [](const json& e) { return e.is_number(); });
  if (flat) {
    Matrix m(1, static_cast<Eigen::Index>(j.size()));
    for (std::size_t c = 0; c < j.size(); ++c) m(0, static_cast<Eigen::Index>(c)) = j[c].get<double>();
    return m;
  }
  const std::size_t cols = j[0].is_array() ? j[0].size() : 0;
  Matrix m(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(cols));
  for (std::size_t r = 0; r < j.size(); ++r) {
    const std::string rf = field + "[" + std::to_string(r) + "]";
    if (!j[r].is_array()) throw InputError(rf, short_dump(j[r]), "each row must be a list of numbers");
    if (j[r].size() != cols)
      throw InputError(rf, std::to_string(j[r].size()) + " entries", "rows must all have " + std::to_string(cols) + " entries");
    for (std::size_t c = 0; c < cols; ++c) {
      const json& e = j[r][c];
      const std::string ef = field + "[" + std::to_string(r) + "][" + std::to_string(c) + "]";
      // JSON has no NaN/Inf literals; a null or string here is a mistake.
      if (!e.is_number()) throw InputError(ef, short_dump(e), "must be a number");
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = e.get<double>();
    }
  }
  return m;
}

Signal signal_from_name(const std::string& name) {
  // "theta_deg" -> {"theta", "deg"}: the unit is the part after the last '_'
  // when it is a known unit suffix.
  static const char* units[] = {"deg", "rad", "rad_s", "deg_s", "ft", "ft_s", "m", "m_s", "g", "in", "cm", "mil"};
  for (const char* u : units) {
    const std::string suffix = std::string("_") + u;
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return {name.substr(0, name.size() - suffix.size()), u};
  }
  return {name, ""};
}
}  // namespace

StateSpace state_space_from_json(const json& doc, const std::string& source) {
  if (!doc.is_object()) throw InputError(source, short_dump(doc), "a state-space model must be a JSON object");
  for (const char* key : {"A", "B", "C"})
    if (!doc.contains(key)) throw InputError(std::string(key), "missing", "required in " + source);
  const Matrix A = matrix_from_json(doc["A"], "A");
  const Matrix B = matrix_from_json(doc["B"], "B");
  const Matrix C = matrix_from_json(doc["C"], "C");
  Matrix D = doc.contains("D") ? matrix_from_json(doc["D"], "D") : Matrix::Zero(C.rows(), B.cols());
  double delay = 0.0;
  if (doc.contains("delay_s")) {
    if (!doc["delay_s"].is_number()) throw InputError("delay_s", short_dump(doc["delay_s"]), "must be a number");
    delay = doc["delay_s"].get<double>();
  }
  StateSpace sys(A, B, C, D, delay);
  sys.name = doc.value("name", std::filesystem::path(source).stem().string());
  auto names = [&](const char* key, std::vector<Signal>& into) {
    if (!doc.contains(key)) return;
    const json& v = doc[key];
    if (v.is_string() && into.size() == 1) {
      into[0] = signal_from_name(v.get<std::string>());
    } else if (v.is_array() && v.size() == into.size()) {
      for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i].is_string()) into[i] = signal_from_name(v[i].get<std::string>());
    }
  };
  names("input", sys.inputs);
  names("inputs", sys.inputs);
  names("output", sys.outputs);
  names("outputs", sys.outputs);
  names("states", sys.states);
  return sys;
}

StateSpace load_state_space_json(const std::filesystem::path& path) {
  const json doc = read_json_file("--model", path.string());
  try {
    return state_space_from_json(doc, path.string());
  } catch (const json::exception& e) {
    throw InputError("--model", path.string(), std::string("bad JSON value: ") + e.what());
  }
}

json matrix_to_json(const Matrix& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json state_space_to_json(const StateSpace& sys) {
  auto names = [](const std::vector<Signal>& v) {
    json a = json::array();
    for (const auto& s : v) a.push_back(s.unit.empty() ? s.name : s.name + "_" + s.unit);
    return a;
  };
  return {{"name", sys.name},
          {"A", matrix_to_json(sys.A())},
          {"B", matrix_to_json(sys.B())},
          {"C", matrix_to_json(sys.C())},
          {"D", matrix_to_json(sys.D())},
          {"states", names(sys.states)},
          {"inputs", names(sys.inputs)},
          {"outputs", names(sys.outputs)},
          {"delay_s", sys.delay_s()}};
}

}  // namespace reckon::lti
