#include "model_input.h"

namespace reckon::cli {

void ModelOptions::add_to(CLI::App* cmd, bool /*required*/) {
  auto* a = cmd->add_option("--aircraft", aircraft, "built-in aircraft (reckon model list), optionally NAME:MODE");
  auto* m = cmd->add_option("--model", model_file, "aircraft TOML or state-space JSON file");
  a->excludes(m);
  m->excludes(a);
}

}  // namespace reckon::cli
