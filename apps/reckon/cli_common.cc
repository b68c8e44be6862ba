#include "cli_common.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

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

double parse_number(const std::string& field, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  double v = std::strtod(begin, &end);
  while (end && *end == ' ') ++end;
  if (text.empty() || end == begin || *end != '\0') throw InputError(field, "'" + text + "'", "not a number");
  if (!std::isfinite(v)) throw InputError(field, text, "must be finite");
  return v;
}

std::vector<double> parse_number_list(const std::string& field, const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    out.push_back(parse_number(field, text.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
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
