#include "studies/reproduce_hq.h"

#include <algorithm>
#include <map>

#include "hq/charts.h"
#include "studies/hq_json.h"
#include "studies/json.h"

namespace reckon::studies {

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

}  // namespace

json hq_reproduction_json(const hq::HqReproduction& r) {
  json points = json::array();
  for (const auto& p : r.points) points.push_back(point_json(p));
  return json{{"points", points},
              {"summary", {{"bandwidth", summary_json(r.bandwidth)},
                           {"neal_smith", summary_json(r.neal_smith)},
                           {"ocm", summary_json(r.ocm)}}}};
}

std::vector<std::string> write_hq_reproduction_charts(const hq::HqReproduction& r, const std::string& dir) {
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

}  // namespace reckon::studies
