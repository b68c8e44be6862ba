#pragma once
// Reading one TOML table of an input file (experiments, session files) with
// the project's rules: every value typed and finite, errors naming the
// dotted field and the value, unknown keys refused (a typo must not
// silently change a study). Written once here because toml++ checks syntax,
// not a file's schema.
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace reckon {

// A node's value as the user wrote it (for error messages).
std::string toml_node_text(const toml::node& n);

class TomlTable {
 public:
  // t may be null (an absent table: every key takes its default).
  TomlTable(const toml::table* t, std::string prefix) : t_(t), prefix_(std::move(prefix)) {}
  bool has(const std::string& k) const { return t_ && t_->contains(k); }
  // "prefix.k": the name errors use.
  std::string field(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  double number(const std::string& k, double def);
  int integer(const std::string& k, int def);
  std::int64_t integer64(const std::string& k, std::int64_t def);
  bool boolean(const std::string& k, bool def);
  std::string string(const std::string& k, const std::string& def);
  std::vector<double> numbers(const std::string& k);
  // A quantity given in one of several units, {suffix, factor to SI}: base_ms
  // or base_s, say; giving two is an error.
  double quantity(const std::string& base, const std::vector<std::pair<std::string, double>>& units, double def_si);
  void mark(const std::string& k) { seen_.insert(k); }
  // InputError for the first key no reader asked for.
  void reject_unknown() const;
  // A sub-table (null when absent); InputError when k is not a table.
  const toml::table* sub(const std::string& k);
  // An array of tables ([[k]]; empty when absent); InputError otherwise.
  std::vector<const toml::table*> tables(const std::string& k);
  const toml::table* raw() const { return t_; }

 private:
  const toml::table* t_;
  std::string prefix_;
  std::set<std::string> seen_;
};

}  // namespace reckon
