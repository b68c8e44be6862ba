#include "hq_input.h"

#include "cli_common.h"
#include "common/error.h"
#include "common/limits.h"

namespace reckon::cli {

void HqInput::add_to(CLI::App* cmd) {
  auto* a = cmd->add_option("--aircraft", model.aircraft, "built-in aircraft (reckon model list), optionally NAME:MODE");
  auto* m = cmd->add_option("--model", model_files,
                            "aircraft TOML or state-space JSON file; repeat it to analyse several models in one process");
  a->excludes(m);
  m->excludes(a);
  auto* d = cmd->add_option("--delay", delay_text, "additional delay on top of the model's own, s");
  auto* ds = cmd->add_option("--delays", delays_text, "additional delays START:STOP:STEP, s");
  d->excludes(ds);
  ds->excludes(d);
  cmd->add_option("--compensator", compensator, "compensator SPEC (e.g. predictor:delay=0.2, leadlag:method=crane,wc=3.5), or tf:num=..;den=.. / ss:FILE.json in series");
  cmd->add_option("--plot", plot_dir, "also draw Bode, Nichols, the criterion's chart and its rating against delay (SVG, PNG) here");
  cmd->add_flag("--json", json, "print one JSON document");
}

std::vector<studies::ModelSource> HqInput::sources() const {
  if (model_files.empty()) return {model.source()};
  std::vector<studies::ModelSource> out;
  for (const std::string& f : model_files) out.push_back({model.aircraft, f});
  return out;
}

std::vector<double> HqInput::delays() const {
  std::vector<double> out;
  if (!delay_text.empty()) out.push_back(parse_number("--delay", delay_text));
  else if (!delays_text.empty()) out = parse_range("--delays", delays_text);
  else out.push_back(0.0);
  for (double d : out) check_range(delay_text.empty() ? "--delays" : "--delay", d, limits::delay_s);
  return out;
}

}  // namespace reckon::cli
