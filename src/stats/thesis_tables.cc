#include "stats/thesis_tables.h"

#include "common/error.h"

namespace reckon::stats {

const std::vector<DescriptiveTableSpec>& descriptive_tables() {
  static const std::vector<DescriptiveTableSpec> specs = {
      {"F.2", "Baseline maximum additional time delay (ms)", "descriptive_F2_baseline_tau_dmax.csv",
       "f1_max_additional_delay.csv", "tau_d_max_ms", "", Grouping::rp, ""},
      {"F.4", "Baseline PIO rating", "descriptive_F4_baseline_pior.csv", "f3_baseline_processed.csv", "pior",
       "tau_d_ms", Grouping::rp, ""},
      {"F.5", "Baseline Cooper-Harper rating", "descriptive_F5_baseline_chr.csv", "f3_baseline_processed.csv", "chr",
       "tau_d_ms", Grouping::rp, ""},
      {"F.6", "Baseline RMSTE (deg)", "descriptive_F6_baseline_rmste.csv", "f3_baseline_processed.csv", "rmste_deg",
       "tau_d_ms", Grouping::rp, ""},
      {"F.8", "Flying qualities simulator PIO rating", "descriptive_F8_simulator_pior.csv",
       "t5_1_f7_simulator_pior.csv", "pior", "tau_d_ms", Grouping::none, "session"},
      {"F.11", "Predictor PIO rating", "descriptive_F11_predictor_pior.csv", "f9_f10_predictor.csv", "pior",
       "tau_d_ms", Grouping::rp, ""},
      {"F.12", "Predictor Cooper-Harper rating", "descriptive_F12_predictor_chr.csv", "f9_f10_predictor.csv", "chr",
       "tau_d_ms", Grouping::rp, ""},
      {"F.13", "Predictor RMSTE (deg)", "descriptive_F13_predictor_rmste.csv", "f9_f10_predictor.csv", "rmste_deg",
       "tau_d_ms", Grouping::rp, ""},
      {"F.14", "Predictor RMSDE (deg)", "descriptive_F14_predictor_rmsde.csv", "f9_f10_predictor.csv", "rmsde_deg",
       "tau_d_ms", Grouping::rp, ""},
      {"F.16", "Time delay uncertainty PIO rating", "descriptive_F16_delay_uncertainty_pior.csv",
       "f15_delay_uncertainty.csv", "pior", "tau_d_comp_ms", Grouping::rp, ""},
      {"F.17", "Time delay uncertainty Cooper-Harper rating", "descriptive_F17_delay_uncertainty_chr.csv",
       "f15_delay_uncertainty.csv", "chr", "tau_d_comp_ms", Grouping::rp, ""},
      {"F.18", "Time delay uncertainty RMSTE (deg)", "descriptive_F18_delay_uncertainty_rmste.csv",
       "f15_delay_uncertainty.csv", "rmste_deg", "tau_d_comp_ms", Grouping::rp, ""},
      {"F.19", "Time delay uncertainty RMSDE (deg)", "descriptive_F19_delay_uncertainty_rmsde.csv",
       "f15_delay_uncertainty.csv", "rmsde_deg", "tau_d_comp_ms", Grouping::rp, ""},
  };
  return specs;
}

Table load_raw_table(const std::filesystem::path& dir, const std::string& file) {
  Table t = read_table((dir / file).string());
  if (file != "t5_1_f7_simulator_pior.csv") return t;
  const std::size_t status = t.column("status"), pior = t.column("pior");
  Table kept = t;
  kept.rows.clear();
  for (auto row : t.rows) {
    if (row[status] == "session_not_flown") continue;
    if (row[status] == "not_flown_after_pior5") row[pior].assign(1, '5');  // (assign avoids a GCC 12 -Wrestrict false positive)
    kept.rows.push_back(row);
  }
  return kept;
}

const std::vector<ResponseSurfaceSpec>& response_surface_models() {
  // Objective 3, MOP 1 (Table F.20): five main effects and the three
  // second-order interactions of the stability derivatives. "The sub-optimal
  // test matrix blocked on the type of RP": RP type is a block here.
  const std::vector<std::string> aero_factors = {"task:1A/2A/2B", "cm_alpha_pct", "cm_q_pct", "cm_de_pct"};
  const std::vector<std::string> aero_blocks = {"group:Pilot/FTE"};
  const std::vector<std::string> aero_inter = {"cm_alpha_pct*cm_q_pct", "cm_alpha_pct*cm_de_pct", "cm_q_pct*cm_de_pct"};
  // Objective 3, MOP 2 (Table F.15): RP type, task, compensated delay and all
  // their interactions.
  const std::vector<std::string> delay_factors = {"group:Pilot/FTE", "task:1A/2A/2B", "tau_d_comp_ms"};
  const std::vector<std::string> delay_inter = {"group*task", "group*tau_d_comp_ms", "task*tau_d_comp_ms",
                                                "group*task*tau_d_comp_ms"};
  const NaturalUnits cma{"cm_alpha_pct", "Cm_alpha", 0.0005, "1/deg"};  // eq. G.9
  const NaturalUnits cmq{"cm_q_pct", "Cm_q", -24.0, "1/rad"};            // eq. G.10
  static const std::vector<ResponseSurfaceSpec> specs = {
      {"F.3", "f20_aero_sensitivity.csv", "pior", "PIOR = 1.7167 + 2500.0 Cm_alpha", aero_factors, aero_inter, aero_blocks,
       {{"intercept", 1.7167, 4}, {"cm_alpha_pct", 2500.0, 1}}, {cma}},
      {"F.4", "f20_aero_sensitivity.csv", "chr", "CHR = 3.1250 + 2916.7 Cm_alpha", aero_factors, aero_inter, aero_blocks,
       {{"intercept", 3.1250, 4}, {"cm_alpha_pct", 2916.7, 1}}, {cma}},
      {"F.5", "f20_aero_sensitivity.csv", "rmste_deg", "RMSTE = 1.2103 - 0.0450 Cm_q (printed 'C_m_a'; the text says Cm_q)",
       aero_factors, aero_inter, aero_blocks, {{"intercept", 1.2103, 4}, {"cm_q_pct", -0.0450, 4}}, {cmq}},
      {"F.6", "f20_aero_sensitivity.csv", "rmsde_deg", "RMSDE = 0.8517 - 0.0246 Cm_q (printed 'C_m_a'; the text says Cm_q)",
       aero_factors, aero_inter, aero_blocks, {{"intercept", 0.8517, 4}, {"cm_q_pct", -0.0246, 4}}, {cmq}},
      {"F.7", "f15_delay_uncertainty.csv", "pior", "PIOR = 2.8889", delay_factors, delay_inter, {},
       {{"intercept", 2.8889, 4}}, {}},
      {"F.8", "f15_delay_uncertainty.csv", "chr", "CHR = 4.7778 + 0.5556 RP", delay_factors, delay_inter, {},
       {{"intercept", 4.7778, 4}, {"group", 0.5556, 4}}, {}},
      {"F.9", "f15_delay_uncertainty.csv", "rmste_deg", "RMSTE = 2.3596 + 0.2468 RP - .3704 TASK", delay_factors,
       delay_inter, {}, {{"intercept", 2.3596, 4}, {"group", 0.2468, 4}, {"task", -0.3704, 4}}, {}},
      {"F.10", "f15_delay_uncertainty.csv", "rmsde_deg", "RMSTE [sic, RMSDE] = 1.5209 + 0.2332 RP - .3351 TASK",
       delay_factors, delay_inter, {}, {{"intercept", 1.5209, 4}, {"group", 0.2332, 4}, {"task", -0.3351, 4}}, {}},
  };
  return specs;
}

}  // namespace reckon::stats
