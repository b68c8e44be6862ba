#pragma once
// --aircraft NAME | --model FILE, shared by every analysis command; the
// loading itself is studies::load_model (studies/model_source.h).
#include <CLI/CLI.hpp>
#include <string>

#include "studies/model_source.h"

namespace reckon::cli {

using studies::LoadedModel;

struct ModelOptions {
  std::string aircraft;    // catalogue name, optionally name:mode
  std::string model_file;  // aircraft TOML or state-space JSON
  bool as_written = false;  // studies::ModelSource::as_written
  // Registers both options, mutually exclusive; load_model() reports
  // neither (CLI11 has no "one of" for options).
  void add_to(CLI::App* cmd, bool required = true);
  studies::ModelSource source() const { return {aircraft, model_file, as_written}; }
};

inline LoadedModel load_model(const ModelOptions& opts) { return studies::load_model(opts.source()); }

}  // namespace reckon::cli
