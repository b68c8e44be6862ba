#include "cli_common.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <utility>

#include "common/error.h"

namespace reckon::cli {

void print_json(const nlohmann::json& doc) { std::cout << doc.dump(1) << std::endl; }

void print_matrix(const char* name, const Eigen::MatrixXd& m) {
  std::printf("  %s =\n", name);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::printf("   ");
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %14.6g", m(i, j));
    std::printf("\n");
  }
}

std::vector<double> parse_range(const std::string& field, const std::string& text) {
  std::vector<double> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t colon = text.find(':', start);
    parts.push_back(parse_number(field, text.substr(start, colon - start)));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() != 3) throw InputError(field, "'" + text + "'", "expected START:STOP:STEP");
  const double a = parts[0], b = parts[1], step = parts[2];
  if (step <= 0) throw InputError(field, "'" + text + "'", "STEP must be positive");
  if (b < a) throw InputError(field, "'" + text + "'", "STOP must not be less than START");
  const double n = std::floor((b - a) / step + 1e-6);
  if (n > 1e6) throw InputError(field, "'" + text + "'", "more than a million points");
  std::vector<double> out;
  for (int i = 0; i <= static_cast<int>(n); ++i) out.push_back(a + i * step);
  return out;
}

std::pair<int, int> parse_shard(const std::string& s) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) throw InputError("--shard", s, "expected I/N");
  double i = 0, n = 0;
  try {
    i = parse_number("--shard", s.substr(0, slash));
    n = parse_number("--shard", s.substr(slash + 1));
  } catch (const InputError&) {
    throw InputError("--shard", s, "expected I/N with 0 <= I < N integers");  // name the whole value
  }
  if (n < 1 || i < 0 || i >= n || i != std::floor(i) || n != std::floor(n))
    throw InputError("--shard", s, "expected I/N with 0 <= I < N integers");
  return {static_cast<int>(i), static_cast<int>(n)};
}

std::string flag_for_field(const std::string& field) {
  // Library fields whose flag has another name. A field under one of these
  // ("link_study.profile.ramp") keeps its tail ("--profile.ramp").
  static const std::pair<const char*, const char*> kTable[] = {
      {"model_source", "--aircraft/--model"},
      {"sensitivity.model", "--model"},
      {"sensitivity.delay_s", "--delay"},
      {"sensitivity.delay_fraction", "--delay-fraction"},
      {"sensitivity.literal_fraction", "--literal-fraction"},
      {"sensitivity.derivative_fraction", "--derivative-fraction"},
      {"time_history.path", "--csv"},
      {"reproduce.pilot", "--pilot"},
      {"link_study.runs", "--runs"},
      {"link_study.profile", "--profile"},
  };
  for (const auto& [library, flag] : kTable) {
    const std::string l = library;
    if (field == l) return flag;
    if (field.size() > l.size() && field.compare(0, l.size(), l) == 0 && (field[l.size()] == '.' || field[l.size()] == '['))
      return flag + field.substr(l.size());
  }
  return field;
}

CLI::App* reproduce_parent(CLI::App& app) {
  try {
    return app.get_subcommand("reproduce");
  } catch (const CLI::OptionNotFound&) {
    auto* r = app.add_subcommand("reproduce", "regenerate the thesis's published numbers and compare");
    r->require_subcommand(1);
    return r;
  }
}

}  // namespace reckon::cli
