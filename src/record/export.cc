#include "record/export.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/error.h"
#include "common/output_file.h"
#include "record/export_table.h"
#include "record/record_error.h"

namespace reckon::record {

std::string_view to_string(ExportFormat f) {
  switch (f) {
    case ExportFormat::csv: return "csv";
    case ExportFormat::mat: return "mat";
    case ExportFormat::json: return "json";
  }
  return "?";
}

std::string_view to_string(ExportWhat w) {
  switch (w) {
    case ExportWhat::samples: return "samples";
    case ExportWhat::passes: return "passes";
    case ExportWhat::ratings: return "ratings";
  }
  return "?";
}

ExportFormat parse_export_format(const std::string& field, const std::string& text) {
  for (auto f : {ExportFormat::csv, ExportFormat::mat, ExportFormat::json})
    if (text == to_string(f)) return f;
  throw InputError(field, "'" + text + "'", "must be csv, mat or json");
}

ExportWhat parse_export_what(const std::string& field, const std::string& text) {
  for (auto w : {ExportWhat::samples, ExportWhat::passes, ExportWhat::ratings})
    if (text == to_string(w)) return w;
  throw InputError(field, "'" + text + "'", "must be samples, passes or ratings");
}

namespace exporting {

std::ofstream open_for_writing(const std::string& path) { return open_output_file("out", path, true); }

void finish_writing(std::ofstream& out, const std::string& path) { close_output_file(out, "out", path); }

}  // namespace exporting

namespace {

void check_pass(const SessionReader& reader, const ExportOptions& options) {
  if (options.pass) require_pass(reader, *options.pass);
}

}  // namespace

std::vector<std::string> export_session(const std::string& db_path, ExportFormat format, ExportWhat what,
                                        const std::string& out_path) {
  return export_session(*open_session_reader(db_path), format, what, out_path);
}

std::vector<std::string> export_session(const SessionReader& reader, ExportFormat format, ExportWhat what,
                                        const std::string& out_path, const ExportOptions& options) {
  check_pass(reader, options);
  if (out_path.empty()) throw InputError("out", "''", "an output path is needed");
  switch (format) {
    case ExportFormat::csv: return exporting::write_csv(reader, what, out_path, options.pass);
    case ExportFormat::json:
      exporting::write_json(exporting::build_tables(reader, what, options.pass), what, reader.schema_version(),
                            out_path);
      return {out_path};
    case ExportFormat::mat:
      exporting::write_mat(exporting::build_tables(reader, what, options.pass), out_path);
      return {out_path};
  }
  RECKON_DEMAND(false, "export: every ExportFormat is handled");
  return {};
}

std::vector<std::string> export_session_all(const SessionReader& reader, ExportFormat format,
                                            const std::string& out_dir, const ExportOptions& options) {
  if (out_dir.empty()) throw InputError("out", "''", "an output folder is needed");
  check_pass(reader, options);  // before the folder is made
  exporting::make_folder(out_dir, "an export of every --what");
  std::vector<std::string> files;
  for (auto what : {ExportWhat::passes, ExportWhat::ratings, ExportWhat::samples}) {
    const std::string out = format == ExportFormat::csv
                                ? out_dir
                                : (std::filesystem::path(out_dir) /
                                   (std::string(to_string(what)) + "." + std::string(to_string(format))))
                                      .string();
    for (auto& f : export_session(reader, format, what, out, options)) files.push_back(std::move(f));
  }
  return files;
}

std::vector<std::string> export_session(const SessionReader& reader, ExportFormat format, ExportWhat what,
                                        const std::string& out_path) {
  return export_session(reader, format, what, out_path, ExportOptions{});
}

}  // namespace reckon::record
