#pragma once
// Exporting a session database (issue 14 item 5) to CSV, JSON or a MATLAB
// .mat file (v5, through Debian's libmatio; GNU Octave's `load` reads it).
// docs/record.md ("Export") lists the tables and files each choice writes.
// Every number is written so that it reads back exactly: CSV with %.17g,
// JSON with nlohmann_json's shortest round-trip form, .mat as IEEE doubles.
#include <optional>
#include <string>
#include <vector>

#include "record/session_reader.h"

namespace reckon::record {

enum class ExportFormat { csv, mat, json };
// samples: every display frame and telemetry arrival (per pass);
// passes: the session, its pilots, test points, passes (with metrics), events;
// ratings: the Cooper-Harper and PIO ratings with their comments.
enum class ExportWhat { samples, passes, ratings };

std::string_view to_string(ExportFormat f);  // "csv", "mat", "json"
std::string_view to_string(ExportWhat w);    // "samples", "passes", "ratings"
// Throw InputError(field, 'text', ...) listing the accepted words.
ExportFormat parse_export_format(const std::string& field, const std::string& text);
ExportWhat parse_export_what(const std::string& field, const std::string& text);

// Writes `what` of the session `reader` holds to out_path and returns the
// files written. csv: out_path is a folder (created if missing, its parent
// must exist), one file per table, per pass for samples; mat and json:
// out_path is the one file. Throws InputError("out", out_path, ...) when it
// cannot be written.
std::vector<std::string> export_session(const SessionReader& reader, ExportFormat format, ExportWhat what,
                                        const std::string& out_path);

// What to restrict an export to. pass: only that pass's rows of the pass,
// rating, event, sample and telemetry tables (the session, pilot and
// test_point tables stay whole); InputError("pass", id, ...) if the session
// has no such pass.
struct ExportOptions {
  std::optional<PassId> pass;
};
std::vector<std::string> export_session(const SessionReader& reader, ExportFormat format, ExportWhat what,
                                        const std::string& out_path, const ExportOptions& options);

// Every `what` at once into the folder out_dir (created if missing; its
// parent must exist): csv writes all its files there (they have distinct
// names), json and mat write passes.EXT, ratings.EXT and samples.EXT.
std::vector<std::string> export_session_all(const SessionReader& reader, ExportFormat format,
                                            const std::string& out_dir, const ExportOptions& options = {});

// The same, opening db_path read-only first (open_session_reader). A file that is not a reckon
// session database (another SQLite file, not SQLite at all, no session in
// it) is InputError("db", db_path, ...).
std::vector<std::string> export_session(const std::string& db_path, ExportFormat format, ExportWhat what,
                                        const std::string& out_path);

}  // namespace reckon::record
