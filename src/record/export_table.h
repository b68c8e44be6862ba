#pragma once
// The session's tables as named columns, the shape all three export formats
// write: a column has the schema's name (which carries the unit, as
// docs/record.md says), its unit spelled out, and one value per row; a NULL
// of the schema is an empty optional.
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "record/export.h"

namespace reckon::record::exporting {

enum class ColumnType { real, integer, text };

struct Column {
  std::string name;  // as in the schema, e.g. "theta_T_deg"
  std::string unit;  // "deg", "s", ... ; "" for counts, codes and text
  ColumnType type = ColumnType::real;
  // integer columns that may exceed 2^53 (the seed): int64 in a .mat file,
  // where the other integer columns are doubles (exact below 2^53).
  bool wide = false;
  std::vector<std::optional<double>> reals;           // type real
  std::vector<std::optional<std::int64_t>> integers;  // type integer
  std::vector<std::string> texts;                     // type text (never NULL in the schema)
  std::size_t size() const;
};

struct Table {
  std::string name;  // the schema's table name: "sample", "pass", ...
  std::vector<Column> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// The tables of `what`. For samples, every pass's frames in one "sample"
// table and arrivals in one "telemetry" table, each with a pass_id column.
// `only_pass` restricts the tables that belong to passes (pass, rating,
// event, sample, telemetry) to that pass (the CSV sample files are per pass).
std::vector<Table> build_tables(const SessionReader& reader, ExportWhat what,
                                std::optional<PassId> only_pass = std::nullopt);

// Opens `path` for writing (truncating it); throws InputError("out", path,
// why) if it cannot be.
std::ofstream open_for_writing(const std::string& path);
// Closes `out`, throwing InputError("out", path, ...) if anything was lost.
void finish_writing(std::ofstream& out, const std::string& path);

// Makes `folder` if it is not one (its parent must exist); throws
// InputError("out", folder, why) if it cannot (export_csv.cc); export_kind
// says what needed a folder ("a CSV export").
void make_folder(const std::string& folder, const std::string& export_kind);

// The writers (export_csv.cc, export_json.cc, export_mat.cc).
std::vector<std::string> write_csv(const SessionReader& reader, ExportWhat what, const std::string& folder,
                                   std::optional<PassId> only_pass = std::nullopt);
void write_json(const std::vector<Table>& tables, ExportWhat what, int schema_version, const std::string& path);
void write_mat(const std::vector<Table>& tables, const std::string& path);

}  // namespace reckon::record::exporting
