#pragma once
// The state-space JSON of DESIGN.md:
//   {"name", "A", "B", "C", "D", "input", "output", "delay_s", "states"}
// Readers ignore keys they do not know.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "lti/state_space.h"

namespace reckon::lti {

// Throws InputError naming the field (e.g. "A[1]" for a ragged row, "D"
// for a shape mismatch, "delay_s" for a negative delay).
StateSpace state_space_from_json(const nlohmann::json& doc, const std::string& source);
StateSpace load_state_space_json(const std::filesystem::path& path);
nlohmann::json matrix_to_json(const Matrix& m);
nlohmann::json state_space_to_json(const StateSpace& sys);

}  // namespace reckon::lti
