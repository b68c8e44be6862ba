#pragma once
// `reckon reproduce hq`: the Chapter 3 analyses (thesis 3.1.2-3.1.4) run by
// the three methods and set against the flight-test average ratings of
// Tables 3.1-3.4 and the Utility UAV baseline flights (Table F.5 / F.3).
// Every prediction comes from the method; the flight data only supply the
// configurations, the delays flown and the ratings to compare with.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hq/bandwidth.h"
#include "hq/neal_smith.h"
#include "hq/ocm.h"

namespace reckon::hq {

struct ReproductionConfig {
  std::string id;        // e.g. "f8-landing-normal"
  std::string table;     // "3.1", ..., "F.5"
  std::string aircraft;  // catalogue name[:mode]
  std::string task;
  Category category;
};

struct ReproductionPoint {
  ReproductionConfig config;
  double delay_s = 0.0;        // additional delay flown
  double total_delay_s = 0.0;  // with the aircraft's baseline delay
  double flown_chr = 0.0;      // average flight-test rating
  std::string flown_chr_text;  // as the table prints it (its precision)
  BandwidthResult bandwidth;
  NealSmithResult neal_smith;
  OcmResult ocm;
  std::optional<std::string> ocm_error;  // when the OCM could not be solved
};

struct MethodSummary {
  std::optional<double> mae_chr;  // mean |predicted - flown CHR| (methods with a CHR)
  double level_agreement = 0.0;   // share of points whose flown rating is in the predicted Level
  int points = 0;                 // points with a prediction
  std::string note;
};

struct HqReproduction {
  std::vector<ReproductionPoint> points;
  MethodSummary bandwidth, neal_smith, ocm;
};

// The Level a Cooper-Harper rating belongs to: <= 3.5 -> 1, <= 6.5 -> 2, else 3
// (thesis 2.3.1; half ratings on a boundary go to the better Level).
int chr_level(double chr);

// Reads the tables from `thesis_dir` (data/thesis). Throws InputError when a
// file is missing or malformed.
HqReproduction reproduce_hq(const std::filesystem::path& thesis_dir);

}  // namespace reckon::hq
