// reckon reproduce hq: the thesis's Chapter 3 predictions (Bandwidth,
// Neal-Smith, OCM) regenerated for the F-8 DFBW, the Princeton VRA and the
// Utility UAV, against the flight-test average ratings. `reproduce` is shared
// with other families: whoever registers first creates it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "hq/charts.h"
#include "hq/reproduce.h"
#include "hq_json.h"

namespace reckon::cli {

using nlohmann::json;

namespace {

json summary_json(const hq::MethodSummary& s) {
  return json{{"mae_chr", opt(s.mae_chr)}, {"level_agreement", s.level_agreement}, {"points", s.points}, {"note", s.note}};
}

json point_json(const hq::ReproductionPoint& p) {
  const int flown_level = hq::chr_level(p.flown_chr);
  json bw = bandwidth_json(p.bandwidth);
  bw["error_chr"] = p.bandwidth.chr_inflight ? json(*p.bandwidth.chr_inflight - p.flown_chr) : json(nullptr);
  bw["level_match"] = p.bandwidth.level ? json(*p.bandwidth.level == flown_level) : json(nullptr);
  json ns = neal_smith_json(p.neal_smith);
  ns["level_match"] = p.neal_smith.level ? json(*p.neal_smith.level == flown_level) : json(nullptr);
  json oc;
  if (p.ocm_error) {
    oc = json{{"hqr", nullptr}, {"error_chr", nullptr}, {"level_match", nullptr}, {"reason", *p.ocm_error}};
  } else {
    oc = ocm_json(p.ocm);
    oc["error_chr"] = p.ocm.hqr - p.flown_chr;
    oc["level"] = hq::chr_level(p.ocm.hqr);
    oc["level_match"] = hq::chr_level(p.ocm.hqr) == flown_level;
  }
  return json{{"config", p.config.id},        {"table", p.config.table},
              {"aircraft", p.config.aircraft}, {"task", p.config.task},
              {"category", hq::to_string(p.config.category)},
              {"delay_s", p.delay_s},          {"total_delay_s", p.total_delay_s},
              {"flown_chr", p.flown_chr},      {"flown_level", flown_level},
              {"bandwidth", bw},               {"neal_smith", ns},
              {"ocm", oc}};
}

std::vector<std::string> write_charts(const hq::HqReproduction& r, const std::string& dir) {
  std::vector<std::string> files;
  for (hq::Category cat : {hq::Category::A, hq::Category::C}) {
    std::map<std::string, hq::ChartTrace> bw, ns;
    std::vector<std::string> order;
    for (const auto& p : r.points) {
      if (p.config.category != cat) continue;
      if (std::find(order.begin(), order.end(), p.config.id) == order.end()) order.push_back(p.config.id);
      if (p.bandwidth.omega_bw_rad_s && p.bandwidth.tau_p_s) {
        auto& t = bw[p.config.id];
        t.label = p.config.id;
        t.x.push_back(*p.bandwidth.omega_bw_rad_s);
        t.y.push_back(*p.bandwidth.tau_p_s);
        t.delay_s.push_back(p.delay_s);
      }
      if (p.neal_smith.compensation_deg && p.neal_smith.resonance_db) {
        auto& t = ns[p.config.id];
        t.label = p.config.id;
        t.x.push_back(*p.neal_smith.compensation_deg);
        t.y.push_back(*p.neal_smith.resonance_db);
        t.delay_s.push_back(p.delay_s);
      }
    }
    std::vector<hq::ChartTrace> bw_traces, ns_traces;
    for (const auto& id : order) {
      if (bw.count(id)) bw_traces.push_back(bw[id]);
      if (ns.count(id)) ns_traces.push_back(ns[id]);
    }
    const std::string c = hq::to_string(cat);
    for (const auto& f : hq::write_bandwidth_chart(dir, "bandwidth_cat_" + c, "Bandwidth criterion across delay", cat, bw_traces))
      files.push_back(f.string());
    for (const auto& f : hq::write_neal_smith_chart(dir, "neal_smith_cat_" + c, "Neal-Smith across delay",
                                                    hq::neal_smith_boundaries_old(), ns_traces))
      files.push_back(f.string());
  }
  return files;
}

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
    if (!plot->empty()) charts = write_charts(r, *plot);
    if (*json_out) {
      json points = json::array();
      for (const auto& p : r.points) points.push_back(point_json(p));
      json doc{{"points", points},
               {"summary", {{"bandwidth", summary_json(r.bandwidth)},
                            {"neal_smith", summary_json(r.neal_smith)},
                            {"ocm", summary_json(r.ocm)}}}};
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
