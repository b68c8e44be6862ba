// reckon reproduce stats: Appendix F regenerated from the raw tables, published
// against ours. `reproduce` is shared with other families (reproduce sim ...):
// whoever registers first creates it, the others find it.
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "stats/figures.h"
#include "stats/reproduce.h"
#include "studies/stats_json.h"

namespace reckon::cli {

using nlohmann::json;
namespace st = reckon::stats;

namespace {

struct Args {
  std::string data_dir, figures;
  bool json = false, all = false;
};

void run(const Args& a) {
  const std::filesystem::path dir = a.data_dir.empty() ? reckon::data_dir() / "thesis" : std::filesystem::path(a.data_dir);
  const st::StatsReproduction r = st::reproduce_stats(dir);
  std::vector<st::FigureFile> figures;
  if (!a.figures.empty()) figures = st::write_thesis_figures(dir, a.figures);

  std::size_t values = 0;
  for (const auto& t : r.tables) values += t.values.size();
  std::size_t n_terms = 0, same_terms = 0;
  for (const auto& m : r.models) n_terms += m.terms.size(), same_terms += m.same_terms;
  if (a.json) return print_json(studies::stats_reproduction_json(r, dir, figures));
  for (const auto& t : r.tables) {
    std::size_t counts[4] = {0, 0, 0, 0};
    for (const auto& v : t.values) ++counts[static_cast<int>(v.agreement)];
    std::printf("Table %-5s %-45s %4zu values: %zu exact, %zu within rounding, %zu not reproducible, %zu differ\n",
                t.spec.id.c_str(), t.spec.title.c_str(), t.values.size(), counts[0], counts[1], counts[2], counts[3]);
    for (const auto& v : t.values) {
      if (!a.all && v.agreement == st::Agreement::exact) continue;
      std::printf("    %-6s %-4s %-9s published %-10s ours %-10s diff %+.4f  %s%s\n", v.group.c_str(), v.key.c_str(),
                  v.statistic.c_str(), v.published_text.c_str(), v.ours ? std::to_string(*v.ours).substr(0, 10).c_str() : "-",
                  v.difference.value_or(0.0), st::to_string(v.agreement),
                  v.reason.empty() ? "" : (": " + v.reason).c_str());
    }
  }
  for (const auto& m : r.models) {
    std::printf("Equation %-5s published: %s\n               ours:      %s   (best-model terms %s)\n", m.spec.id.c_str(),
                m.spec.printed.c_str(), m.ours_printed.c_str(), m.same_terms ? "agree" : "DIFFER");
    if (!m.same_terms) {
      std::string sel;
      for (const auto& s : m.selected_terms) sel += " " + s;
      std::printf("               our selection:%s\n", sel.empty() ? " (intercept only)" : sel.c_str());
    }
    for (const auto& t : m.terms)
      if (t.agreement != st::Agreement::exact)
        std::printf("               %-12s published %.4f ours %.4f: %s%s\n", t.name.c_str(), t.published, t.ours,
                    st::to_string(t.agreement), t.reason.empty() ? "" : (" (" + t.reason + ")").c_str());
  }
  std::printf("summary: %zu descriptive values: %zu exact, %zu within rounding, %zu not reproducible, %zu differ\n",
              values, r.count_values(st::Agreement::exact), r.count_values(st::Agreement::within_rounding),
              r.count_values(st::Agreement::not_reproducible), r.count_values(st::Agreement::differs));
  std::printf("         %zu models: %zu select the published terms; %zu printed coefficients: %zu exact, %zu differ\n",
              r.models.size(), same_terms, n_terms, r.count_terms(st::Agreement::exact),
              r.count_terms(st::Agreement::differs));
  for (const auto& f : figures)
    for (const auto& p : f.files)
      if (p.extension() == ".png" || p.extension() == ".svg") std::printf("figure %s: %s\n", f.figure.c_str(), p.c_str());
}

}  // namespace

void register_reproduce_stats_commands(CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* c = reproduce_parent(app)->add_subcommand(
      "stats", "Tables F.2, F.4-F.6, F.8, F.11-F.14, F.16-F.19 and models F.3-F.10 from the raw tables");
  c->add_option("--data-dir", a->data_dir, "folder of the thesis CSVs (default: the data folder's thesis/)");
  c->add_option("--figures", a->figures, "also draw Figures 5.1-5.8 (PNG and SVG) into this folder");
  c->add_flag("--all", a->all, "text output: list every value, not only those that are not exact");
  c->add_flag("--json", a->json, "print one JSON document");
  c->callback([a] { run(*a); });
}

}  // namespace reckon::cli
