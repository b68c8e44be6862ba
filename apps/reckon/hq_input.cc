#include "hq_input.h"

#include <filesystem>
#include <fstream>

#include "cli_common.h"
#include "common/error.h"
#include "common/limits.h"

namespace reckon::cli {

void HqInput::add_to(CLI::App* cmd) {
  auto* a = cmd->add_option("--aircraft", model.aircraft, "built-in aircraft (reckon model list), optionally NAME:MODE");
  auto* m = cmd->add_option("--model", model_files,
                            "aircraft TOML or state-space JSON file; repeat it to analyse several models in one process");
  auto* l = cmd->add_option("--models", model_list,
                            "a file listing model files, one per line (# comments; relative paths from the list's folder)");
  a->excludes(m);
  m->excludes(a);
  a->excludes(l);
  l->excludes(a);
  auto* d = cmd->add_option("--delay", delay_text, "additional delay on top of the model's own, s");
  auto* ds = cmd->add_option("--delays", delays_text, "additional delays START:STOP:STEP, s");
  d->excludes(ds);
  ds->excludes(d);
  cmd->add_option("--compensator", compensator, "compensator SPEC (e.g. predictor:delay=0.2, leadlag:method=crane,wc=3.5), or tf:num=..;den=.. / ss:FILE.json in series");
  cmd->add_option("--plot", plot_dir, "also draw Bode, Nichols, the criterion's chart and its rating against delay (SVG, PNG) here");
  cmd->add_flag("--json", json, "print one JSON document");
}

std::vector<studies::ModelSource> HqInput::sources() const {
  if (model_files.empty() && model_list.empty()) return {model.source()};
  std::vector<studies::ModelSource> out;
  for (const std::string& f : model_files) out.push_back({model.aircraft, f});
  if (!model_list.empty()) {
    std::ifstream in(model_list);
    if (!in) throw InputError("--models", model_list, "cannot read the list file");
    const std::filesystem::path folder = std::filesystem::path(model_list).parent_path();
    std::string line;
    std::size_t listed = 0;
    while (std::getline(in, line)) {
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos) continue;
      line = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
      const std::filesystem::path p(line);
      out.push_back({model.aircraft, p.is_absolute() ? line : (folder / p).string()});
      ++listed;
    }
    if (listed == 0) throw InputError("--models", model_list, "the list names no model file");
  }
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
