// reckon record list|export|check: a station session database (docs/record.md)
// listed, exported to CSV, JSON or MATLAB .mat, and checked after the fact.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "record/check.h"
#include "record/export.h"
#include "record/session_reader.h"
#include "studies/session_json.h"

namespace reckon::cli {

using nlohmann::json;

namespace {

std::string fmt(const json& v, const char* f) {
  if (v.is_null()) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v.get<double>());
  return b;
}

void print_listing(const json& d) {
  for (const auto& s : d["sessions"])
    std::printf("session %lld: %s, seed %llu, recorded by %s\n", s["id"].get<long long>(),
                s["label"].get<std::string>().empty() ? "(no label)" : s["label"].get<std::string>().c_str(),
                s["seed"].get<unsigned long long>(), s["station_version"].get<std::string>().c_str());
  std::printf("\npilots\n%-4s %10s  %s\n", "RP", "HOURS", "ROLE");
  for (const auto& p : d["pilots"])
    std::printf("%-4d %10.1f  %s\n", p["number"].get<int>(), p["experience_hours"].get<double>(),
                p["role"].get<std::string>().c_str());
  std::printf("\ntest points\n%-6s %9s %-4s %-10s %5s  %s\n", "POINT", "TAU_D ms", "TASK", "KIND", "ORDER",
              "COMPENSATION");
  for (const auto& p : d["test_points"])
    std::printf("%-6d %9.1f %-4s %-10s %5d  %s\n", p["number"].get<int>(), 1000.0 * p["added_delay_s"].get<double>(),
                p["task"].get<std::string>().c_str(), p["kind"].get<std::string>().c_str(),
                p["planned_order"].get<int>(), p["compensation"].get<std::string>().c_str());
  std::printf("\npasses\n%-5s %-6s %-3s %-10s %9s %9s %9s %9s %7s %7s %4s %4s\n", "PASS", "POINT", "RP", "STATUS",
              "TAU_D ms", "TRUE ms", "RMSTE deg", "RMSDE deg", "%DES", "%ADEQ", "CHR", "PIOR");
  for (const auto& p : d["passes"]) {
    const json none;
    const json& m = p["metrics"].is_null() ? none : p["metrics"];
    const auto get = [&](const char* k) { return m.is_null() ? json(nullptr) : m[k]; };
    const json& r = p["rating"];
    std::printf("%-5lld %-6d %-3d %-10s %9.1f %9s %9s %9s %7s %7s %4s %4s\n", p["id"].get<long long>(),
                p["test_point"].get<int>(), p["pilot"].get<int>(), p["status"].get<std::string>().c_str(),
                1000.0 * p["planned_delay_s"].get<double>(),
                get("achieved_delay_s").is_null() ? "-" : fmt(1000.0 * get("achieved_delay_s").get<double>(), "%.1f").c_str(),
                fmt(get("rmste_deg"), "%.4f").c_str(), fmt(get("rmsde_deg"), "%.4f").c_str(),
                fmt(get("percent_desired"), "%.1f").c_str(), fmt(get("percent_adequate"), "%.1f").c_str(),
                r.is_null() ? "-" : std::to_string(r["cooper_harper"].get<int>()).c_str(),
                r.is_null() ? "-" : std::to_string(r["pio"].get<int>()).c_str());
  }
  const json& c = d["counts"];
  std::printf("\n%d passes: %d complete, %d incomplete, %d open, %d voided; %d rated\n", c["passes"].get<int>(),
              c["complete"].get<int>(), c["incomplete"].get<int>(), c["open"].get<int>(), c["voided"].get<int>(),
              c["rated"].get<int>());
}

struct ExportArgs {
  std::string db, format, what, out, pass;
  bool json = false;
};

}  // namespace

