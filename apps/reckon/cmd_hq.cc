// reckon hq bandwidth|neal-smith|ocm: handling-qualities prediction with
// time delay (thesis 2.4, 3.1). One JSON point per additional delay.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "hq/bandwidth.h"
#include "hq_input.h"
#include "studies/figures.h"
#include "studies/hq_json.h"

namespace reckon::cli {

void register_reproduce_hq_command(CLI::App& app);  // cmd_reproduce_hq.cc

using nlohmann::json;
using studies::bandwidth_json;
using studies::neal_smith_json;
using studies::ocm_json;

namespace {

// One table cell: the number in `fmt`, or "-" for null.
std::string cell(const json& v, const char* fmt) {
  if (v.is_null()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v.get<double>());
  return buf;
}

// The Bandwidth Level, or the Level at tau_p = 0 marked with a '*'.
std::string level_cell(const json& p) {
  if (p["level"].is_null() && !p["level_at_zero_tau_p"].is_null()) return cell(p["level_at_zero_tau_p"], "%.0f") + "*";
  return cell(p["level"], "%.0f");
}

json header(const HqLoop& loop) {
  json h{{"model", loop.name},
         {"model_delay_s", loop.model_delay_s},
         {"compensator", loop.compensator.empty() ? json(nullptr) : json(loop.compensator)}};
  studies::add_sign_keys(h, loop.input_sign);
  return h;
}

// --plot DIR: the figures of this document (a folder per model when several
// are analysed); their paths go into the JSON under "plots".
void plot_if_asked(const HqInput& in, const HqLoop& loop, json& doc, bool several) {
  if (in.plot_dir.empty()) return;
  const std::filesystem::path dir = several ? std::filesystem::path(in.plot_dir) / loop.name : std::filesystem::path(in.plot_dir);
  json files = json::array();
  for (const auto& f : studies::write_hq_plots(dir, loop, doc)) files.push_back(f.string());
  doc["plots"] = files;
  if (!in.json) std::printf("plots: %zu files in %s\n", files.size(), dir.string().c_str());
}

void print_sign_note(const HqLoop& loop) {
  const std::string note = studies::sign_note(loop.input_sign);
  if (!note.empty()) std::printf("%s\n", note.c_str());
}

void run_bandwidth(const HqInput& in, const studies::ModelSource& src, json* collect, const std::string& category_text) {
  hq::BandwidthOptions opts;
  opts.category = hq::parse_category(category_text);
  const HqLoop loop = make_loop(studies::load_model(src), in.compensator);
  json points = json::array();
  // Without a compensator every delay is the same loop delayed further: one
  // factorisation and one walk serve the sweep (hq::BandwidthSweep). A
  // compensator's view changes with the delay it compensates.
  std::optional<hq::BandwidthSweep> sweep;
  if (loop.compensator.empty()) sweep.emplace(loop.at(0.0), opts);
  for (double d : in.delays()) {
    json p = bandwidth_json(sweep ? sweep->at(d) : hq::bandwidth(loop.at(d), opts));
    p["delay_s"] = d;
    p["total_delay_s"] = loop.model_delay_s + d;
    points.push_back(std::move(p));
  }
  json doc = header(loop);
  doc["criterion"] = "bandwidth";
  doc["category"] = hq::to_string(opts.category);
  doc["points"] = std::move(points);
  plot_if_asked(in, loop, doc, collect != nullptr || in.model_files.size() > 1);
  if (in.json) return collect ? collect->push_back(std::move(doc)) : print_json(doc);
  std::printf("%s, Bandwidth criterion, Category %s\n", loop.name.c_str(), category_text.c_str());
  print_sign_note(loop);
  std::printf("%9s %9s %10s %10s %10s %10s %7s %8s %5s %6s %6s\n", "delay_s", "total_s", "w180", "wbw_phase",
              "wbw_gain", "wbw", "limit", "tau_p_s", "level", "chr_fb", "chr_if");
  for (const auto& p : doc["points"]) {
    std::printf("%9.4f %9.4f %10s %10s %10s %10s %7s %8s %5s %6s %6s\n", p["delay_s"].get<double>(),
                p["total_delay_s"].get<double>(), cell(p["omega_180_rad_s"], "%.4f").c_str(),
                cell(p["omega_bw_phase_rad_s"], "%.4f").c_str(), cell(p["omega_bw_gain_rad_s"], "%.4f").c_str(),
                cell(p["omega_bw_rad_s"], "%.4f").c_str(),
                p["limited_by"].is_null() ? "-" : p["limited_by"].get<std::string>().c_str(),
                cell(p["tau_p_s"], "%.4f").c_str(), level_cell(p).c_str(),
                cell(p["chr_fixed_base"], "%.2f").c_str(), cell(p["chr_inflight"], "%.2f").c_str());
  }
  for (const auto& p : doc["points"])
    if (!p["level_at_zero_tau_p"].is_null()) {
      std::printf("* Level at tau_p = 0 for the measured omega_BW: the phase never reaches -180 deg, so tau_p is undefined\n");
      break;
    }
}

void run_neal_smith(const HqInput& in, const studies::ModelSource& src, json* collect, const std::string& variant, const std::string& category, double bandwidth,
                    double stability_pole, bool relax_2db) {
  hq::NealSmithOptions opts;
  opts.relax_2db = relax_2db;
  opts.stability_pole_rad_s = stability_pole;
  opts.variant = hq::parse_neal_smith_variant(variant);
  opts.category = hq::parse_category(category);
  if (bandwidth != 0.0) opts.bandwidth_rad_s = bandwidth;
  const HqLoop loop = make_loop(studies::load_model(src), in.compensator);
  json points = json::array();
  for (double d : in.delays()) {
    json p = neal_smith_json(hq::neal_smith(loop.at(d), opts));
    p["delay_s"] = d;
    p["total_delay_s"] = loop.model_delay_s + d;
    points.push_back(std::move(p));
  }
  json doc = header(loop);
  doc["criterion"] = "neal-smith";
  doc["variant"] = hq::to_string(opts.variant);
  doc["relax_2db"] = opts.relax_2db;
  doc["points"] = std::move(points);
  plot_if_asked(in, loop, doc, collect != nullptr || in.model_files.size() > 1);
  if (in.json) return collect ? collect->push_back(std::move(doc)) : print_json(doc);
  std::printf("%s, Neal-Smith (%s)\n", loop.name.c_str(), variant.c_str());
  print_sign_note(loop);
  std::printf("%9s %7s %9s %8s %8s %9s %9s %8s %8s %6s %5s\n", "delay_s", "wbw", "Kp", "lead_s", "lag_s", "comp_deg",
              "res_db", "droop_db", "pm_deg", "zeta", "level");
  for (const auto& p : doc["points"])
    std::printf("%9.4f %7.3f %9s %8s %8s %9s %9s %8s %8s %6s %5s\n", p["delay_s"].get<double>(),
                p["bandwidth_rad_s"].get<double>(), cell(p["pilot_gain"], "%.4g").c_str(), cell(p["lead_s"], "%.4f").c_str(),
                cell(p["lag_s"], "%.4f").c_str(), cell(p["compensation_deg"], "%.2f").c_str(),
                cell(p["resonance_db"], "%.2f").c_str(), cell(p["droop_db"], "%.2f").c_str(),
                cell(p["phase_margin_deg"], "%.1f").c_str(), cell(p["closed_loop_damping"], "%.3f").c_str(),
                cell(p["level"], "%.0f").c_str());
}

void run_ocm(const HqInput& in, const studies::ModelSource& src, json* collect) {
  const hq::OcmOptions opts;
  const HqLoop loop = make_loop(studies::load_model(src), in.compensator);
  json points = json::array();
  for (double d : in.delays()) {
    json p = ocm_json(hq::ocm(loop.at(d), opts));
    p["delay_s"] = d;
    p["total_delay_s"] = loop.model_delay_s + d;
    points.push_back(std::move(p));
  }
  json doc = header(loop);
  doc["criterion"] = "ocm";
  doc["parameters"] = {{"observation_delay_s", opts.observation_delay_s},
                       {"observation_noise_ratio", opts.observation_noise_ratio},
                       {"motor_noise_ratio", opts.motor_noise_ratio},
                       {"neuromuscular_lag_s", opts.neuromuscular_lag_s},
                       {"forcing_bandwidth_rad_s", opts.forcing_bandwidth_rad_s},
                       {"pade_order", opts.pade_order}};
  doc["points"] = std::move(points);
  plot_if_asked(in, loop, doc, collect != nullptr || in.model_files.size() > 1);
  if (in.json) return collect ? collect->push_back(std::move(doc)) : print_json(doc);
  std::printf("%s, Optimal Control Model pilot\n", loop.name.c_str());
  print_sign_note(loop);
  std::printf("%9s %9s %9s %9s %10s %8s %6s %8s %8s %5s\n", "delay_s", "cost_J", "rms_err", "rms_u", "wc_rad_s",
              "pm_deg", "hqr", "bs_res", "bs_comp", "bs_lv");
  for (const auto& p : doc["points"])
    std::printf("%9.4f %9.4f %9.4f %9.4f %10s %8s %6.2f %8s %8s %5s\n", p["delay_s"].get<double>(),
                p["cost_J"].get<double>(), p["rms_error"].get<double>(), p["rms_control"].get<double>(),
                cell(p["crossover_rad_s"], "%.4f").c_str(), cell(p["phase_margin_deg"], "%.1f").c_str(),
                p["hqr"].get<double>(), cell(p["bacon_schmidt"]["resonance_db"], "%.2f").c_str(),
                cell(p["bacon_schmidt"]["compensation_deg"], "%.1f").c_str(),
                cell(p["bacon_schmidt"]["level"], "%.0f").c_str());
}

// One model: its document as before. Several (--model repeated): one process
// analyses them in turn; JSON is {"models": [document, ...]}, text the
// tables one after another.
template <class Run>
void for_each_model(const HqInput& in, Run run) {
  const std::vector<studies::ModelSource> sources = in.sources();
  if (sources.size() == 1) return run(sources.front(), nullptr);
  json docs = json::array();
  for (const auto& src : sources) run(src, in.json ? &docs : nullptr);
  if (!in.json) return;
  json out = json::object();
  out["models"] = std::move(docs);  // not json{{...}}: an initializer list copies every model's document
  print_json(out);
}

}  // namespace

void register_hq_commands(CLI::App& app) {
  auto* hq = app.add_subcommand("hq", "handling-qualities prediction with time delay: Bandwidth, Neal-Smith, OCM");
  hq->require_subcommand(1);

  {
    auto* cmd = hq->add_subcommand("bandwidth", "MIL-STD-1797A pitch Bandwidth criterion (thesis 2.4.1, eq. 2.14-2.16)");
    auto in = std::make_shared<HqInput>();
    auto category = std::make_shared<std::string>("A");
    in->add_to(cmd);
    cmd->add_option("--category", *category, "flight-phase category A|B|C (level boundaries)")->default_val("A");
    cmd->callback([in, category] {
      for_each_model(*in, [&](const studies::ModelSource& src, json* c) { run_bandwidth(*in, src, c, *category); });
    });
  }
  {
    auto* cmd = hq->add_subcommand("neal-smith", "Neal-Smith criterion, original or MIL-STD-1797A (thesis 2.4.2, eq. 2.17)");
    auto in = std::make_shared<HqInput>();
    auto variant = std::make_shared<std::string>("original");
    auto category = std::make_shared<std::string>("A");
    auto bandwidth = std::make_shared<double>(0.0);
    auto stability_pole = std::make_shared<double>(hq::NealSmithOptions{}.stability_pole_rad_s);
    auto relax = std::make_shared<bool>(false);
    in->add_to(cmd);
    cmd->add_flag("--relax-2db", *relax,
                  "when the droop rule leaves a resonance below 2 dB, trade droop for resonance up to 2 dB (docs/hq.md)");
    cmd->add_option("--stability-pole", *stability_pole,
                    "pilot roll-off p/(s+p) in the closed-loop stability check, rad/s (thesis 3.2.2; 0: pure pilot)")
        ->default_val(*stability_pole);
    cmd->add_option("--variant", *variant, "original (0.3 s pilot delay) or milstd (0.25 s, (5s+1)/s)")->default_val("original");
    auto* b = cmd->add_option("--bandwidth", *bandwidth, "target bandwidth, rad/s (default: Table 2.1 for the category)");
    auto* c = cmd->add_option("--category", *category, "flight-phase category A|B|C: Table 2.1 bandwidth 3.5/1.5/2.5 rad/s");
    b->excludes(c);
    c->excludes(b);
    cmd->callback([=] {
      if (b->count() > 0 && !(*bandwidth > 0))
        throw InputError("--bandwidth", format_number(*bandwidth), "must be a positive frequency in rad/s");
      for_each_model(*in, [&](const studies::ModelSource& src, json* docs) {
        run_neal_smith(*in, src, docs, *variant, *category, *bandwidth, *stability_pole, *relax);
      });
    });
  }
  {
    auto* cmd = hq->add_subcommand("ocm", "Optimal Control Model pilot, HQR eq. 2.20, Bacon-Schmidt (thesis 2.4.3, 2.4.5)");
    auto in = std::make_shared<HqInput>();
    in->add_to(cmd);
    cmd->callback([in] { for_each_model(*in, [&](const studies::ModelSource& src, json* c) { run_ocm(*in, src, c); }); });
  }
  register_reproduce_hq_command(app);
}

}  // namespace reckon::cli
