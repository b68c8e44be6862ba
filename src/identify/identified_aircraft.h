#pragma once
// An identified aircraft as a TOML file the rest of reckon reads (the
// predictor, every criterion): the starting aircraft's file with its
// [stability_derivatives] replaced by the estimates (per radian, body
// axes, so `sign = "body"`), a new name, and what was estimated with its
// Cramer-Rao bounds in [meta] (readers ignore it).
#include <filesystem>
#include <string>

#include "identify/output_error.h"

namespace reckon::identify {

// source_toml: the file the starting aircraft came from. InputError when it
// cannot be read or parsed.
std::string identified_aircraft_toml(const std::filesystem::path& source_toml, const OutputErrorResult& result,
                                     const std::string& name, const std::string& data_source);

}  // namespace reckon::identify
