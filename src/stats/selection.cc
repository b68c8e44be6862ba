#include "stats/selection.h"

#include <algorithm>

#include "common/error.h"
#include "common/number.h"

namespace reckon::stats {

Table without_rows(Table table, const std::string& spec, const std::string& field) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(field, "'" + spec + "'", "expected COLUMN=VALUE[,VALUE...]");
  const std::size_t c = table.column(spec.substr(0, eq));
  const auto values = split_list(spec.substr(eq + 1));
  std::vector<std::vector<std::string>> kept;
  for (auto& r : table.rows)
    if (std::find(values.begin(), values.end(), r[c]) == values.end()) kept.push_back(std::move(r));
  table.rows = std::move(kept);
  return table;
}

void fill_empty_cells(Table& table, const std::string& column, double value) {
  const std::size_t c = table.column(column);
  for (auto& r : table.rows)
    if (r[c].find_first_not_of(" \t") == std::string::npos) r[c] = format_number(value);
}

Table rows_where(const Table& table, const std::string& column, const std::string& value) {
  Table out = table;
  out.rows.clear();
  const std::size_t c = table.column(column);
  for (const auto& r : table.rows)
    if (r[c] == value) out.rows.push_back(r);
  return out;
}

namespace {

// Key cells are equal when both are the same number, or the same text.
bool same_key(const std::string& x, const std::string& y) {
  const auto a = to_finite_number(x), b = to_finite_number(y);
  if (a && b) return *a == *b;
  return !a && !b && x == y;
}

}  // namespace

Comparison pair_levels(std::vector<Sample> a, std::vector<Sample> b, const std::vector<std::string>& by,
                       std::string label_a, std::string label_b, const std::string& by_text) {
  Comparison c{std::move(label_a), std::move(label_b), {}};
  for (const auto& x : a)
    for (const auto& y : b) {
      bool same = true;
      for (const auto& col : by) same = same && same_key(x.key.at(col), y.key.at(col));
      if (same) c.levels.push_back({x, y});
    }
  if (c.levels.empty())
    throw InputError("by", "'" + by_text + "'", "no level has values in both " + c.label_a + " and " + c.label_b);
  return c;
}

Comparison compare_within(const Table& table, const std::string& value_column, const std::vector<std::string>& by,
                          const std::string& spec, const std::string& by_text, const std::string& field) {
  if (spec == "rp") {
    std::vector<Sample> pilots, ftes;
    for (auto& s : split_samples(table, value_column, by, Grouping::rp)) {
      if (s.group == "Pilot") pilots.push_back(s);
      if (s.group == "FTE") ftes.push_back(s);
    }
    return pair_levels(std::move(pilots), std::move(ftes), by, "Pilot", "FTE", by_text);
  }
  const auto eq = spec.find('=');
  const auto values = eq == std::string::npos ? std::vector<std::string>{} : split_list(spec.substr(eq + 1));
  if (values.size() != 2) throw InputError(field, "'" + spec + "'", "expected 'rp' or COLUMN=A,B (or give --data2)");
  const std::string col = spec.substr(0, eq);
  return pair_levels(split_samples(rows_where(table, col, values[0]), value_column, by, Grouping::none),
                     split_samples(rows_where(table, col, values[1]), value_column, by, Grouping::none), by,
                     col + "=" + values[0], col + "=" + values[1], by_text);
}

}  // namespace reckon::stats