void register_record_commands(CLI::App& app) {
  auto* rec = app.add_subcommand("record", "a station session database: list, export, check (docs/record.md)");
  rec->require_subcommand(1);

  {
    struct Args {
      std::string db;
      bool json = false;
    };
    auto a = std::make_shared<Args>();
    auto* c = rec->add_subcommand("list", "the session, its pilots, test points and passes (status, metrics, ratings)");
    c->add_option("--db", a->db, "the session database (SQLite)")->required();
    c->add_flag("--json", a->json, "print one JSON document");
    c->callback([a] {
      const auto reader = record::open_session_reader(a->db);
      json d = studies::session_listing_json(*reader);
      d["db"] = a->db;
      if (a->json) print_json(d);
      else print_listing(d);
    });
  }

  {
    auto a = std::make_shared<ExportArgs>();
    auto* c = rec->add_subcommand("export", "write the session as CSV files, a JSON document or a MATLAB .mat file");
    c->add_option("--db", a->db, "the session database (SQLite)")->required();
    c->add_option("--format", a->format, "csv, json or mat")->required();
    c->add_option("--what", a->what,
                  "samples, passes or ratings: --out is then the file (json, mat) or folder (csv); "
                  "without it, all three into the folder --out");
    c->add_option("--out", a->out, "output folder (or file, with --what and json or mat)")->required();
    c->add_option("--pass", a->pass, "only this pass (its id, as `record list` shows)");
    c->add_flag("--json", a->json, "print one JSON document naming the files written");
    c->callback([a] {
      // Every argument is checked before anything is written.
      const record::ExportFormat format = record::parse_export_format("format", a->format);
      std::optional<record::ExportWhat> what;
      if (!a->what.empty()) what = record::parse_export_what("what", a->what);
      const auto reader = record::open_session_reader(a->db);
      record::ExportOptions options;
      if (!a->pass.empty()) {
        const double id = parse_number("pass", a->pass);
        if (id < 1 || id != std::floor(id) || id > 9e15)
          throw InputError("pass", "'" + a->pass + "'", "a pass id is a whole number >= 1 (record list shows them)");
        options.pass = static_cast<record::PassId>(id);
      }
      const auto files = what ? record::export_session(*reader, format, *what, a->out, options)
                              : record::export_session_all(*reader, format, a->out, options);
      if (a->json) {
        print_json({{"db", a->db}, {"format", a->format}, {"what", what ? a->what : "all"}, {"out", a->out},
                    {"pass", options.pass ? json(*options.pass) : json(nullptr)}, {"files", files}});
        return;
      }
      for (const auto& f : files) std::printf("%s\n", f.c_str());
    });
  }

  {
    struct Args {
      std::string db;
      bool json = false;
    };
    auto a = std::make_shared<Args>();
    auto* c = rec->add_subcommand(
        "check", "PRAGMA integrity_check and the committed frames and telemetry of every pass (after a kill -9)");
    c->add_option("--db", a->db, "the session database (SQLite)")->required();
    c->add_flag("--json", a->json, "print one JSON document");
    c->callback([a] {
      const record::SessionCheck chk = record::check_session(a->db);
      if (a->json) {
        print_json(studies::session_check_json(chk));
      } else {
        std::printf("%s: schema version %d, integrity_check: %s\n", a->db.c_str(), chk.schema_version,
                    chk.ok() ? "ok" : "FAILED");
        if (!chk.ok())
          for (const auto& m : chk.integrity) std::printf("  %s\n", m.c_str());
        std::printf("%-5s %-6s %-3s %-10s %-5s %9s %11s %10s %11s\n", "PASS", "POINT", "RP", "STATUS", "RATED",
                    "SAMPLES", "LAST t_s", "TELEMETRY", "LAST t_s");
        for (const auto& p : chk.passes)
          std::printf("%-5lld %-6d %-3d %-10s %-5s %9lld %11s %10lld %11s\n", static_cast<long long>(p.id),
                      p.test_point, p.pilot, std::string(record::to_string(p.status)).c_str(), p.rated ? "yes" : "no",
                      static_cast<long long>(p.samples), fmt(opt(p.last_sample_t_s), "%.3f").c_str(),
                      static_cast<long long>(p.telemetry), fmt(opt(p.last_telemetry_t_s), "%.3f").c_str());
        std::printf("committed: %lld samples, %lld telemetry arrivals\n", static_cast<long long>(chk.samples),
                    static_cast<long long>(chk.telemetry));
      }
      // A damaged file is not a success, whatever was printed.
      if (!chk.ok()) throw std::runtime_error(a->db + ": PRAGMA integrity_check failed: " + chk.integrity.front());
    });
  }
}

}  // namespace reckon::cli
