#pragma once
// Options shared by the `reckon hq` commands: the model, the delays, the
// compensator. The loop each criterion reads is studies::make_loop
// (studies/hq_loop.h).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "model_input.h"
#include "studies/hq_loop.h"

namespace reckon::cli {

using studies::HqLoop;
using studies::make_loop;

struct HqInput {
  ModelOptions model;                    // --aircraft, and --model when given once
  std::vector<std::string> model_files;  // --model FILE, repeatable
  std::string model_list;                // --models LIST: one model file per line
  std::string delay_text;   // --delay S
  std::string delays_text;  // --delays START:STOP:STEP
  std::string compensator;  // --compensator SPEC
  std::string plot_dir;     // --plot DIR (studies/figures.h)
  bool json = false;

  void add_to(CLI::App* cmd);
  // The additional delays asked for (default: 0). InputError for both/none
  // malformed or negative values.
  std::vector<double> delays() const;
  // One source per --model, then per line of --models (or the --aircraft);
  // load_model() reports neither or both.
  std::vector<studies::ModelSource> sources() const;
};

}  // namespace reckon::cli
