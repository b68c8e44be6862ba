#include "stats/groups.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/error.h"
#include "common/number.h"

namespace reckon::stats {

Grouping parse_grouping(const std::string& text) {
  if (text.empty() || text == "none") return Grouping::none;
  if (text == "rp" || text == "RP") return Grouping::rp;
  if (text == "role") return Grouping::role;
  throw InputError("groups", "'" + text + "'",
                   "expected 'rp' (Pilot = RP 1-3, FTE = RP 4-6, RP = all) or 'role' (column group: Pilot or FTE)");
}

std::string rp_group(double rp) {
  if (rp == 1 || rp == 2 || rp == 3) return "Pilot";
  if (rp == 4 || rp == 5 || rp == 6) return "FTE";
  throw InputError("rp", format_number(rp), "research pilot numbers are 1-6 (Pilot 1-3, FTE 4-6)");
}

std::vector<std::string> split_list(const std::string& text, char sep) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  while (true) {
    std::size_t p = text.find(sep, start);
    out.push_back(text.substr(start, p - start));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return out;
}

namespace {

bool as_number(const std::string& s, double& v) {
  const auto x = to_finite_number(s);
  if (x) v = *x;
  return x.has_value();
}

// Numeric order where both are numbers, else the order of first appearance.
struct KeyLess {
  const std::map<std::string, std::size_t>& first_seen;
  bool operator()(const std::string& a, const std::string& b) const {
    double x, y;
    if (as_number(a, x) && as_number(b, y) && x != y) return x < y;
    return first_seen.at(a) < first_seen.at(b);
  }
};

}  // namespace

std::vector<Sample> split_samples(const Table& table, const std::string& value_column,
                                  const std::vector<std::string>& by, Grouping grouping) {
  const std::size_t vc = table.column(value_column);
  std::vector<std::size_t> kc;
  for (const auto& b : by) kc.push_back(table.column(b));
  std::size_t rpc = 0;
  if (grouping == Grouping::rp) {
    if (!table.has_column("rp"))
      throw InputError("groups", "rp", "needs a column 'rp' with research pilot numbers in " + table.source);
    rpc = table.column("rp");
  }
  if (grouping == Grouping::role) {
    if (!table.has_column("group"))
      throw InputError("groups", "role", "needs a column 'group' (Pilot or FTE) in " + table.source);
    rpc = table.column("group");
    for (std::size_t r = 0; r < table.rows.size(); ++r)
      if (table.text(r, rpc) != "Pilot" && table.text(r, rpc) != "FTE")
        throw InputError(table.source + " row " + std::to_string(r + 2) + " column group",
                         "'" + table.text(r, rpc) + "'", "expected Pilot or FTE");
  }

  // Order of every key column's values.
  std::vector<std::map<std::string, std::size_t>> seen(kc.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    for (std::size_t k = 0; k < kc.size(); ++k) seen[k].emplace(table.text(r, kc[k]), seen[k].size());
  auto key_less = [&](const std::vector<std::string>& a, const std::vector<std::string>& b) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      KeyLess less{seen[k]};
      if (less(a[k], b[k])) return true;
      if (less(b[k], a[k])) return false;
    }
    return false;
  };
  std::vector<std::vector<std::string>> keys;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    std::vector<std::string> key;
    for (std::size_t c : kc) key.push_back(table.text(r, c));
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  std::stable_sort(keys.begin(), keys.end(), key_less);

  const std::vector<std::string> groups = grouping == Grouping::none ? std::vector<std::string>{"all"}
                                                                     : std::vector<std::string>{"RP", "FTE", "Pilot"};
  std::vector<Sample> out;
  for (const auto& g : groups) {
    for (const auto& key : keys) {
      Sample s;
      s.group = g;
      s.key_order = by;
      for (std::size_t k = 0; k < by.size(); ++k) s.key[by[k]] = key[k];
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        bool match = true;
        for (std::size_t k = 0; k < kc.size() && match; ++k) match = table.text(r, kc[k]) == key[k];
        if (!match) continue;
        if (grouping == Grouping::role && g != "RP" && table.text(r, rpc) != g) continue;
        if (grouping == Grouping::rp && g != "RP") {
          auto rp = table.number(r, rpc);
          if (!rp) throw InputError(table.source + " row " + std::to_string(r + 2) + " column rp", "''", "empty");
          if (rp_group(*rp) != g) continue;
        }
        auto v = table.number(r, vc);
        if (v) s.values.push_back(*v);
        else ++s.missing;
      }
      if (!s.values.empty() || s.missing > 0) out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace reckon::stats
