#include "cli_common.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <utility>

#include "common/error.h"
#include "common/json_file.h"

namespace reckon::cli {

void require_finite(const nlohmann::json& doc) {
  // Undefined results are null with their reason beside them (studies/json.h);
  // a NaN or infinity that reaches here is a failure, and is reported as one.
  const std::string where = first_non_finite(doc);
  if (!where.empty()) throw NumericalError(where + " is not a finite number (the computation overflowed or is undefined)");
}

void print_json(const nlohmann::json& doc) {
  require_finite(doc);
  std::cout << doc.dump(1) << std::endl;
}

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
  if (n + 1 > static_cast<double>(limits::grid_points))
    throw InputError(field, "'" + text + "'", "has more than " + std::to_string(limits::grid_points) + " points");
  std::vector<double> out;
  for (int i = 0; i <= static_cast<int>(n); ++i) out.push_back(a + i * step);
  return out;
}

reckon::OptionRanges option_ranges() {
  namespace L = reckon::limits;
  return {
      {"--delay", L::delay_s},
      {"--pilot-delay", L::delay_s},
      {"--quantum", L::delay_s},
      {"--rate", L::rate_hz},
      {"--runs", L::runs},
      {"--threads", {0, 1024, false, "", "worker threads (0: all cores)"}},
      {"--sigma-w", L::gust_ft_s},
      {"--wc", L::frequency_rad_s},
      {"--pilot-omega-c", L::frequency_rad_s},
      {"--duration-s", L::duration_s},
      {"--rate-hz", L::rate_hz},
      {"--noise-alpha-deg", {0, 90, false, "deg", "a sensor noise"}},
      {"--noise-theta-deg", {0, 90, false, "deg", "a sensor noise"}},
      {"--noise-q-deg-s", {0, 1000, false, "deg/s", "a sensor noise"}},
      {"--turbulence-sigma-ft-s", L::gust_ft_s},
      {"--tau", {0, 1e4, true, "s", "a washout time constant"}},
      {"--duration", L::duration_or_forever_s},
      {"--timeout", {0, 1e7, true, "s", "a listening time"}},
      {"--count", {0, 1e9, false, "", "a message count (0: no limit)"}},
  };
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
      {"output_error.estimate", "--estimate"},
      {"loes.w_min_rad_s", "--w-min"},
      {"loes.w_max_rad_s", "--w-max"},
      {"loes.points", "--points"},
      {"flight_data.file", "--data"},
      {"flight_data.csv", "--csv"},
      {"flight.sample_hz", "--rate-hz"},
      {"flight.duration_s", "--duration-s"},
      {"input_design.pulse_width_s", "--pulse-width-s"},
      {"input_design.start_s", "--start-s"},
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
