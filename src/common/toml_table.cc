#include "common/toml_table.h"

#include <cmath>
#include <sstream>

#include "common/error.h"

namespace reckon {

std::string toml_node_text(const toml::node& n) {
  std::ostringstream os;
  if (auto s = n.as_string()) os << s->get();
  else n.visit([&](auto&& v) { os << v; });
  return os.str();
}

double TomlTable::number(const std::string& k, double def) {
  seen_.insert(k);
  if (!has(k)) return def;
  const toml::node& n = *t_->get(k);
  double v = 0;
  if (auto i = n.as_integer()) v = static_cast<double>(i->get());
  else if (auto f = n.as_floating_point()) v = f->get();
  else throw InputError(field(k), toml_node_text(n), "must be a number");
  if (!std::isfinite(v)) throw InputError(field(k), toml_node_text(n), "must be finite");
  return v;
}

int TomlTable::integer(const std::string& k, int def) {
  seen_.insert(k);
  if (!has(k)) return def;
  const toml::node& n = *t_->get(k);
  auto i = n.as_integer();
  if (!i) throw InputError(field(k), toml_node_text(n), "must be an integer");
  if (i->get() < -2147483647 || i->get() > 2147483647) throw InputError(field(k), toml_node_text(n), "out of range");
  return static_cast<int>(i->get());
}

std::int64_t TomlTable::integer64(const std::string& k, std::int64_t def) {
  seen_.insert(k);
  if (!has(k)) return def;
  const toml::node& n = *t_->get(k);
  auto i = n.as_integer();
  if (!i) throw InputError(field(k), toml_node_text(n), "must be an integer");
  return i->get();
}

bool TomlTable::boolean(const std::string& k, bool def) {
  seen_.insert(k);
  if (!has(k)) return def;
  const toml::node& n = *t_->get(k);
  auto b = n.as_boolean();
  if (!b) throw InputError(field(k), toml_node_text(n), "must be true or false");
  return b->get();
}

std::string TomlTable::string(const std::string& k, const std::string& def) {
  seen_.insert(k);
  if (!has(k)) return def;
  const toml::node& n = *t_->get(k);
  auto s = n.as_string();
  if (!s) throw InputError(field(k), toml_node_text(n), "must be a string");
  return s->get();
}

std::vector<double> TomlTable::numbers(const std::string& k) {
  seen_.insert(k);
  std::vector<double> out;
  if (!has(k)) return out;
  const toml::node& n = *t_->get(k);
  auto a = n.as_array();
  if (!a) throw InputError(field(k), toml_node_text(n), "must be an array of numbers");
  for (const auto& e : *a) {
    double v = 0;
    if (auto i = e.as_integer()) v = static_cast<double>(i->get());
    else if (auto f = e.as_floating_point()) v = f->get();
    else throw InputError(field(k), toml_node_text(n), "must be an array of numbers");
    if (!std::isfinite(v)) throw InputError(field(k), toml_node_text(n), "must hold finite numbers");
    out.push_back(v);
  }
  return out;
}

double TomlTable::quantity(const std::string& base, const std::vector<std::pair<std::string, double>>& units,
                           double def_si) {
  std::string found;
  double v = def_si;
  for (const auto& [suffix, f] : units) {
    const std::string k = base + "_" + suffix;
    if (has(k)) {
      if (!found.empty()) throw InputError(field(k), toml_node_text(*t_->get(k)), "given twice (also " + found + ")");
      found = field(k);
      v = number(k, 0) * f;
    } else {
      seen_.insert(k);
    }
  }
  return v;
}

void TomlTable::reject_unknown() const {
  if (!t_) return;
  for (const auto& [k, v] : *t_) {
    const std::string key(k.str());
    if (!seen_.count(key)) throw InputError(field(key), toml_node_text(v), "unknown key");
  }
}

const toml::table* TomlTable::sub(const std::string& k) {
  seen_.insert(k);
  if (!has(k)) return nullptr;
  auto s = t_->get(k)->as_table();
  if (!s) throw InputError(field(k), toml_node_text(*t_->get(k)), "must be a table");
  return s;
}

std::vector<const toml::table*> TomlTable::tables(const std::string& k) {
  seen_.insert(k);
  std::vector<const toml::table*> out;
  if (!has(k)) return out;
  auto a = t_->get(k)->as_array();
  if (!a) throw InputError(field(k), toml_node_text(*t_->get(k)), "must be an array of tables ([[" + k + "]])");
  for (const auto& e : *a) {
    auto t = e.as_table();
    if (!t) throw InputError(field(k), toml_node_text(e), "must be an array of tables ([[" + k + "]])");
    out.push_back(t);
  }
  return out;
}

}  // namespace reckon
