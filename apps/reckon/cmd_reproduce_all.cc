// reckon reproduce all: every reproduction in one report (studies/reproduce_all.h,
// studies/reproduce_report.h); flags and printing only.
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "cli_common.h"
#include "commands.h"
#include "common/output_file.h"
#include "studies/reproduce_all.h"
#include "studies/reproduce_report.h"

namespace reckon::cli {

namespace {

struct Args {
  std::string out = "reckon-reproduce", data_dir;
  int threads = 0;
  bool json = false, quiet = false;
};

void run(const Args& a) {
  const auto start = std::chrono::steady_clock::now();
  // Refuse an --out that cannot be a folder before the work, not after it.
  make_output_folder("--out", a.out);
  studies::ReproduceAllOptions o;
  o.data_dir = a.data_dir;
  o.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.quiet = a.quiet;
  const studies::ReproduceAll r = studies::reproduce_all(o);
  const studies::ReproductionFiles files = studies::write_reproduction(a.out, r);
  if (a.json) return print_json(studies::reproduce_all_json(r));
  std::printf("report: %s\ndata:   %s\n", files.report.string().c_str(), files.json.string().c_str());
  std::printf("%-70s %10s %15s %14s %7s\n", "chapter", "reproduced", "within rounding", "not reproduced", "numbers");
  for (const auto& c : r.summary)
    std::printf("%-70s %10d %15d %14d %7d\n", c.title.c_str(), c.reproduced, c.within_rounding, c.not_reproduced,
                c.total());
  std::printf("Tables 5.2-5.5 with reproduce sim's defaults (%d runs per point); %.1f s in all\n", r.sim_runs,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

void register_reproduce_all_command(CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* c = reproduce_parent(app)->add_subcommand(
      "all", "the whole thesis in one report: Tables A.1-A.2, Chapter 3, Tables 5.2-5.5, Appendix F, published against "
             "ours; writes DIR/report.html and DIR/reproduce.json");
  c->add_option("--out", a->out, "output folder")->default_val(a->out);
  c->add_option("--data-dir", a->data_dir, "folder of the thesis tables (default: the data folder's thesis/)");
  c->add_option("--threads", a->threads, "worker threads for the simulation (default: all cores)");
  c->add_flag("--json", a->json, "print the document (reproduce.json) on stdout");
  c->add_flag("--quiet", a->quiet, "no progress bar on stderr");
  c->callback([a] { run(*a); });
}

}  // namespace reckon::cli
