#pragma once
// The thesis's "overall" chi-square comparison of two configurations (or two
// groups) across T levels of additional delay. The thesis does not define the
// test (it refers to the Have Reckon Final Test Report, which is not
// available); see docs/stats.md for how the method below was chosen.
#include <optional>
#include <string>
#include <vector>

namespace reckon::stats {

enum class ChiSquareMethod {
  // Two-sample chi-square of two binned data sets (Press et al., Numerical
  // Recipes, "chstwo"): the bins are the T delay levels, the counts the
  // per-level totals R_i and S_i of groups A and B, chi^2 = sum (R_i - S_i)^2 /
  // (R_i + S_i), df = T (levels where both totals are zero are skipped). When
  // the groups have different N at a level, both totals are scaled to the
  // mean N. This is the method that gives all eleven "overall" conclusions
  // the thesis states (docs/stats.md).
  two_sample,
  // Pearson test of homogeneity on the 2 x T table of per-level totals of
  // groups A and B: sum (O - E)^2 / E with E from the margins, df = T - 1.
  homogeneity,
  // Sum over levels of the squared Welch t statistics, df = T (large-sample
  // combination of independent per-level comparisons).
  welch_sum,
};
ChiSquareMethod parse_chi_square_method(const std::string& text);
const char* to_string(ChiSquareMethod m);

struct ChiSquareLevel {
  std::string level;
  std::vector<double> a, b;
};

struct ChiSquareResult {
  ChiSquareMethod method = ChiSquareMethod::two_sample;
  std::size_t levels = 0;          // T
  double alpha = 0.10;
  std::optional<double> statistic, df, p_value, critical;
  std::optional<bool> significant;
  std::vector<std::optional<double>> contributions;  // one per level
  std::string note;                // why undefined, or a warning such as T < 5
};

// The thesis: "the chi^2 test was not used since T = 3 ... and the chi^2
// needs T >= 5". Fewer than five levels gives a result with that warning.
inline constexpr std::size_t kThesisMinimumLevels = 5;

ChiSquareResult chi_square_compare(const std::vector<ChiSquareLevel>& levels,
                                   ChiSquareMethod method = ChiSquareMethod::two_sample, double alpha = 0.10);

// Pearson chi-square of independence for an r x c table of counts (r, c >= 2).
ChiSquareResult chi_square_independence(const std::vector<std::vector<double>>& table, double alpha = 0.10);

}  // namespace reckon::stats
