// Response-surface regression: exact textbook fits, coding, selection, and
// the thesis's models F.7-F.10 (Table F.15).
#include "stats/rsm.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "stats/csv.h"
#include "stats/thesis_tables.h"

namespace reckon::stats {
namespace {

const std::filesystem::path kThesis = RECKON_THESIS_DATA_DIR;

TEST(LeastSquares, RecoversAnExactLine) {
  Eigen::MatrixXd X(4, 2);
  X << 1, 0, 1, 1, 1, 2, 1, 3;
  Eigen::VectorXd y(4);
  y << 1, 3, 5, 7;
  const LinearFit f = least_squares(X, y, {"intercept", "x"});
  EXPECT_NEAR(f.terms[0].coefficient, 1.0, 1e-12);
  EXPECT_NEAR(f.terms[1].coefficient, 2.0, 1e-12);
  EXPECT_NEAR(*f.r_squared, 1.0, 1e-12);
  EXPECT_FALSE(f.terms[1].p_value.has_value());  // zero residual: no p
}

TEST(LeastSquares, TermStatisticsOfASimpleRegression) {
  // x = 1..5, y = 2, 4, 5, 4, 5: slope 0.6, intercept 2.2, SSE 2.4, s^2 = 0.8,
  // se(slope) = sqrt(0.8 / 10) = 0.28284271, t = 2.12132034, df 3.
  Eigen::MatrixXd X(5, 2);
  X << 1, 1, 1, 2, 1, 3, 1, 4, 1, 5;
  Eigen::VectorXd y(5);
  y << 2, 4, 5, 4, 5;
  const LinearFit f = least_squares(X, y, {"intercept", "x"});
  EXPECT_NEAR(f.terms[1].coefficient, 0.6, 1e-12);
  EXPECT_NEAR(f.terms[0].coefficient, 2.2, 1e-12);
  EXPECT_NEAR(f.sse, 2.4, 1e-12);
  EXPECT_NEAR(*f.terms[1].std_error, 0.2828427125, 1e-9);
  EXPECT_NEAR(*f.terms[1].t, 2.1213203436, 1e-9);
  EXPECT_EQ(f.residual_df, 3);
  EXPECT_NEAR(*f.terms[1].p_value, 0.1240270, 1e-6);  // Octave betainc(3/(3+4.5), 1.5, 0.5)
}

TEST(LeastSquares, AliasedTermsAreRefused) {
  Eigen::MatrixXd X(3, 3);
  X << 1, 1, 2, 1, 2, 4, 1, 3, 6;
  EXPECT_THROW(least_squares(X, Eigen::Vector3d(1, 2, 3), {"i", "a", "b"}), NumericalError);
}

TEST(Rsm, CodesNumericAndTextFactorsOnMinusOneToOne) {
  const Table t = parse_csv("y,x,g\n1,67,A\n2,100,B\n3,133,C\n4,100,A\n", "inline");
  RsmOptions o;
  o.factors = {parse_factor("x"), parse_factor("g:C/B/A")};
  o.select = false;
  const RsmResult r = fit_response_surface(t, "y", o);
  EXPECT_DOUBLE_EQ(r.codings[0].centre, 100);
  EXPECT_DOUBLE_EQ(r.codings[0].half_range, 33);
  EXPECT_EQ(r.codings[1].levels, (std::vector<std::string>{"C", "B", "A"}));
  EXPECT_DOUBLE_EQ(r.codings[1].code("A", t, 0), 1.0);
  EXPECT_DOUBLE_EQ(r.codings[1].code("B", t, 1), 0.0);
}

TEST(Rsm, ThesisModelsF9AndF10ReproduceInCodedUnits) {
  // RP type Pilot = -1, FTE = +1; TASK 1A = -1, 2A = 0, 2B = +1.
  const Table t = load_raw_table(kThesis, "f15_delay_uncertainty.csv");
  RsmOptions o;
  o.factors = {parse_factor("group:Pilot/FTE"), parse_factor("task:1A/2A/2B")};
  o.select = false;
  const RsmResult te = fit_response_surface(t, "rmste_deg", o);
  EXPECT_NEAR(te.full.terms[0].coefficient, 2.3596, 5e-5);
  EXPECT_NEAR(te.full.terms[1].coefficient, 0.2468, 5e-5);
  EXPECT_NEAR(te.full.terms[2].coefficient, -0.3704, 5e-5);
  const RsmResult de = fit_response_surface(t, "rmsde_deg", o);
  EXPECT_NEAR(de.full.terms[0].coefficient, 1.5209, 5e-5);
  EXPECT_NEAR(de.full.terms[1].coefficient, 0.2332, 5e-5);
  EXPECT_NEAR(de.full.terms[2].coefficient, -0.3351, 5e-5);
}

TEST(Rsm, ForwardSelectionFindsTheThesisBestModelsF7ToF10) {
  const Table t = load_raw_table(kThesis, "f15_delay_uncertainty.csv");
  RsmOptions o;
  o.factors = {parse_factor("group:Pilot/FTE"), parse_factor("task:1A/2A/2B"), parse_factor("tau_d_comp_ms")};
  o.interactions = parse_interactions("group*task,group*tau_d_comp_ms,task*tau_d_comp_ms,group*task*tau_d_comp_ms");
  auto names = [](const LinearFit& f) {
    std::vector<std::string> n;
    for (std::size_t j = 1; j < f.terms.size(); ++j) n.push_back(f.terms[j].name);
    return n;
  };
  EXPECT_EQ(names(fit_response_surface(t, "pior", o).best), std::vector<std::string>{});            // F.7
  EXPECT_EQ(names(fit_response_surface(t, "chr", o).best), std::vector<std::string>{"group"});      // F.8
  EXPECT_EQ(names(fit_response_surface(t, "rmste_deg", o).best), (std::vector<std::string>{"group", "task"}));  // F.9
  EXPECT_EQ(names(fit_response_surface(t, "rmsde_deg", o).best), (std::vector<std::string>{"group", "task"}));  // F.10
  EXPECT_NEAR(fit_response_surface(t, "pior", o).best.terms[0].coefficient, 2.8889, 5e-5);
  // Backward elimination keeps group*tau_d_comp_ms (p = 0.016) for PIOR,
  // unlike the thesis's F.7; that is why forward selection is the default.
  o.selection = Selection::backward;
  EXPECT_EQ(names(fit_response_surface(t, "pior", o).best),
            (std::vector<std::string>{"group", "task", "tau_d_comp_ms", "group*tau_d_comp_ms"}));
  EXPECT_EQ(names(fit_response_surface(t, "chr", o).best), std::vector<std::string>{"group"});
}

TEST(Rsm, BlocksStayInTheModelF3ToF6) {
  // Table F.20 "blocked on the type of RP": with RP type as a block, forward
  // selection keeps Cm_alpha for PIOR and CHR and Cm_q for RMSTE and RMSDE.
  const Table t = load_raw_table(kThesis, "f20_aero_sensitivity.csv");
  RsmOptions o;
  o.blocks = {parse_factor("group:Pilot/FTE")};
  o.factors = {parse_factor("task:1A/2A/2B"), parse_factor("cm_alpha_pct"), parse_factor("cm_q_pct"),
               parse_factor("cm_de_pct")};
  o.interactions = parse_interactions("cm_alpha_pct*cm_q_pct,cm_alpha_pct*cm_de_pct,cm_q_pct*cm_de_pct");
  const RsmResult pior = fit_response_surface(t, "pior", o);
  ASSERT_EQ(pior.best.terms.size(), 3u);
  EXPECT_EQ(pior.best.terms[1].name, "group");
  EXPECT_EQ(pior.best.terms[2].name, "cm_alpha_pct");
  EXPECT_NEAR(pior.best.terms[2].coefficient, 0.25, 1e-12);  // 2500 per unit Cm_alpha x 0.0001 per 20 %
  const RsmResult rmste = fit_response_surface(t, "rmste_deg", o);
  ASSERT_EQ(rmste.best.terms.size(), 3u);
  EXPECT_EQ(rmste.best.terms[2].name, "cm_q_pct");
}

TEST(Rsm, BadFactorsAreClearErrors) {
  const Table t = parse_csv("y,x,c\n1,1,5\n2,2,5\n3,3,5\n", "inline");
  RsmOptions o;
  o.factors = {parse_factor("nope")};
  EXPECT_THROW(fit_response_surface(t, "y", o), InputError);
  o.factors = {parse_factor("c")};
  EXPECT_THROW(fit_response_surface(t, "y", o), InputError);  // a single level
  o.factors = {parse_factor("x")};
  o.interactions = parse_interactions("x*z");
  EXPECT_THROW(fit_response_surface(t, "y", o), InputError);
  EXPECT_THROW(parse_interactions("x"), InputError);
  const Table gap = parse_csv("y,x\n1,1\n2,\n3,3\n", "inline");
  o.interactions.clear();
  EXPECT_THROW(fit_response_surface(gap, "y", o), InputError);  // empty factor cell
}

}  // namespace
}  // namespace reckon::stats
