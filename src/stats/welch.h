#pragma once
// Student's t-test for two means with unknown and unequal variances (Welch),
// the test used throughout the thesis ("the variances for the two populations
// are unknown and unequal"), with Welch-Satterthwaite degrees of freedom.
#include <optional>
#include <string>
#include <vector>

namespace reckon::stats {

struct SampleSummary {
  std::size_t n = 0;
  std::optional<double> mean, std;
};

struct WelchResult {
  SampleSummary a, b;
  double alpha = 0.10;                     // two-sided significance level
  std::optional<double> mean_difference;   // mean(a) - mean(b)
  std::optional<double> t, df, p_value;
  std::optional<double> t_critical;        // t(1 - alpha/2, df)
  std::optional<bool> significant;         // p < alpha
  std::string note;                        // why t, df or p is missing, or a degenerate case
};

// Throws InputError for alpha outside (0, 1) or non-finite values. Samples
// with fewer than two values give an undefined result with a note. When both
// samples are constant, t is infinite (different means: p = 0, significant)
// or undefined (equal means: not significant); t stays empty either way.
WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b, double alpha = 0.10);

}  // namespace reckon::stats
