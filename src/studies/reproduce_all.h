#pragma once
// `reckon reproduce all`: the thesis reproduced in one document. Tables
// A.1-A.2 (airframe's literal factors of the catalogue F-8 and the Appendix
// A.2 fit with the thesis's own optimiser), the Chapter 3 criteria against
// the flight ratings (reproduce hq), Tables 5.2-5.5 (reproduce sim, its
// default runs and seed) and Appendix F (reproduce stats). Every published
// number becomes a row graded by the one rule of studies/verdict.h, with the
// known reason for a difference where the documentation states one.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hq/reproduce.h"
#include "studies/verdict.h"

namespace reckon::studies {

struct ReproduceAllOptions {
  std::filesystem::path data_dir;  // empty: the data folder's thesis/
  int threads = 1;                 // reproduce sim's Monte Carlo
  bool quiet = false;              // no progress bar on stderr
};

// One published number against ours.
struct ReproductionRow {
  std::string chapter;  // "A", "3", "5", "F"
  std::string table;    // "A.1", "3.2", "5.4", "F.13", "F.3 (eq.)"
  std::string item;     // what the number is, e.g. "f8-dfbw-landing omega_sp (rad/s)"
  std::string published_text;  // as printed (its precision grades ours)
  double published = 0.0;
  std::optional<double> ours;
  std::optional<double> difference;  // ours - published
  Verdict verdict = Verdict::not_reproduced;
  std::string reason;  // the documented reason for a difference, or "no reason known"
  std::string source;  // where that reason is documented
  // JSON pointers into the whole document (reproduce_all_json) to the number
  // ours and the published one came from.
  std::string ours_pointer, published_pointer;
};

struct ChapterCounts {
  std::string chapter, title;
  int reproduced = 0, within_rounding = 0, not_reproduced = 0;
  int total() const { return reproduced + within_rounding + not_reproduced; }
};

struct ReproduceAll {
  std::filesystem::path data_dir;
  // The documents as `reckon reproduce hq|sim|stats --json` print them, and
  // the Table A.1-A.2 recomputation.
  nlohmann::json tables_a, hq, sim, stats;
  hq::HqReproduction hq_result;  // for the Chapter 3 charts
  std::vector<ReproductionRow> rows;
  std::vector<ChapterCounts> summary;  // A, 3, 5, F
  std::vector<std::pair<std::string, double>> timing_s;  // wall time of each part
  int sim_runs = 0;
};

// Throws InputError when a thesis table is missing or malformed.
ReproduceAll reproduce_all(const ReproduceAllOptions& options);

// The whole document (reproduce.json): the four sources under tables_a, hq,
// sim, stats; rows; summary; the verdict rule; timing.
nlohmann::json reproduce_all_json(const ReproduceAll& r);

}  // namespace reckon::studies
