// reckon reproduce hq: the thesis's Chapter 3 predictions (Bandwidth,
// Neal-Smith, OCM) regenerated for the F-8 DFBW, the Princeton VRA and the
// Utility UAV, against the flight-test average ratings. `reproduce` is shared
// with other families: whoever registers first creates it.
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "hq/reproduce.h"
#include "studies/reproduce_hq.h"

namespace reckon::cli {

using nlohmann::json;

namespace {

std::string level_text(const std::optional<int>& l) { return l ? std::to_string(*l) : "-"; }

}  // namespace

void register_reproduce_hq_command(CLI::App& app) {
  auto* cmd = reproduce_parent(app)->add_subcommand(
      "hq", "Chapter 3: Bandwidth, Neal-Smith and OCM predictions against the flight-test ratings");
  auto json_out = std::make_shared<bool>(false);
  auto data = std::make_shared<std::string>();
  auto plot = std::make_shared<std::string>();
  cmd->add_flag("--json", *json_out, "print one JSON document");
  cmd->add_option("--data-dir", *data, "folder of the thesis tables (default: the data folder's thesis/)");
  cmd->add_option("--plot", *plot, "write the Bandwidth and Neal-Smith charts (PNG and SVG) into this folder");
  cmd->callback([=] {
    const std::filesystem::path dir = data->empty() ? reckon::data_dir() / "thesis" : std::filesystem::path(*data);
    const hq::HqReproduction r = hq::reproduce_hq(dir);
    std::vector<std::string> charts;
    if (!plot->empty()) charts = studies::write_hq_reproduction_charts(r, *plot);
    if (*json_out) {
      json doc = studies::hq_reproduction_json(r);
      if (!charts.empty()) doc["charts"] = charts;
      return print_json(doc);
    }
    std::printf("%-24s %5s %7s %6s | %4s %6s %6s | %4s %7s %6s | %6s %6s\n", "config", "table", "delay_s", "flown",
                "BW_L", "BW_chr", "err", "NS_L", "comp", "res_db", "OCM", "err");
    for (const auto& p : r.points) {
      const auto& b = p.bandwidth;
      const auto& n = p.neal_smith;
      std::printf("%-24s %5s %7.3f %6.2f | %4s %6s %6s | %4s %7s %6s | %6s %6s\n", p.config.id.c_str(),
                  p.config.table.c_str(), p.delay_s, p.flown_chr, level_text(b.level).c_str(),
                  b.chr_inflight ? std::to_string(*b.chr_inflight).substr(0, 5).c_str() : "-",
                  b.chr_inflight ? std::to_string(*b.chr_inflight - p.flown_chr).substr(0, 5).c_str() : "-",
                  level_text(n.level).c_str(),
                  n.compensation_deg ? std::to_string(*n.compensation_deg).substr(0, 6).c_str() : "-",
                  n.resonance_db ? std::to_string(*n.resonance_db).substr(0, 5).c_str() : "-",
                  p.ocm_error ? "-" : std::to_string(p.ocm.hqr).substr(0, 5).c_str(),
                  p.ocm_error ? "-" : std::to_string(p.ocm.hqr - p.flown_chr).substr(0, 5).c_str());
    }
    auto line = [](const char* name, const hq::MethodSummary& s) {
      std::printf("%-11s mean |predicted - flown CHR| = %s, flown rating in predicted Level: %.0f %% of %d points (%s)\n",
                  name, s.mae_chr ? std::to_string(*s.mae_chr).substr(0, 5).c_str() : "n/a", 100 * s.level_agreement,
                  s.points, s.note.c_str());
    };
    line("bandwidth", r.bandwidth);
    line("neal-smith", r.neal_smith);
    line("ocm", r.ocm);
    for (const auto& f : charts) std::printf("wrote %s\n", f.c_str());
  });
}

}  // namespace reckon::cli
