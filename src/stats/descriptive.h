#pragma once
// Descriptive statistics of one sample as in the thesis's Appendix F tables:
// N, MEAN, MIN, MAX, STD (sample, n - 1) and the two-sided confidence
// interval on the population mean, mean +/- t(1 - a/2, n - 1) * STD / sqrt(N).
#include <optional>
#include <string>
#include <vector>

#include "stats/student_t.h"

namespace reckon::stats {

struct CiOptions {
  double confidence = 0.90;  // "All confidence levels are 90 % throughout this thesis."
  TConvention convention = TConvention::printed_table;
};

struct Descriptive {
  std::size_t n = 0;
  std::optional<double> mean, min, max;
  std::optional<double> std;  // undefined for n < 2
  std::optional<double> lower_ci, upper_ci;
  std::optional<double> t;    // the t value used for the interval
  std::string undefined;      // why a statistic is missing; empty when all are defined
};

// Values must be finite (throws InputError otherwise). An empty sample or a
// single value gives a result with the undefined statistics left empty.
Descriptive describe(const std::vector<double>& values, const CiOptions& ci = {});

}  // namespace reckon::stats
