#include "hq/reproduce.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "common/number.h"

namespace reckon::hq {

namespace {

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("thesis data", path.string(), "cannot be read");
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) {
        out.push_back(cell);
        cell.clear();
      } else if (c != '\r') cell += c;
    }
    out.push_back(cell);
    return out;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line);
    Row r;
    for (std::size_t i = 0; i < header.size(); ++i) r[header[i]] = i < cells.size() ? cells[i] : "";
    rows.push_back(r);
  }
  return rows;
}

std::optional<double> number(const Row& r, const std::string& key) {
  auto it = r.find(key);
  if (it == r.end() || it->second.empty()) return std::nullopt;
  const std::optional<double> v = to_finite_number(it->second);
  if (!v) throw InputError(key, it->second, "not a number in the thesis table");
  return v;
}

struct Flown {
  ReproductionConfig config;
  double delay_s;
  double chr;
  std::string chr_text;  // as printed, for its precision
};

}  // namespace

int chr_level(double chr) { return chr <= 3.5 ? 1 : chr <= 6.5 ? 2 : 3; }

HqReproduction reproduce_hq(const std::filesystem::path& dir) {
  std::vector<Flown> flown;
  // Table 3.1: F-8 DFBW landing, Pitch SAS, Category C (landing, 2.5 rad/s).
  for (const Row& r : read_csv(dir / "t3_1_f8_landing_hqr.csv")) {
    const auto chr = number(r, "hqr_avg");
    if (!chr) continue;
    const std::string task = r.at("task");
    std::string id = "f8-landing-" + std::string(task.find("Offset") != std::string::npos ? "offset-spot"
                                                 : task.find("Spot") != std::string::npos   ? "spot"
                                                                                            : "normal");
    flown.push_back({{id, "3.1", "f8-dfbw-landing:sas", task, Category::C}, *number(r, "tau_d_ms") / 1000, *chr, r.at("hqr_avg")});
  }
  // Table 3.2: F-8 DFBW formation (tracking), Category A, by mode.
  for (const Row& r : read_csv(dir / "t3_2_f8_tracking_hqr.csv")) {
    const auto chr = number(r, "hqr_avg");
    if (!chr) continue;
    const std::string mode = r.at("mode");
    const std::string m = mode == "Pitch SAS" ? "sas" : mode == "Pitch ISAS" ? "isas" : "direct";
    flown.push_back({{"f8-formation-" + m, "3.2", "f8-dfbw-formation:" + m, "formation, " + mode, Category::A},
                     *number(r, "tau_d_ms") / 1000, *chr, r.at("hqr_avg")});
  }
  // Table 3.3: Princeton VRA tracking at 105 KIAS, Category A (as the thesis ran it).
  for (const Row& r : read_csv(dir / "t3_3_vra_tracking_hqr.csv")) {
    const auto chr = number(r, "hqr_avg");
    if (!chr) continue;
    flown.push_back({{"vra-105-tracking", "3.3", "vra-105", "tracking", Category::A}, *number(r, "tau_d_ms") / 1000, *chr, r.at("hqr_avg")});
  }
  // Table 3.4: VRA landing, Category C.
  for (const Row& r : read_csv(dir / "t3_4_vra_landing_hqr.csv")) {
    const auto chr = number(r, "hqr_avg");
    if (!chr) continue;
    const int kias = static_cast<int>(*number(r, "airspeed_kias"));
    const std::string name = "vra-" + std::to_string(kias);
    flown.push_back({{name + "-landing", "3.4", name, r.at("landing") + " landing", Category::C},
                     *number(r, "tau_d_ms") / 1000, *chr, r.at("hqr_avg")});
  }
  // Utility UAV baseline flights: the RP mean CHR of Table F.5 at each planned
  // delay, flown at the mean true additional delay of Table F.3.
  {
    std::map<int, std::pair<double, int>> true_delay;  // planned ms -> (sum, n)
    for (const Row& r : read_csv(dir / "f3_baseline_processed.csv")) {
      const int planned = static_cast<int>(*number(r, "tau_d_ms"));
      auto& acc = true_delay[planned];
      acc.first += *number(r, "tau_d_true_ms");
      acc.second += 1;
    }
    for (const Row& r : read_csv(dir / "descriptive_F5_baseline_chr.csv")) {
      if (r.at("group") != "RP") continue;
      const int planned = static_cast<int>(*number(r, "tau_ms"));
      auto it = true_delay.find(planned);
      const double d_ms = it != true_delay.end() ? it->second.first / it->second.second : planned;
      flown.push_back({{"utility-uav", "F.5", "utility-uav", "MIL-STD-1797A discrete pitch tracking", Category::A},
                       d_ms / 1000, *number(r, "mean"), r.at("mean")});
    }
  }

  HqReproduction out;
  std::map<std::string, lti::StateSpace> plants;
  std::map<std::string, BandwidthSweep> sweeps;
  for (const Flown& f : flown) {
    auto it = plants.find(f.config.aircraft);
    if (it == plants.end())
      it = plants.emplace(f.config.aircraft, airframe::load_catalogue_aircraft(f.config.aircraft).pilot_model()).first;
    const lti::StateSpace& plant = it->second;
    const lti::DelayedSystem sys(plant, f.delay_s);
    ReproductionPoint p;
    p.config = f.config;
    p.delay_s = f.delay_s;
    p.total_delay_s = plant.delay_s() + f.delay_s;
    p.flown_chr = f.chr;
    p.flown_chr_text = f.chr_text;
    // One Bandwidth sweep per aircraft and category serves all its delays.
    const std::string key = f.config.aircraft + "/" + to_string(f.config.category);
    auto sw = sweeps.find(key);
    if (sw == sweeps.end()) {
      BandwidthOptions bo;
      bo.category = f.config.category;
      sw = sweeps.emplace(key, BandwidthSweep(lti::DelayedSystem(plant), bo)).first;
    }
    p.bandwidth = sw->second.at(f.delay_s);
    NealSmithOptions no;
    no.category = f.config.category;
    p.neal_smith = neal_smith(sys, no);
    try {
      p.ocm = ocm(sys);
    } catch (const NumericalError& e) {
      p.ocm_error = e.what();
    }
    out.points.push_back(std::move(p));
  }

  // Summaries.
  auto finish = [](MethodSummary& s, double abs_sum, int n_chr, int agree, int n_level) {
    if (n_chr > 0) s.mae_chr = abs_sum / n_chr;
    s.points = n_level;
    s.level_agreement = n_level > 0 ? static_cast<double>(agree) / n_level : 0.0;
  };
  {
    double abs_sum = 0;
    int n = 0, agree = 0, nl = 0;
    for (const auto& p : out.points) {
      if (p.bandwidth.chr_inflight) {
        abs_sum += std::abs(*p.bandwidth.chr_inflight - p.flown_chr);
        ++n;
      }
      if (p.bandwidth.level) {
        ++nl;
        if (*p.bandwidth.level == chr_level(p.flown_chr)) ++agree;
      }
    }
    finish(out.bandwidth, abs_sum, n, agree, nl);
    out.bandwidth.note = "CHR from eq. 2.16 (in-flight regression); Level from the MIL-STD-1797A chart of the category";
  }
  {
    int agree = 0, nl = 0;
    for (const auto& p : out.points) {
      if (!p.neal_smith.level) continue;
      ++nl;
      if (*p.neal_smith.level == chr_level(p.flown_chr)) ++agree;
    }
    finish(out.neal_smith, 0, 0, agree, nl);
    out.neal_smith.note = "Level only (the criterion gives no CHR): original Neal-Smith, Table 2.1 bandwidth of the category";
  }
  {
    double abs_sum = 0;
    int n = 0, agree = 0;
    for (const auto& p : out.points) {
      if (p.ocm_error) continue;
      abs_sum += std::abs(p.ocm.hqr - p.flown_chr);
      ++n;
      if (chr_level(p.ocm.hqr) == chr_level(p.flown_chr)) ++agree;
    }
    finish(out.ocm, abs_sum, n, agree, n);
    out.ocm.note = "HQR from eq. 2.20 with the default OCM constants (not fitted); Level of that HQR";
  }
  return out;
}

}  // namespace reckon::hq
