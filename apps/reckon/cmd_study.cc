// reckon study [merge]: flags and printing; the study is studies/study.h,
// its document studies/study_json.h, its files studies/study_report.h.
#include <cstdio>
#include <fstream>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/progress.h"
#include "hq/category.h"
#include "studies/study.h"
#include "studies/study_json.h"
#include "studies/study_report.h"

namespace reckon::cli {

using nlohmann::json;

namespace {

struct StudyArgs {
  std::string aircraft, model_file, category = "A", delays, compensators, out = "reckon-study", shard = "0/1";
  int runs = 20, threads = 0;
  long long seed = 1;
  bool json = false, quiet = false;
};

// "leadlag,predictor,kalman", or specs separated by '|' when they hold commas.
std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  const char sep = text.find('|') != std::string::npos ? '|' : ',';
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(sep, start), text.size());
    const std::string item = text.substr(start, end - start);
    if (item.empty()) throw InputError("--compensators", "'" + text + "'", "has an empty item");
    out.push_back(item);
    start = end + 1;
  }
  return out;
}

void print_outcome(const json& doc, const studies::StudyFiles& files, bool as_json) {
  if (as_json) return print_json(doc);
  std::printf("report: %s\n", files.report.string().c_str());
  std::printf("data:   %s\n", files.json.string().c_str());
  for (const auto& s : doc["summary"]) std::printf("- %s\n", s.get<std::string>().c_str());
}

void study(const StudyArgs& a) {
  studies::StudyOptions o;
  o.source = {a.aircraft, a.model_file};
  if (a.aircraft.empty() && a.model_file.empty()) o.source.aircraft = "utility-uav";
  o.category = hq::parse_category(a.category);
  if (!a.delays.empty()) o.delays_s = parse_range("--delays", a.delays);
  if (!a.compensators.empty()) o.compensators = split_list(a.compensators);
  o.runs = a.runs;
  if (a.seed < 0) throw InputError("--seed", std::to_string(a.seed), "must be >= 0");
  o.seed = static_cast<std::uint64_t>(a.seed);
  o.threads = a.threads;
  std::tie(o.shard_index, o.shard_count) = parse_shard(a.shard);
  // Both bars exist before the work starts (the callback runs on worker threads).
  ProgressBar criteria("criteria steps", a.quiet), runs("simulated runs", a.quiet);
  o.progress = [&](const std::string& phase, long long done, long long total) {
    (phase == "runs" ? runs : criteria).update(done, total);
  };
  const json doc = studies::study_json(studies::run_study(o));
  print_outcome(doc, studies::write_study(a.out, doc), a.json);
}

void merge(const std::vector<std::string>& files, const std::string& out, bool as_json) {
  std::vector<json> docs;
  for (const std::string& f : files) docs.push_back(read_json_file("FILES", f));
  const json doc = studies::merge_study_shards(docs, files);
  print_outcome(doc, studies::write_study(out, doc), as_json);
}

}  // namespace

void register_study_commands(CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  auto* c = app.add_subcommand(
      "study", "how much delay the aircraft stands and what compensation buys: criteria, Level crossings, simulation, "
               "robustness; writes DIR/report.html and DIR/study.json");
  auto* ac = c->add_option("--aircraft", a->aircraft, "built-in aircraft (reckon model list; default utility-uav)");
  auto* mf = c->add_option("--model", a->model_file, "aircraft TOML or state-space JSON file");
  ac->excludes(mf);
  mf->excludes(ac);
  c->add_option("--category", a->category, "flight-phase category A|B|C (Level boundaries, Neal-Smith bandwidth)")->default_val("A");
  c->add_option("--delays", a->delays, "added delays START:STOP:STEP, s (default: the flight test's 0-200 ms in 33.3 ms frames)");
  c->add_option("--compensators", a->compensators,
                "leadlag,predictor,kalman (default), also velocity, observer; or full specs separated by '|'");
  c->add_option("--runs", a->runs, "Monte Carlo runs per delay point")->default_val(a->runs);
  c->add_option("--seed", a->seed, "Monte Carlo seed")->default_val(a->seed);
  c->add_option("--threads", a->threads, "worker threads (default: all cores)");
  c->add_option("--shard", a->shard, "I/N: run the Monte Carlo points with index % N == I (then study merge)");
  c->add_option("--out", a->out, "output folder")->default_val(a->out);
  c->add_flag("--json", a->json, "print the study document (study.json) on stdout");
  c->add_flag("--quiet", a->quiet, "no progress bar on stderr");
  auto files = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>("reckon-study");
  auto merge_json = std::make_shared<bool>(false);
  auto* m = c->add_subcommand("merge", "join the study.json of each --shard run into the whole study and its report");
  m->add_option("files", *files, "study.json of each shard")->required();
  m->add_option("--out", *merge_out, "output folder")->default_val(*merge_out);
  m->add_flag("--json", *merge_json, "print the merged document");
  m->callback([files, merge_out, merge_json] { merge(*files, *merge_out, *merge_json); });
  c->callback([a, c] {
    if (c->get_subcommands().empty()) study(*a);
  });
}

}  // namespace reckon::cli
