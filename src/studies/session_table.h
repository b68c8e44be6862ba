#pragma once
// A session database as the rating table the statistics read (issue 13 item
// 6, issue 14 item 5): `reckon stats ... --db FILE` analyses the passes of a
// station session with no option naming a table. The rows are the record
// module's pass_summary view (docs/record.md): one per rated, complete pass,
// with the column names of the thesis's tables in data/thesis (tau_d_ms,
// tau_d_true_ms, rp, group, task, pior, chr, rmste_deg, rmsde_deg,
// pct_desired, pct_adequate, ...), so a command written for Table F.3 runs
// unchanged on a session. Passes the view leaves out are counted, by reason.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "stats/table.h"

namespace reckon::studies {

struct ExcludedPasses {
  std::size_t voided = 0;      // thrown out by the conductor
  std::size_t incomplete = 0;  // interrupted (a station killed during it, marked by resume)
  std::size_t open = 0;        // still being flown (a station writing now, or killed and not yet resumed)
};

struct SessionPasses {
  // The pass_summary columns, one row per complete pass in the order flown.
  // A pass never rated (a headless pass flown by a pilot model) is analysed
  // too, with empty pior, chr and comment cells: an analysis of a rating
  // skips it (the statistics skip empty cells), one of RMSTE counts it.
  stats::Table table;
  ExcludedPasses excluded;
  std::size_t unrated = 0;  // of the rows, those without a rating
};

// Reads db_path (read-only; a running station may be writing it). Numbers
// are written into the cells in their shortest round-trip form, so every
// statistic sees exactly the doubles the station recorded. Throws
// InputError("db", db_path, ...) if it is not a session database.
SessionPasses read_session_passes(const std::string& db_path);

// {"voided": n, "incomplete": m, "open": k}
nlohmann::json excluded_json(const ExcludedPasses& e);

}  // namespace reckon::studies
