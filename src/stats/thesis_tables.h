#pragma once
// What Appendix F of the thesis publishes and which raw table feeds it: the
// descriptive tables F.2, F.4-F.6, F.8, F.11-F.14, F.16-F.19 and the
// response-surface models F.3-F.10 (equation numbers). The files are the CSVs
// in data/thesis (see its README.md).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "stats/groups.h"
#include "stats/table.h"

namespace reckon::stats {

struct DescriptiveTableSpec {
  std::string id;              // "F.4"
  std::string title;
  std::string published_file;  // descriptive_*.csv
  std::string raw_file;
  std::string value_column;
  std::string key_column;      // raw column matching the published tau_ms ("" for F.2)
  Grouping grouping = Grouping::rp;
  std::string session_column;  // F.8: groups are "Session N" from this column
};
const std::vector<DescriptiveTableSpec>& descriptive_tables();

// Reads a raw table the way the thesis used it. For Table 5.1/F.7 (F.8) an
// "X" after a pilot reached PIOR 5 counts as PIOR 5, and the sessions that
// were not flown are left out, which gives the published N = 5.
Table load_raw_table(const std::filesystem::path& dir, const std::string& file);

struct PublishedTerm {
  std::string name;    // "intercept" or the factor/interaction name used in the fit
  double coefficient;  // as printed, in the units printed
  int decimals;        // printed decimals
};

// A printed model is in coded units or, for F.3-F.6, in the stability
// derivative's own units: derivative = nominal * (1 + pct/100).
struct NaturalUnits {
  std::string column;   // cm_alpha_pct
  std::string symbol;   // Cm_alpha
  double nominal;       // 0.0005 (1/deg)
  std::string unit;
};

struct ResponseSurfaceSpec {
  std::string id;  // "F.3"
  std::string raw_file;
  std::string response;
  std::string printed;  // the equation as printed
  std::vector<std::string> factors;       // parse_factor syntax
  std::vector<std::string> interactions;  // "a*b"
  std::vector<std::string> blocks;        // always in the model, not printed
  std::vector<PublishedTerm> published;
  std::vector<NaturalUnits> natural;      // empty: coded model
};
const std::vector<ResponseSurfaceSpec>& response_surface_models();

}  // namespace reckon::stats
