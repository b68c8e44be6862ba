#pragma once
// Regenerates the Appendix F tables and models from the raw tables and sets
// each published value against ours. A published value that the published raw
// data cannot produce is classified as such, with the reason when a search
// over the printed t table finds one.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "stats/rsm.h"
#include "stats/thesis_tables.h"

namespace reckon::stats {

enum class Agreement {
  exact,             // equal after rounding ours to the printed decimals
  within_rounding,   // last printed digit off by one (raw RMS errors carry 4 decimals only)
  not_reproducible,  // the raw data cannot give the printed value; see reason
  differs,           // unexplained difference
};
const char* to_string(Agreement a);

struct ValueComparison {
  std::string table, group, key, statistic;  // key: the delay level as printed ("" for F.2)
  std::string published_text;
  double published = 0;
  int decimals = 0;
  std::optional<double> ours;
  std::optional<double> difference;  // ours - published
  Agreement agreement = Agreement::differs;
  std::string reason;
};

struct DescriptiveReproduction {
  DescriptiveTableSpec spec;
  std::vector<ValueComparison> values;
};

struct TermComparison {
  std::string name;
  double published = 0;
  int decimals = 0;
  double ours = 0;  // refit of the published terms, converted to the printed units
  double difference = 0;
  Agreement agreement = Agreement::differs;
  std::string reason;
};

struct ModelReproduction {
  ResponseSurfaceSpec spec;
  RsmResult selection;                      // full model and backward elimination
  std::vector<std::string> selected_terms;  // our best model's terms (no intercept)
  std::vector<std::string> published_terms;
  bool same_terms = false;
  std::vector<TermComparison> terms;
  std::string ours_printed;                 // our equation in the printed units
};

struct StatsReproduction {
  std::vector<DescriptiveReproduction> tables;
  std::vector<ModelReproduction> models;
  std::size_t count_values(Agreement a) const;  // descriptive-table values
  std::size_t count_terms(Agreement a) const;   // printed model coefficients
};

StatsReproduction reproduce_stats(const std::filesystem::path& thesis_dir);

// Classifies ours against a printed number with `decimals` decimals.
Agreement compare_printed(double ours, double published, int decimals);
int printed_decimals(const std::string& text);

}  // namespace reckon::stats
