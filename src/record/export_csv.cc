// CSV export: a folder of RFC 4180 files, one per table (per pass for the
// samples), a header row of the schema's column names, numbers in %.17g (a
// binary64 reads back exactly), integers in full, text always quoted (so an
// empty text "" differs from an empty field, which is the schema's NULL).
#include <cinttypes>
#include <cstdio>
#include <filesystem>

#include "common/error.h"
#include "record/export_table.h"

namespace reckon::record::exporting {

namespace {

void put_text(std::ofstream& out, const std::string& s) {
  out << '"';
  for (char c : s) {
    if (c == '"') out << '"';
    out << c;
  }
  out << '"';
}

void put_cell(std::ofstream& out, const Column& c, std::size_t row) {
  char buf[32];
  switch (c.type) {
    case ColumnType::real:
      if (c.reals[row]) {
        std::snprintf(buf, sizeof buf, "%.17g", *c.reals[row]);
        out << buf;
      }
      break;
    case ColumnType::integer:
      if (c.integers[row]) {
        std::snprintf(buf, sizeof buf, "%" PRId64, *c.integers[row]);
        out << buf;
      }
      break;
    case ColumnType::text: put_text(out, c.texts[row]); break;
  }
}

void write_table(const Table& t, const std::string& path) {
  std::ofstream out = open_for_writing(path);
  for (std::size_t k = 0; k < t.columns.size(); ++k) out << (k ? "," : "") << t.columns[k].name;
  out << "\r\n";
  for (std::size_t row = 0; row < t.rows(); ++row) {
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
      if (k) out << ',';
      put_cell(out, t.columns[k], row);
    }
    out << "\r\n";
  }
  finish_writing(out, path);
}

}  // namespace

void make_folder(const std::string& folder, const std::string& export_kind) {
  namespace fs = std::filesystem;
  const fs::path p(folder);
  std::error_code ec;
  if (fs::is_directory(p, ec)) return;
  if (fs::exists(p, ec)) throw InputError("out", folder, "is a file; " + export_kind + " writes a folder of files");
  if (p.has_parent_path() && !fs::is_directory(p.parent_path(), ec))
    throw InputError("out", folder, "cannot be written: the folder " + p.parent_path().string() + " does not exist");
  if (!fs::create_directory(p, ec) && !fs::is_directory(p))
    throw InputError("out", folder, "cannot be written: " + ec.message());
}

std::vector<std::string> write_csv(const SessionReader& reader, ExportWhat what, const std::string& folder,
                                   std::optional<PassId> only_pass) {
  make_folder(folder, "a CSV export");
  const std::filesystem::path dir(folder);
  std::vector<std::string> files;
  const auto write = [&](const Table& t, const std::string& name) {
    const std::string path = (dir / name).string();
    write_table(t, path);
    files.push_back(path);
  };
  if (what == ExportWhat::samples) {
    for (const auto& p : reader.passes()) {
      if (only_pass && p.id != *only_pass) continue;
      for (const auto& t : build_tables(reader, what, p.id))
        write(t, "pass-" + std::to_string(p.id) + "-" + t.name + ".csv");
    }
  } else {
    for (const auto& t : build_tables(reader, what, only_pass)) write(t, t.name + ".csv");
  }
  return files;
}

}  // namespace reckon::record::exporting
