#include "studies/study_json.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "common/error.h"
#include "studies/figures.h"
#include "studies/hq_json.h"
#include "studies/json.h"
#include "studies/sensitivity_json.h"
#include "studies/sim_json.h"

namespace reckon::studies {

using nlohmann::json;

namespace {


json crossing_json(const LevelCrossing& c) {
  json j{{"criterion", c.criterion},
         {"level", c.level},
         {"status", c.status},
         {"delay_s", opt(c.delay_s)},
         {"delay_ms", c.delay_s ? json(*c.delay_s * 1000) : json(nullptr)},
         {"bracket_s", {c.bracket_lo_s, c.bracket_hi_s}},
         {"grid_s", {c.grid_lo_s, c.grid_hi_s}},
         {"evaluations", c.evaluations}};
  j["method"] = c.method.empty() ? json(nullptr) : json(c.method);
  return j;
}

std::string ms(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f ms", s * 1000);
  return b;
}

// Why a criterion gives no Level at `delay_s` (its "reasons", or the OCM's error).
std::string no_level_reason(const json& loop, const std::string& criterion, double delay_s) {
  for (const auto& p : loop[criterion])
    if (std::abs(p["delay_s"].get<double>() - delay_s) < 1e-12) {
      if (p.contains("reasons") && p["reasons"].contains("level")) return p["reasons"]["level"].get<std::string>();
      if (p.contains("error")) return p["error"].get<std::string>();
    }
  return "";
}

// One criterion's story for one loop, from its two crossings.
std::string criterion_phrase(const json& loop, const std::string& criterion, double grid_max_s) {
  json c2, c3;
  for (const auto& c : loop["crossings"])
    if (c["criterion"] == criterion) (c["level"] == 2 ? c2 : c3) = c;
  auto at = [](const json& c) { return ms(c["delay_s"].get<double>()); };
  auto no_level = [&](const json& c) {
    const double d = c["grid_s"][1].get<double>();
    const std::string why = no_level_reason(loop, criterion, d);
    return "no Level from " + ms(d) + (why.empty() ? "" : " (" + why + ")");
  };
  const std::string s2 = c2["status"].get<std::string>(), s3 = c3["status"].get<std::string>();
  if (s2 == "undefined") return no_level(c2);
  std::string out;
  if (s2 == "at_zero") {
    if (s3 == "at_zero") return "Level 3 already with no added delay";
    out = "Level 2 already with no added delay";
  } else if (s2 == "found") {
    out = "Level 1 up to " + at(c2);
  } else {
    return "Level 1 over the whole grid (to " + ms(grid_max_s) + ")";
  }
  if (s3 == "found") out += ", Level 3 from " + at(c3);
  else if (s3 == "undefined") out += ", " + no_level(c3);
  else out += ", not Level 3 by " + ms(grid_max_s);
  return out;
}

}  // namespace

std::vector<std::string> study_summary(const json& doc) {
  std::vector<std::string> lines;
  const double grid_max = doc["delays_s"].back().get<double>();
  const std::string cat = doc["category"].get<std::string>();
  // The headline: Neal-Smith, the criterion the thesis found most accurate (Section 3.1.1).
  std::string head = "Neal-Smith (Category " + cat + "), added delay on top of the " + ms(doc["model_delay_s"].get<double>()) +
                     " baseline: ";
  bool first = true;
  for (const auto& l : doc["loops"]) {
    head += (first ? "" : "; ") + l["title"].get<std::string>() + " " + criterion_phrase(l, "neal_smith", grid_max);
    first = false;
  }
  lines.push_back(head + ".");
  for (const auto& l : doc["loops"]) {
    std::string s = l["title"].get<std::string>();
    s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    lines.push_back(s + ": Bandwidth " + criterion_phrase(l, "bandwidth", grid_max) + "; Neal-Smith " +
                    criterion_phrase(l, "neal_smith", grid_max) + "; OCM HQR " + criterion_phrase(l, "ocm", grid_max) + ".");
  }
  if (doc["simulation"].contains("skipped")) {
    lines.push_back("No simulation: " + doc["simulation"]["skipped"].get<std::string>() + ".");
  } else {
    std::string s = "Simulated RMS tracking error (crossover pilot, " + std::to_string(doc["runs"].get<int>()) +
                    " runs per point, 90% CI): ";
    bool any = false;
    for (const auto& l : doc["loops"]) {
      const auto& pts = l["monte_carlo"]["points"];
      if (pts.size() < 1) continue;
      char b[200];
      const auto& a = pts.front()["rmste_deg"];
      const auto& z = pts.back()["rmste_deg"];
      std::snprintf(b, sizeof b, "%s%s %.3f+/-%.3f deg at %s -> %.3f+/-%.3f deg at %s", any ? "; " : "",
                    l["label"].get<std::string>().c_str(), a["mean"].get<double>(), a["ci90"].get<double>(),
                    ms(pts.front()["additional_delay_s"].get<double>()).c_str(), z["mean"].get<double>(),
                    z["ci90"].get<double>(), ms(pts.back()["additional_delay_s"].get<double>()).c_str());
      s += b;
      any = true;
    }
    if (any) lines.push_back(s + ".");
  }
  const json& r = doc["robustness"];
  if (r.contains("spread")) {
    const json& all = r["spread"]["all"];
    char b[300];
    std::snprintf(b, sizeof b,
                  "Robustness of the state predictor at %s (derivatives +/-%.0f%%, literal factors +/-%.0f%%, delay "
                  "+/-%.0f%%): the Bandwidth Level changes in %d and the Neal-Smith Level in %d of %d perturbed cases.",
                  ms(r["delay_s"].get<double>()).c_str(), r["fractions"]["derivative"].get<double>() * 100,
                  r["fractions"]["literal"].get<double>() * 100, r["fractions"]["delay"].get<double>() * 100,
                  all["level_changes"]["bandwidth"].get<int>(), all["level_changes"]["neal_smith"].get<int>(),
                  all["cases"].get<int>());
    lines.push_back(b);
  }
  return lines;
}

json study_json(const StudyResult& st) {
  const StudyOptions& o = st.options;
  json doc{{"study", "reckon study"},
           {"model", st.model_name},
           {"model_delay_s", st.model_delay_s},
           {"category", hq::to_string(o.category)},
           {"delays_s", o.delays_s},
           {"runs", o.runs},
           {"seed", o.seed},
           {"shard", {{"index", o.shard_index}, {"count", o.shard_count}}},
           {"crossing_tolerance_s", o.crossing_tolerance_s}};
  add_sign_keys(doc, st.input_sign);
  const hq::OcmOptions& oo = st.ocm_options;
  doc["assumptions"] = {
      {"bandwidth", "MIL-STD-1797A pitch Bandwidth (thesis 2.4.1, eq. 2.14-2.16), Category " + hq::to_string(o.category) +
                        " Level boundaries (criteria.md 1.3); as `reckon hq bandwidth --category " +
                        hq::to_string(o.category) + "`"},
      {"neal_smith", "Neal-Smith, original form (0.3 s pilot delay, -3 dB droop, thesis 2.4.2, eq. 2.17), Table 2.1 bandwidth "
                     "for Category " + hq::to_string(o.category) + "; as `reckon hq neal-smith --category " +
                     hq::to_string(o.category) + "`"},
      {"ocm", "Optimal Control Model pilot (thesis 2.4.3, eq. 2.18-2.20), HQR graded at Cooper-Harper 3.5 (Level 1/2) and 6.5 "
              "(Level 2/3); as `reckon hq ocm`"},
      {"ocm_parameters", {{"observation_delay_s", oo.observation_delay_s},
                          {"observation_noise_ratio", oo.observation_noise_ratio},
                          {"motor_noise_ratio", oo.motor_noise_ratio},
                          {"neuromuscular_lag_s", oo.neuromuscular_lag_s},
                          {"forcing_bandwidth_rad_s", oo.forcing_bandwidth_rad_s},
                          {"pade_order", oo.pade_order}}},
      {"crossings", "Bracketed between the two grid delays where the Level changes, then refined: Bandwidth and Neal-Smith "
                    "by bisection on the criterion's own Level, OCM by Brent's method on HQR minus the boundary"},
      {"simulation", "crossover pilot (McRuer eq. 2.12, omega_c 1.5 rad/s, 0.25 s delay) flying the synthetic stand-in for "
                     "MIL-STD-1797A task 1A in von Karman turbulence (sigma_w 1 ft/s) with a 4 ft/s gust and telemetry noise; "
                     "added delay in " + st.delay_mode + " mode; as `reckon sweep experiments/LOOP.toml`"},
      {"robustness", "the state predictor (predictor:delay=auto) at the largest added delay, its model perturbed (derivatives, "
                     "literal factors) and its delay wrong, graded by Bandwidth and Neal-Smith; as `reckon design sensitivity`"}};
  json loops = json::array();
  for (const LoopStudy& L : st.loops) {
    json l{{"label", L.label}, {"title", L.title}, {"spec", L.spec.empty() ? json(nullptr) : json(L.spec)},
           {"compensator", L.canonical.empty() ? json(nullptr) : json(L.canonical)}};
    json bw = json::array(), ns = json::array(), oc = json::array();
    for (std::size_t i = 0; i < o.delays_s.size(); ++i) {
      const double d = o.delays_s[i];
      json p = bandwidth_json(L.bandwidth[i]);
      p["delay_s"] = d;
      p["total_delay_s"] = st.model_delay_s + d;
      bw.push_back(p);
      json q = neal_smith_json(L.neal_smith[i]);
      q["delay_s"] = d;
      q["total_delay_s"] = st.model_delay_s + d;
      ns.push_back(q);
      json r = L.ocm[i] ? ocm_json(*L.ocm[i]) : json{{"error", L.ocm_errors[i]}};
      if (L.ocm[i]) r["level"] = hqr_level(L.ocm[i]->hqr);
      r["delay_s"] = d;
      r["total_delay_s"] = st.model_delay_s + d;
      oc.push_back(r);
    }
    l["bandwidth"] = bw;
    l["neal_smith"] = ns;
    l["ocm"] = oc;
    json cr = json::array();
    for (const auto& c : L.crossings) cr.push_back(crossing_json(c));
    l["crossings"] = cr;
    l["bode"] = {{"additional_delay_s", st.history_delay_s}, {"w_rad_s", L.bode.w_rad_s}, {"mag_db", L.bode.mag_db},
                 {"phase_deg", L.bode.phase_deg}};
    if (st.simulation_skipped.empty()) {
      json pts = json::array();
      for (const auto& mp : L.monte_carlo) {
        json p = point_json(mp.result, mp.config);
        p["index"] = mp.delay_index;
        p["study_index"] = mp.index;
        pts.push_back(p);
      }
      l["monte_carlo"] = {{"experiment_file", "experiments/" + L.label + ".toml"}, {"experiment_toml", L.experiment_toml},
                          {"points", pts}};
      l["time_history"] = time_history_json(L.history, st.history_delay_s);
    }
    loops.push_back(l);
  }
  doc["loops"] = loops;
  doc["simulation"] = st.simulation_skipped.empty()
                          ? json{{"runs", o.runs}, {"delay_mode", st.delay_mode}, {"display_hz", st.display_hz}}
                          : json{{"skipped", st.simulation_skipped}};
  if (st.robustness)
    doc["robustness"] = sensitivity_json(st.model_name, st.model_delay_s, st.input_sign, st.robustness_options, *st.robustness);
  else
    doc["robustness"] = {{"skipped", st.robustness_skipped}};
  doc["complete"] = o.shard_count == 1;
  doc["summary"] = study_summary(doc);
  return doc;
}

json merge_study_shards(const std::vector<json>& docs, const std::vector<std::string>& names) {
  if (docs.empty()) throw InputError("FILES", "(none)", "give the study.json of each shard");
  auto header = [](json d) {
    d.erase("shard");
    d.erase("summary");
    d.erase("complete");
    d.erase("missing_points");
    for (auto& l : d["loops"])
      if (l.contains("monte_carlo")) l["monte_carlo"].erase("points");
    return d;
  };
  for (std::size_t k = 0; k < docs.size(); ++k)
    if (!docs[k].is_object() || !docs[k].contains("study") || !docs[k].contains("loops") || !docs[k].contains("shard"))
      throw InputError(names[k], "keys", "is not a `reckon study --json` document (study.json)");
  const json head = header(docs[0]);
  const int count = docs[0]["shard"]["count"].get<int>();
  std::map<std::pair<std::size_t, std::uint64_t>, json> points;
  for (std::size_t k = 0; k < docs.size(); ++k) {
    const json& d = docs[k];
    if (header(d) != head) throw InputError(names[k], "header", "comes from a different study (model, grid, loops, runs or seed)");
    for (std::size_t li = 0; li < d["loops"].size(); ++li) {
      if (!d["loops"][li].contains("monte_carlo")) continue;
      for (const auto& p : d["loops"][li]["monte_carlo"]["points"]) {
        const auto key = std::make_pair(li, p["index"].get<std::uint64_t>());
        if (points.count(key)) throw InputError(names[k], "point " + std::to_string(p["study_index"].get<std::uint64_t>()), "appears in two shards");
        points[key] = p;
      }
    }
  }
  json out = docs[0];
  out["shard"] = {{"index", 0}, {"count", 1}, {"merged_from", count}};
  json missing = json::array();
  for (std::size_t li = 0; li < out["loops"].size(); ++li) {
    if (!out["loops"][li].contains("monte_carlo")) continue;
    json pts = json::array();
    for (std::size_t di = 0; di < out["delays_s"].size(); ++di) {
      const auto it = points.find({li, di});
      if (it != points.end()) pts.push_back(it->second);
      else missing.push_back(li * out["delays_s"].size() + di);
    }
    out["loops"][li]["monte_carlo"]["points"] = pts;
  }
  out["complete"] = missing.empty();
  out["missing_points"] = missing;
  out["summary"] = study_summary(out);
  return out;
}

}  // namespace reckon::studies
